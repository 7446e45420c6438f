#pragma once
// The `ramp` trajectory back-end: braking to rest when moving, then the straight segments timed
// with velocity ramps.
#include "scx/planners/trajectory_backend.h"

namespace scx::planners {

class RampBackend final : public TrajectoryBackend {
 public:
  explicit RampBackend(const dynamics::RampLimits& limits) : limits_(limits) {}
  std::string name() const override { return "ramp"; }
  TimedPath plan(const dynamics::TrajectoryPoint& start, const std::vector<dynamics::Waypoint>& path,
                 const TrajectoryContext& context) const override;

 private:
  dynamics::RampLimits limits_;
};

}  // namespace scx::planners
