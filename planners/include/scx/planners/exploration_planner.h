#pragma once
// The planner the mission flies with: the NBV tree (nbv_planner.h) on a planning map snapshot
// (planning_map.h), with its gain, collision checker and trajectory back-end, chosen by name.
//
// Planner kinds (registry.h):
//   nbv     the paper's planner, on the hierarchical map (gain, ray casting and collision modes as
//           configured)
//   oracle  plans with full knowledge (Sec. VI-G): the map is the GroundTruthGrid (MapView::
//           ground_truth), the gain counts the observable voxels not measured yet, ray casting is
//           blocking on true occupancy and collision checking optimistic on the full map
//
// Mission loop, once per simulated step of dt seconds:
//   const int attempts = planner.samplingAttempts(dt);           // the budget, a count (no clocks)
//   if (auto motion = planner.step(view, {position, yaw, time}, attempts))
//     fly(motion->trajectory);                                   // starts at time, at rest
// step() refreshes the snapshot when view.revision changed, expands the tree by `attempts`
// sampling attempts, and, when the robot has reached the current target (within reach_distance and
// reach_yaw, or once the last trajectory is over by reach_timeout), returns the next motion: the
// first segment of the best branch, or a recovery motion (turn in place by recovery_yaw, up to
// recovery_turns times, then back-track one waypoint along the executed path). Between targets it
// returns nothing: the current trajectory is still being flown.
//
// The view: `map` (the hierarchical map) always, `esdf` when the measured layer has one (collision
// and the `ceres` clearance use it), `ground_truth` for the oracle. Bump `revision` after each map
// update: the planner then refreshes its snapshot within map_update_radius of the robot (about 9 ms
// for the default 7 m); the first step builds it whole. A first step with no attempts finds the tree
// empty and turns in place (recovery), which is a sensible first move too. Every draw comes from the
// seed: a mission is a pure function of (options, seed, the views and states it is given).
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "scx/core/config.h"
#include "scx/core/rng.h"
#include "scx/dynamics/trajectory.h"
#include "scx/dynamics/velocity_ramp.h"
#include "scx/planners/collision_checker.h"
#include "scx/planners/gain.h"
#include "scx/planners/nbv_planner.h"
#include "scx/planners/planning_map.h"
#include "scx/planners/registry.h"
#include "scx/planners/trajectory_backend.h"

namespace scx::planners {

struct ExecutionOptions {
  double reach_distance = 0.1;   // [m] Active3D's replanning tolerance
  double reach_yaw = 0.15;       // [rad]
  double reach_timeout = 2.0;    // [s] after the trajectory's end the target counts as reached
  double recovery_yaw = 0.5 * M_PI;  // [rad] per turn in place
  int recovery_turns = 3;        // turns in place before back-tracking
  double map_update_radius = 7.0;  // [m] snapshot refresh around the robot (sensor and SC reach)

  void read(core::ConfigNode node);
  void validate(const std::string& path) const;
};

struct ExplorationPlannerOptions {
  std::string kind = "nbv";  // one of plannerKinds()
  PlanningBounds bounds;
  NbvPlannerOptions tree;
  GainOptions gain;
  CollisionOptions collision;
  dynamics::RampLimits limits;   // segment costs and trajectory timing
  TrajectoryOptions trajectory;
  ExecutionOptions execution;

  void read(core::ConfigNode node);
  void validate(const std::string& path) const;
};

struct RobotState {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  double yaw = 0.0;
  double time = 0.0;  // [s] simulated
};

enum class MotionKind : uint8_t { Explore, Turn, Backtrack };
const char* toString(MotionKind kind);

struct PlannedMotion {
  MotionKind kind = MotionKind::Explore;
  std::vector<dynamics::Waypoint> path;  // from the robot's pose to the target
  dynamics::Trajectory trajectory;       // starts at the robot's state's time
  std::string backend;                   // the back-end that timed it
  Fallback fallback = Fallback::None;    // why the configured back-end's trajectory was replaced
  double utility = 0.0;                  // u of the executed node (Explore)
};

class ExplorationPlanner {
 public:
  // Validates the options (throws scx::Error naming the field). `seed` seeds every draw.
  ExplorationPlanner(const ExplorationPlannerOptions& options, uint64_t seed);
  ~ExplorationPlanner();

  // The sampling attempts the budget grants for dt simulated seconds (fractions carry over).
  int samplingAttempts(double dt);
  std::optional<PlannedMotion> step(const MapView& view, const RobotState& state, int sampling_attempts);

  const ExplorationPlannerOptions& options() const { return options_; }
  // Available after the first step.
  const PlanningMap* planningMap() const { return map_.get(); }
  NbvPlanner* nbv() { return planner_.get(); }
  const CollisionChecker* collisionChecker() const { return checker_.get(); }
  GainEvaluator* gain() { return gain_.get(); }

 private:
  void start(const MapView& view, const RobotState& state);
  void refreshMap(const MapView& view, const Eigen::Vector3d& robot, double radius);
  bool reached(const RobotState& state) const;
  PlannedMotion motion(MotionKind kind, const RobotState& state, const dynamics::Waypoint& target,
                       const MapView& view);

  ExplorationPlannerOptions options_;
  core::Rng rng_;
  double attempt_credit_ = 0.0;
  std::unique_ptr<PlanningMap> map_;
  std::unique_ptr<CollisionChecker> checker_;
  std::unique_ptr<GainEvaluator> gain_;
  std::unique_ptr<TrajectoryBackend> backend_;
  ompl::base::SpaceInformationPtr si_;
  std::shared_ptr<NbvPlanner> planner_;
  uint64_t revision_ = 0;
  bool has_target_ = false;
  dynamics::Waypoint target_;
  double target_end_time_ = 0.0;
  int turns_ = 0;
  std::vector<dynamics::Waypoint> executed_;  // the positions flown from, for back-tracking
};

}  // namespace scx::planners
