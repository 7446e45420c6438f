#pragma once
// The planner the mission flies with: a planner kind's strategy (exploration_strategy.h, chosen by
// planner.kind from registry.h) on a planning map snapshot (planning_map.h), with the collision
// checker, gain evaluator and trajectory back-end all kinds share.
//
// Planner kinds (registry.h):
//   nbv       the paper's NBV tree (planners/src/nbv_tree_search.h) on the hierarchical map; options planner.tree (nbv_tree_options.h)
//   oracle    the same tree with full knowledge (Sec. VI-G): its map view is the GroundTruthGrid
//             (MapView::ground_truth); it needs gain.kind sc, ray_casting.mode blocking and
//             collision.mode optimistic and refuses others
//   frontier  frontier-based exploration (frontier_options.h); options planner.frontier
//
// Mission loop, once per simulated step of dt seconds:
//   const int budget = planner.budget(dt);                      // in the kind's unit (no clocks)
//   if (auto motion = planner.step(view, {position, yaw, time}, budget))
//     fly(motion->trajectory);                                   // starts at time
// step() refreshes the snapshot when view.revision changed, spends the budget, and, when the robot
// has reached the current target (within reach_distance and reach_yaw, or once the last trajectory
// is over by reach_timeout), returns the next motion from rest at the robot's pose: the strategy's
// next target, or a recovery motion (turn in place by recovery_yaw, up to recovery_turns times,
// then back-track one waypoint along the executed path, at most backtrack_depth waypoints back). With execution.replan: ahead it also asks
// the strategy once per exploring motion, when that motion's trajectory has at most `horizon`
// seconds left, for a target from the trajectory's own state at the step's time: the motion it
// returns then starts there, continuous in position and velocity, and replaces the rest of the
// current one (where the strategy has none, the current motion is flown to its end). It asks so
// also every replan_period seconds and when the strategy calls its target obsolete. Flying ahead,
// it also re-checks the rest of the current trajectory at each map update, and where the map now
// blocks it, plans the next motion at once from the robot's state on it (where the strategy has
// none, the current target anew; a moving fallback that is not free brakes). Otherwise it returns
// nothing: the current trajectory is still being flown.
//
// The view: `map` (the hierarchical map) always, `esdf` when the measured layer has one (collision
// and the `ceres` clearance use it), `ground_truth` when plansOnGroundTruth(). Bump `revision`
// after each map update: the planner then refreshes its snapshot within map_update_radius of the
// robot (about 9 ms for the default 7 m); the first step builds it whole. A first step with no
// budget may find nothing to do and turn in place (recovery), which is a sensible first move too.
// Every draw comes from the seed: a mission is a pure function of (options, seed, the views and
// states it is given).
#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "scx/core/options.h"
#include "scx/core/rng.h"
#include "scx/dynamics/trajectory.h"
#include "scx/dynamics/velocity_ramp.h"
#include "scx/planners/collision_checker.h"
#include "scx/planners/exploration_strategy.h"
#include "scx/planners/gain.h"
#include "scx/planners/planning_map.h"
#include "scx/planners/registry.h"
#include "scx/planners/trajectory_backend.h"

namespace scx::planners {

struct ExecutionOptions : core::Options<ExecutionOptions> {
  // When the next target is chosen: on_arrival (the paper's: once the current one is reached) or
  // ahead (once the current trajectory has `horizon` seconds left; the next one starts from the
  // state the robot will then have, so the robot flies on without stopping).
  std::string replan = "on_arrival";
  double horizon = 2.0;  // experiments/results/replan_horizon/
  // Flying ahead, also ask for a new target every replan_period seconds of a motion (0: never) and
  // whenever the strategy finds its target obsolete (FUEL replans while flying, so a target the map
  // has since changed is given up before the robot gets there).
  double replan_period = 0.0;
  double reach_distance = 0.1;  // Active3D's replanning tolerance
  double reach_yaw = 0.15;
  double reach_timeout = 2.0;
  // Recovery, when the strategy has no target: turn in place by recovery_yaw up to recovery_turns
  // times (the release: 0; scx's earlier default: 3), then back-track along the last backtrack_depth
  // executed waypoints (the release's stack: 10), turning in place once they are used up.
  double recovery_yaw = 0.5 * M_PI;
  int recovery_turns = 0;
  int backtrack_depth = 10;
  double map_update_radius = 7.0;  // sensor and SC reach
  // A turn in place before the first plan, so that the camera has seen around the start before the
  // robot moves (0: none, the paper's: its first motion may leave the start through space nobody
  // has seen, which the clearing radius and optimistic checking let it).
  double startup_turn = 0.0;
  // Explore paths are shortcut before they are timed: a waypoint is dropped where a valid straight
  // motion passes it by (the paper flies through every node: false). See path_shortcut.h.
  bool shortcut = false;

