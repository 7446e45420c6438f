#pragma once
// The `ramp` trajectory back-end: the executed straight segments timed with velocity ramps.
#include "scx/planners/trajectory_backend.h"

namespace scx::planners {

class RampBackend final : public TrajectoryBackend {
 public:
  explicit RampBackend(const dynamics::RampLimits& limits) : limits_(limits) {}
  std::string name() const override { return "ramp"; }
  TimedPath plan(const std::vector<dynamics::Waypoint>& path, double start_time,
                 const TrajectoryContext&) const override {
    return {dynamics::rampTrajectory(path, limits_, start_time), name()};
  }

 private:
  dynamics::RampLimits limits_;
};

}  // namespace scx::planners
