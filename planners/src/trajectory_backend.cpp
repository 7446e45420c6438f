#include "scx/planners/trajectory_backend.h"

#include "ramp_backend.h"
#include "scx/core/error.h"

namespace scx::planners {

const char* toString(Fallback fallback) {
  switch (fallback) {
    case Fallback::None:
      return "none";
    case Fallback::Solver:
      return "solver";
    case Fallback::Collision:
      return "collision";
    case Fallback::Limits:
      return "limits";
  }
  return "none";
}

TimedPath RampBackend::plan(const dynamics::TrajectoryPoint& start, const std::vector<dynamics::Waypoint>& path,
                            const TrajectoryContext&) const {
  dynamics::Trajectory trajectory = dynamics::brakingTrajectory(start, limits_);
  const dynamics::TrajectoryPoint& rest = trajectory.samples().back();
  std::vector<dynamics::Waypoint> through{{rest.position, rest.yaw}};
  through.insert(through.end(), path.begin(), path.end());
  trajectory.append(dynamics::rampTrajectory(through, limits_, rest.time));
  return {std::move(trajectory), name()};
}

std::unique_ptr<TrajectoryBackend> makeTrajectoryBackend(const TrajectoryOptions& options,
                                                         const dynamics::RampLimits& limits) {
  options.validate("planner.trajectory");
  limits.validate("planner.limits");
  return trajectoryBackendEntry(options.backend, "planner.trajectory.backend").make(options, limits);
}

}  // namespace scx::planners
