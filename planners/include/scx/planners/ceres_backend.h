#pragma once
// The `ceres` trajectory back-end (see trajectory_backend.h).
//
// Geometry: the path is resampled every control_spacing metres; those points are the control
// points of a uniform cubic B-spline whose ends are tripled (so it starts and ends at the path's ends
// at rest). Ceres moves the inner control points to minimise smoothness (second differences),
// clearance (ESDF distance below `clearance`, with the ESDF gradient as Jacobian) and distance from
// the path. Timing: along the curve sampled every sample_spacing metres, the speed is the largest
// with v <= v_max, v^2 kappa <= curvature_share a_max and |dv/dt| <= sqrt(1 - curvature_share^2) a_max,
// found by a forward and a backward pass; the yaw follows its own velocity ramp, and the whole
// trajectory is stretched in time if the yaw needs longer. Every sample is checked against the
// planning map; any failure falls back to `ramp`.
#include "scx/planners/ramp_backend.h"
#include "scx/planners/trajectory_backend.h"

namespace scx::planners {

class CeresBackend final : public TrajectoryBackend {
 public:
  CeresBackend(const CeresBackendOptions& options, const dynamics::RampLimits& limits);
  std::string name() const override { return "ceres"; }
  TimedPath plan(const std::vector<dynamics::Waypoint>& path, double start_time,
                 const TrajectoryContext& context) const override;

  // The refined B-spline's control points (the geometry alone), for tests.
  std::vector<Eigen::Vector3d> refine(const std::vector<dynamics::Waypoint>& path, const maps::Esdf* esdf) const;

 private:
  CeresBackendOptions options_;
  dynamics::RampLimits limits_;
  RampBackend fallback_;
};

}  // namespace scx::planners
