#pragma once
// Trajectory back-ends (Sec. IV-D), chosen by name: they turn the path to the chosen target
// (waypoints with yaw) into a time-parametrised dynamics::Trajectory that starts at the robot's
// current state (possibly moving) and ends at rest at the target.
//   ramp   brakes to rest if moving, then flies the straight segments, each timed by velocity ramps
//          (dynamics::rampTrajectory; the paper's execution)
//   ceres  a uniform cubic B-spline from the current state through the path, refined with Ceres for
//          smoothness, ESDF clearance and closeness to the path and its viewpoints, turning as early
//          as the limits let a moving robot, timed within the dynamic limits (|a| <= a_max at every
//          sample) with the yaw facing each viewpoint when the curve passes it, and checked
//          against the planning map; falls back to `ramp` when the solver, the limits or the check
//          fail (TimedPath::fallback says which)
#include <memory>
#include <string>
#include <vector>

#include "scx/core/options.h"
#include "scx/dynamics/trajectory.h"
#include "scx/dynamics/velocity_ramp.h"
#include "scx/maps/esdf.h"
#include "scx/planners/collision_checker.h"
#include "scx/planners/registry.h"

namespace scx::planners {

struct CeresBackendOptions : core::Options<CeresBackendOptions> {
  double control_spacing = 0.3;
  double smoothness_weight = 1.0;
  double clearance_weight = 4.0;
  double clearance = 0.7;
  double path_weight = 0.5;
  double viewpoint_weight = 4.0;
  int max_iterations = 50;
  // Share of a_max the centripetal acceleration v^2 kappa may take; speeding up and slowing down take
  // what a_max leaves beside it, sqrt(a_max^2 - (v^2 kappa)^2) (experiments/results/trajectory_backends/).
  double curvature_share = 0.8;
  double sample_spacing = 0.04;

  template <class V>
  void fields(V& v) {
    using core::Range;
    v.number("control_spacing", control_spacing, Range::positive(), "m",
             "between B-spline control points along the path");
    v.number("smoothness_weight", smoothness_weight, Range::nonNegative(), "",
             "on second differences of the control points (acceleration)");
    v.number("clearance_weight", clearance_weight, Range::nonNegative(), "",
             "on (clearance - ESDF distance) where the distance is smaller");
    v.number("clearance", clearance, Range::nonNegative(), "m", "desired ESDF distance of the control points");
    v.number("path_weight", path_weight, Range::positive(), "",
             "on the distance of a control point from its start on the path");
    v.number("viewpoint_weight", viewpoint_weight, Range::nonNegative(), "",
             "on the distance of the curve from the path's viewpoints");
    v.number("max_iterations", max_iterations, Range::atLeast(1), "", "of the Ceres solve");
    v.number("curvature_share", curvature_share, Range::open(0, 1), "",
             "share of a_max the centripetal acceleration may take");
    v.number("sample_spacing", sample_spacing, Range::positive(), "m", "of the timed samples along the curve");
  }
};

struct TrajectoryOptions : core::Options<TrajectoryOptions> {
  std::string backend = "ramp";
  CeresBackendOptions ceres;

  template <class V>
  void fields(V& v) {
    v.choice("backend", backend, trajectoryBackends(), "the trajectory back-end");
    v.section("ceres", ceres, backend == "ceres");
  }
};

// What a back-end may consult: the planner's collision checker (for the final check) and the
// measured layer's ESDF (for clearance; may be null).
struct TrajectoryContext {
  const CollisionChecker* checker = nullptr;
  const maps::Esdf* esdf = nullptr;
};

// Why a back-end's own trajectory was replaced by the `ramp` fallback.
enum class Fallback : uint8_t { None, Solver, Collision, Limits };
const char* toString(Fallback fallback);  // none, solver, collision, limits

struct TimedPath {
  dynamics::Trajectory trajectory;
  std::string backend;                 // the back-end that produced it (`ramp` after a fallback)
  Fallback fallback = Fallback::None;  // a turn in place timed by `ramp` is not a fallback
};

class TrajectoryBackend {
 public:
  virtual ~TrajectoryBackend() = default;
  virtual std::string name() const = 0;
  // From `start` (its time, position, velocity, yaw and yaw rate) through `path` (at least one
  // waypoint; the last is the target) to rest at the target.
  virtual TimedPath plan(const dynamics::TrajectoryPoint& start, const std::vector<dynamics::Waypoint>& path,
                         const TrajectoryContext& context) const = 0;
  // Whether plan() needs TrajectoryContext::esdf; a map stack without one refuses the back-end.
  virtual bool needsEsdf() const { return false; }
};

std::unique_ptr<TrajectoryBackend> makeTrajectoryBackend(const TrajectoryOptions& options,
                                                         const dynamics::RampLimits& limits);

}  // namespace scx::planners