  static const std::vector<std::string>& replanModes();
  template <class V>
  void fields(V& v) {
    using core::Range;
    v.choice("replan", replan, replanModes(), "when the next target is chosen");
    v.number("horizon", horizon, Range::openClosed(0, 60), "s",
             "(ahead) trajectory time left when the next plan starts");
    v.number("replan_period", replan_period, Range::closed(0, 60), "s",
             "(ahead) replanning period of a motion (0: never)");
    v.number("reach_distance", reach_distance, Range::positive(), "m", "a target is reached within it");
    v.number("reach_yaw", reach_yaw, Range::positive(), "rad", "and within this yaw");
    v.number("reach_timeout", reach_timeout, Range::nonNegative(), "s",
             "after the trajectory's end the target counts as reached");
    v.number("recovery_yaw", recovery_yaw, Range::open(0, M_PI), "rad", "per turn in place");
    v.number("recovery_turns", recovery_turns, Range::nonNegative(), "", "turns in place before back-tracking");
    v.number("backtrack_depth", backtrack_depth, Range::nonNegative(), "", "executed waypoints kept for back-tracking");
    v.number("map_update_radius", map_update_radius, Range::positive(), "m", "snapshot refresh around the robot");
    v.degrees("startup_turn_deg", startup_turn, Range::closed(0, 720), "turn in place before the first plan");
    v.flag("shortcut", shortcut, "drop waypoints a valid straight motion passes by");
  }
};

struct ExplorationPlannerOptions : core::Options<ExplorationPlannerOptions> {
  std::string kind = "nbv";
  // What the planner takes for the space not measured yet: `map`, the completions fused into the
  // mission's hierarchical map (the paper's systems), or `ground_truth`, the whole ground truth of
  // observable space from t = 0 (the release's oracle map, SSCVoxbloxOracleMap: the oracle of
  // tab:ig and tab:ablation; the mission's own map, and so its metrics, still fuse the scenario's
  // predictor). The `oracle` kind always plans on the ground truth.
  std::string completions = "map";

  static const std::vector<std::string>& completionSources();
  PlanningBounds bounds;
  // Each planner kind's own options section (planner.tree, planner.frontier), as its registry entry
  // declares it: the planner does not know their types. Only the section of the kind in use is
  // validated.
  std::vector<PlannerSection> kind_sections = plannerSectionDefaults();
  GainOptions gain;
  CollisionOptions collision;
  dynamics::RampLimits limits;  // segment costs and trajectory timing
  TrajectoryOptions trajectory;
  ExecutionOptions execution;

  template <class V>
  void fields(V& v) {
    v.choice("kind", kind, plannerKinds(), "the planner kind (its strategy)");
    v.choice("completions", completions, completionSources(), "what the planner takes for unmeasured space");
    v.section("bounds", bounds);
    for (PlannerSection& s : kind_sections) v.section(s.name.c_str(), s.options, s.name == plannerSection(kind));
    v.section("gain", gain);
    v.section("collision", collision);
    v.section("limits", limits);
    v.section("trajectory", trajectory);
    v.section("execution", execution);
  }
  void check(const std::string& path) const;

