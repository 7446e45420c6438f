#include "scx/planners/exploration_planner.h"

#include <cmath>
#include <limits>

#include <ompl/base/PlannerTerminationCondition.h>

#include "scx/core/error.h"
#include "scx/planners/ompl_space.h"

namespace scx::planners {
const char* toString(MotionKind kind) {
  switch (kind) {
    case MotionKind::Explore:
      return "explore";
    case MotionKind::Turn:
      return "turn";
    default:
      return "backtrack";
  }
}

void ExecutionOptions::read(core::ConfigNode node) {
  node.get("reach_distance", reach_distance);
  node.get("reach_yaw", reach_yaw);
  node.get("reach_timeout", reach_timeout);
  node.get("recovery_yaw", recovery_yaw);
  node.get("recovery_turns", recovery_turns);
  node.get("map_update_radius", map_update_radius);
  node.finish();
}

void ExecutionOptions::validate(const std::string& path) const {
  core::require(reach_distance > 0.0, path + ".reach_distance", "must be positive");
  core::require(reach_yaw > 0.0, path + ".reach_yaw", "must be positive");
  core::require(reach_timeout >= 0.0, path + ".reach_timeout", "must not be negative");
  core::require(recovery_yaw > 0.0 && recovery_yaw < M_PI, path + ".recovery_yaw", "must be in (0, pi)");
  core::require(recovery_turns >= 0, path + ".recovery_turns", "must not be negative");
  core::require(map_update_radius > 0.0, path + ".map_update_radius", "must be positive");
}

void ExplorationPlannerOptions::read(core::ConfigNode node) {
  node.getChoice("kind", kind, plannerKinds());
  bounds.read(node.child("bounds"));
  tree.read(node.child("tree"));
  gain.read(node.child("gain"));
  collision.read(node.child("collision"));
  limits.read(node.child("limits"));
  trajectory.read(node.child("trajectory"));
  execution.read(node.child("execution"));
  node.finish();
}

void ExplorationPlannerOptions::validate(const std::string& path) const {
  plannerEntry(kind, path + ".kind");
  bounds.validate(path + ".bounds");
  tree.validate(path + ".tree");
  gain.validate(path + ".gain");
  collision.validate(path + ".collision");
  limits.validate(path + ".limits");
  trajectory.validate(path + ".trajectory");
  execution.validate(path + ".execution");
}

ExplorationPlanner::ExplorationPlanner(const ExplorationPlannerOptions& options, uint64_t seed)
    : options_(options), rng_(seed) {
  options_.validate("planner");
  plannerEntry(options_.kind, "planner.kind").configure(options_);
  backend_ = makeTrajectoryBackend(options_.trajectory, options_.limits);
}

ExplorationPlanner::~ExplorationPlanner() = default;

int ExplorationPlanner::samplingAttempts(double dt) {
  attempt_credit_ += options_.tree.sampling_attempts_per_second * dt;
  const double whole = std::floor(attempt_credit_);
  attempt_credit_ -= whole;
  return static_cast<int>(whole);
}

void ExplorationPlanner::refreshMap(const MapView& view, const Eigen::Vector3d& robot, double radius) {
  core::require(view.map != nullptr, "planner", "the map view holds no hierarchical map");
  if (plannerEntry(options_.kind, "planner.kind").ground_truth) {
    core::require(view.ground_truth != nullptr, "planner 'oracle'", "needs the ground truth in the map view");
    map_->updateFromGroundTruth(*view.ground_truth, *view.map, robot, radius);
  } else {
    map_->updateFromMap(*view.map, view.esdf, robot, radius);
  }
  revision_ = view.revision;
}

void ExplorationPlanner::start(const MapView& view, const RobotState& state) {
  core::require(view.map != nullptr, "planner", "the map view holds no hierarchical map");
  core::require(view.esdf != nullptr || !backend_->needsEsdf(), "planner.trajectory.backend",
                "'" + backend_->name() + "' needs an ESDF for its clearance term and the measured layer (map.measured.kind) "
                "has none; set planner.trajectory.ceres.clearance_weight: 0 or use a tsdf layer");
  map_ = std::make_unique<PlanningMap>(options_.bounds, view.map->voxelSize());
  refreshMap(view, state.position, std::numeric_limits<double>::infinity());
  checker_ = std::make_unique<CollisionChecker>(*map_, options_.collision);
  checker_->setRobotPosition(state.position);
  gain_ = std::make_unique<GainEvaluator>(*map_, options_.gain);
  si_ = makeSpaceInformation(options_.bounds, rng_, *checker_);
  planner_ = std::make_shared<NbvPlanner>(si_, options_.tree, *gain_, options_.limits, rng_);
  planner_->setup();
  planner_->reset({state.position, state.yaw});
}

bool ExplorationPlanner::reached(const RobotState& state) const {
  if (!has_target_) return true;
  if (state.time >= target_end_time_ + options_.execution.reach_timeout) return true;
  return (state.position - target_.position).norm() <= options_.execution.reach_distance &&
         std::abs(dynamics::angleDifference(state.yaw, target_.yaw)) <= options_.execution.reach_yaw;
}

PlannedMotion ExplorationPlanner::motion(MotionKind kind, const RobotState& state, const dynamics::Waypoint& target,
                                         const MapView& view) {
  PlannedMotion m;
  m.kind = kind;
  m.path = {{state.position, state.yaw}, target};
  dynamics::TrajectoryPoint from;  // on arrival, the robot is at rest
  from.time = state.time;
  from.position = state.position;
  from.yaw = state.yaw;
  TimedPath timed = backend_->plan(from, {target}, {checker_.get(), view.esdf});
  m.trajectory = std::move(timed.trajectory);
  m.backend = std::move(timed.backend);
  m.fallback = timed.fallback;
  has_target_ = true;
  target_ = target;
  target_end_time_ = m.trajectory.endTime();
  return m;
}

std::optional<PlannedMotion> ExplorationPlanner::step(const MapView& view, const RobotState& state,
                                                      int sampling_attempts) {
  if (!planner_)
    start(view, state);
  else if (view.revision != revision_)
    refreshMap(view, state.position, options_.execution.map_update_radius);
  checker_->setRobotPosition(state.position);

  const size_t until = planner_->attempts() + static_cast<size_t>(std::max(0, sampling_attempts));
  planner_->solve(ompl::base::PlannerTerminationCondition([&] { return planner_->attempts() >= until; }));
  if (!reached(state)) return std::nullopt;

  planner_->refresh(state.position);
  const dynamics::Waypoint from{state.position, state.yaw};
  const int next = planner_->advanceRoot();
  if (next != -1) {
    turns_ = 0;
    executed_.push_back(from);
    const TreeNode& n = planner_->tree().node(next);
    PlannedMotion m = motion(MotionKind::Explore, state, {n.position, n.yaw}, view);
    m.utility = n.utility;
    return m;
  }
  // Recovery: turn in place, then back-track along the executed path.
  dynamics::Waypoint target = from;
  MotionKind kind = MotionKind::Turn;
  if (turns_ < options_.execution.recovery_turns || executed_.empty()) {
    target.yaw = dynamics::angleDifference(state.yaw + options_.execution.recovery_yaw, 0.0);
    ++turns_;
  } else {
    target = executed_.back();
    executed_.pop_back();
    kind = MotionKind::Backtrack;
    turns_ = 0;
  }
  planner_->reset(target);
  return motion(kind, state, target, view);
}

}  // namespace scx::planners
