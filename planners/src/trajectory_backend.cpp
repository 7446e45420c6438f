#include "scx/planners/trajectory_backend.h"

#include "scx/core/error.h"
#include "ramp_backend.h"

namespace scx::planners {

const char* toString(Fallback fallback) {
  switch (fallback) {
    case Fallback::None: return "none";
    case Fallback::Solver: return "solver";
    case Fallback::Collision: return "collision";
    case Fallback::Limits: return "limits";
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

void CeresBackendOptions::read(core::ConfigNode node) {
  node.get("control_spacing", control_spacing);
  node.get("smoothness_weight", smoothness_weight);
  node.get("clearance_weight", clearance_weight);
  node.get("clearance", clearance);
  node.get("path_weight", path_weight);
  node.get("viewpoint_weight", viewpoint_weight);
  node.get("max_iterations", max_iterations);
  node.get("curvature_share", curvature_share);
  node.get("sample_spacing", sample_spacing);
  node.finish();
}

void CeresBackendOptions::validate(const std::string& path) const {
  core::require(control_spacing > 0.0, path + ".control_spacing", "must be positive");
  core::require(smoothness_weight >= 0.0, path + ".smoothness_weight", "must not be negative");
  core::require(clearance_weight >= 0.0, path + ".clearance_weight", "must not be negative");
  core::require(clearance >= 0.0, path + ".clearance", "must not be negative");
  core::require(path_weight > 0.0, path + ".path_weight", "must be positive");
  core::require(viewpoint_weight >= 0.0, path + ".viewpoint_weight", "must not be negative");
  core::require(max_iterations >= 1, path + ".max_iterations", "must be at least 1");
  core::require(curvature_share > 0.0 && curvature_share < 1.0, path + ".curvature_share", "must be in (0, 1)");
  core::require(sample_spacing > 0.0, path + ".sample_spacing", "must be positive");
}

void TrajectoryOptions::read(core::ConfigNode node) {
  node.getChoice("backend", backend, trajectoryBackends());
  ceres.read(node.child("ceres"));
  node.finish();
}

void TrajectoryOptions::validate(const std::string& path) const {
  trajectoryBackendEntry(backend, path + ".backend");
  ceres.validate(path + ".ceres");
}

std::unique_ptr<TrajectoryBackend> makeTrajectoryBackend(const TrajectoryOptions& options,
                                                         const dynamics::RampLimits& limits) {
  options.validate("planner.trajectory");
  limits.validate("planner.limits");
  return trajectoryBackendEntry(options.backend, "planner.trajectory.backend").make(options, limits);
}

}  // namespace scx::planners