  // The options section of the kind in use.
  const core::AnyOptions& kindOptions() const;
  // The section holding options of type O (scx::Error when no kind has one).
  template <class O>
  O& kindOptions() {
    for (PlannerSection& s : kind_sections)
      if (O* o = s.options.get<O>()) return *o;
    throw Error(std::string("planner: no planner kind has options of type ") + typeid(O).name());
  }
  template <class O>
  const O& kindOptions() const {
    return const_cast<ExplorationPlannerOptions*>(this)->kindOptions<O>();
  }
};

struct RobotState {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  double yaw = 0.0;
  double time = 0.0;  // [s] simulated
};

enum class MotionKind : uint8_t { Explore, Turn, Backtrack };
const char* toString(MotionKind kind);

// The `trajectory_backend` of a motion that flies on along the current trajectory (a fallback from a moving
// state that its own check refused), and of one that brakes to rest straight ahead (the same where
// the map has since blocked the current trajectory too).
inline constexpr const char* kCurrentTrajectory = "current";
inline constexpr const char* kBraking = "brake";

struct PlannedMotion {
  MotionKind kind = MotionKind::Explore;
  std::vector<dynamics::Waypoint> path;  // from the robot's pose to the target
  dynamics::Trajectory trajectory;       // starts at the robot's state's time
  std::string trajectory_backend;        // the trajectory back-end that timed it, or kCurrentTrajectory
  Fallback fallback = Fallback::None;    // why the configured trajectory back-end's trajectory was replaced
  double utility = 0.0;                  // the strategy's utility of the target (Explore)
  double gain = 0.0;                     // its score of the target's view (Explore)
  double cost = 0.0;                     // [s] its estimate of the time to the target (Explore)
};

class ExplorationPlanner {
 public:
  // Validates the options (throws scx::Error naming the field). `seed` seeds every draw.
  ExplorationPlanner(const ExplorationPlannerOptions& options, uint64_t seed);
  ~ExplorationPlanner();

  // The budget units the kind grants for dt simulated seconds (fractions carry over).
  int budget(double dt);
  std::optional<PlannedMotion> step(const MapView& view, const RobotState& state, int budget);

  const ExplorationPlannerOptions& options() const { return options_; }
  const PlannerEntry& entry() const { return entry_; }
  // Whether step() needs MapView::ground_truth.
  bool plansOnGroundTruth() const { return entry_.ground_truth || options_.completions == "ground_truth"; }
  // Available after the first step.
  const PlanningMap* planningMap() const { return map_.get(); }
  ExplorationStrategy* strategy() { return strategy_.get(); }
  const CollisionChecker* collisionChecker() const { return checker_.get(); }
  GainEvaluator* gain() { return gain_.get(); }
  const TrajectoryBackend& trajectoryBackend() const { return *trajectory_; }

 private:
  void start(const MapView& view, const RobotState& state);
  void refreshMap(const MapView& view, const Eigen::Vector3d& robot, double radius);
  bool reached(const RobotState& state) const;
  bool plansAhead(const RobotState& state) const;
  // Moves the current motion's waypoints that the robot, now at `from`, has flown through (all of
  // them when it is at rest) to the executed path, keeping its last backtrack_depth waypoints.
  void recordFlown(const dynamics::TrajectoryPoint& from);
  // The start-up turn from the robot's pose at rest: waypoints in place at most 90 deg apart.
  std::optional<PlannedMotion> startupTurn(const RobotState& state, const MapView& view);
  // The motion along `path` from `from`, made the current one; nothing (and nothing changed) where
  // it is `optional` and the configured trajectory back-end could not make it.
  std::optional<PlannedMotion> motion(MotionKind kind, const dynamics::TrajectoryPoint& from,
                                      std::vector<dynamics::Waypoint> path, const MapView& view, bool optional = false);

  ExplorationPlannerOptions options_;
  const PlannerEntry& entry_;
  core::Rng rng_;
  double budget_credit_ = 0.0;
  std::unique_ptr<PlanningMap> map_;
  std::unique_ptr<CollisionChecker> checker_;
  std::unique_ptr<GainEvaluator> gain_;
  std::unique_ptr<TrajectoryBackend> trajectory_;
  ompl::base::SpaceInformationPtr si_;
  std::unique_ptr<ExplorationStrategy> strategy_;
  uint64_t revision_ = 0;
  bool has_target_ = false;
  dynamics::Waypoint target_;
  MotionKind current_kind_ = MotionKind::Explore;
  dynamics::Trajectory current_;  // the last motion's
  bool asked_ahead_ = false;      // at the horizon of the current motion
  bool started_up_ = false;       // the start-up turn is behind (or none was asked for)
  double next_ask_ = 0.0;         // [s] when the replan period asks ahead next
  int turns_ = 0;
  std::deque<dynamics::Waypoint> executed_;  // the last positions flown through, for back-tracking
  // The current explore motion's inner waypoints, not yet known flown: flying ahead, a motion is
  // replaced before its end, and only the waypoints its trajectory had passed were flown through.
  std::vector<dynamics::Waypoint> unflown_;
};

}  // namespace scx::planners
