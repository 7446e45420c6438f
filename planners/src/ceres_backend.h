#pragma once
// The `ceres` trajectory back-end (see trajectory_backend.h).
//
// Geometry: the path from the current position is resampled every control_spacing metres; those
// points are the control points of a uniform cubic B-spline. Its end is tripled (it ends at the
// target, at rest); its start is the current position with its two neighbours placed along the
// current velocity (so the curve starts there, tangent to that velocity, without curvature), or
// tripled when the robot is at rest. Ceres moves the inner control points to minimise smoothness
// (second differences), clearance (ESDF distance below `clearance`, with the ESDF gradient as
// Jacobian), the distance of the curve's knots from the path's viewpoints and of the control points
// from the path. A moving robot turns as early as the limits let it: the curve is refined after
// straight stretches along the current velocity of 0, 1, ... control spacings (up to the braking
// distance and two spacings more), and the first that can be timed and is free is flown.
// Timing: along the curve sampled every sample_spacing metres, the speed is the largest with
// v <= v_max, v^2 kappa <= curvature_share a_max, and at every sample |a| <= a_max, the tangential
// acceleration taking what the centripetal one leaves (a forward pass from the current speed and a
// backward pass to rest). The yaw goes from the current yaw (and yaw rate) to each viewpoint's (and
// aimed waypoint's) yaw by the time the curve passes it, on its own ramp; where a turn needs longer than the curve takes, the
// speed there is lowered. The samples' speeds, accelerations and finite-difference accelerations are
// checked against the limits and every sample (and points between them at most half a voxel apart)
// against the planning map; a failure falls back to `ramp` from the current state, with the reason
// (of the longest straight stretch) in TimedPath::fallback.
#include "ramp_backend.h"
#include "scx/planners/trajectory_backend.h"

namespace scx::planners {

class CeresBackend final : public TrajectoryBackend {
 public:
  CeresBackend(const CeresBackendOptions& options, const dynamics::RampLimits& limits);
  std::string name() const override { return "ceres"; }
  TimedPath plan(const dynamics::TrajectoryPoint& start, const std::vector<dynamics::Waypoint>& path,
                 const TrajectoryContext& context) const override;
  bool needsEsdf() const override { return options_.clearance_weight > 0.0; }

  // The refined B-spline's control points after `straight` control spacings along the current
  // velocity (the geometry alone; empty when the solver fails), for tests.
  std::vector<Eigen::Vector3d> refine(const dynamics::TrajectoryPoint& start,
                                      const std::vector<dynamics::Waypoint>& path, const maps::Esdf* esdf,
                                      int straight) const;

 private:
  // The most control spacings a robot at `speed` flies straight before the curve turns.
  int longestStraight(double speed) const;
  // The timed, checked trajectory along control points c, or only the reason it fails.
  TimedPath timeCurve(const dynamics::TrajectoryPoint& start, const std::vector<dynamics::Waypoint>& path,
                      const TrajectoryContext& context, const std::vector<Eigen::Vector3d>& c) const;
  TimedPath fallback(const dynamics::TrajectoryPoint& start, const std::vector<dynamics::Waypoint>& path,
                     const TrajectoryContext& context, Fallback reason) const;

  CeresBackendOptions options_;
  dynamics::RampLimits limits_;
  RampBackend ramp_;
};

}  // namespace scx::planners
