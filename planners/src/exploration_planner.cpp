#include "scx/planners/exploration_planner.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "path_shortcut.h"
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

const std::vector<std::string>& ExecutionOptions::replanModes() {
  static const std::vector<std::string> names{"on_arrival", "ahead"};
  return names;
}

const std::vector<std::string>& ExplorationPlannerOptions::completionSources() {
  static const std::vector<std::string> names{"map", "ground_truth"};
  return names;
}

void ExplorationPlannerOptions::check(const std::string& path) const {
  const PlannerEntry& entry = plannerEntry(kind, path + ".kind");
  core::require(execution.replan != "ahead" ||
                    trajectoryBackendEntry(trajectory.backend, path + ".trajectory.backend").starts_moving,
                path + ".execution.replan",
                "'ahead' needs a trajectory back-end that starts from a moving state, and " + path +
                    ".trajectory.backend '" + trajectory.backend + "' brakes to rest first (use ceres)");
  if (entry.check) entry.check(*this, path);
}

const core::AnyOptions& ExplorationPlannerOptions::kindOptions() const {
  const std::string section = plannerEntry(kind, "planner.kind").options;
  for (const PlannerSection& s : kind_sections)
    if (s.name == section) return s.options;
  throw Error("planner." + section + ": no such options section");
}

ExplorationPlanner::ExplorationPlanner(const ExplorationPlannerOptions& options, uint64_t seed)
    : options_(options), entry_(plannerEntry(options.kind, "planner.kind")), rng_(seed) {
  options_.validate("planner");
  trajectory_ = makeTrajectoryBackend(options_.trajectory, options_.limits);
}

ExplorationPlanner::~ExplorationPlanner() = default;

int ExplorationPlanner::budget(double dt) {
  budget_credit_ += entry_.budget_rate(options_.kindOptions()) * dt;
  const double whole = std::floor(budget_credit_);
  budget_credit_ -= whole;
  return static_cast<int>(whole);
}

void ExplorationPlanner::refreshMap(const MapView& view, const Eigen::Vector3d& robot, double radius) {
  core::require(view.map != nullptr, "planner", "the map view holds no hierarchical map");
  if (plansOnGroundTruth()) {
    core::require(view.ground_truth != nullptr, entry_.ground_truth ? "planner.kind" : "planner.completions",
                  "'" + (entry_.ground_truth ? options_.kind : options_.completions) +
                      "' needs the ground truth in the map view");
    map_->updateFromGroundTruth(*view.ground_truth, *view.map, robot, radius);
  } else {
    map_->updateFromMap(*view.map, view.esdf, robot, radius);
  }
  revision_ = view.revision;
  if (strategy_) strategy_->mapChanged(robot, radius);
}

void ExplorationPlanner::start(const MapView& view, const RobotState& state) {
  core::require(view.map != nullptr, "planner", "the map view holds no hierarchical map");
  core::require(view.esdf != nullptr || !trajectory_->needsEsdf(), "planner.trajectory.backend",
                "'" + trajectory_->name() +
                    "' needs an ESDF for its clearance term and the measured layer (map.measured.kind) "
                    "has none; set planner.trajectory.ceres.clearance_weight: 0 or use a tsdf layer");
  map_ = std::make_unique<PlanningMap>(options_.bounds, view.map->voxelSize());
  refreshMap(view, state.position, std::numeric_limits<double>::infinity());
  checker_ = std::make_unique<CollisionChecker>(*map_, options_.collision);
  checker_->setRobotPosition(state.position);
  gain_ = std::make_unique<GainEvaluator>(*map_, options_.gain);
  si_ = makeSpaceInformation(options_.bounds, rng_, *checker_);
  strategy_ = entry_.make({options_, options_.kindOptions(), *map_, *checker_, *gain_, rng_, si_,
                           std::string("planner.") + entry_.options});
  strategy_->mapChanged(state.position, std::numeric_limits<double>::infinity());
  strategy_->start({state.position, state.yaw});
}

bool ExplorationPlanner::reached(const RobotState& state) const {
  if (!has_target_) return true;
  if (state.time >= current_.endTime() + options_.execution.reach_timeout) return true;
  return (state.position - target_.position).norm() <= options_.execution.reach_distance &&
         std::abs(dynamics::angleDifference(state.yaw, target_.yaw)) <= options_.execution.reach_yaw;
}

bool ExplorationPlanner::plansAhead(const RobotState& state) const {
  const ExecutionOptions& e = options_.execution;
  if (e.replan != "ahead" || !has_target_ || current_kind_ != MotionKind::Explore) return false;
  return (!asked_ahead_ && current_.endTime() - state.time <= e.horizon) ||
         (e.replan_period > 0.0 && state.time >= next_ask_ - 1e-9) || strategy_->targetObsolete();
}

void ExplorationPlanner::recordFlown(const dynamics::TrajectoryPoint& from) {
  const bool at_rest = from.velocity.norm() == 0.0;
  const std::vector<dynamics::TrajectoryPoint>& samples = current_.samples();
  for (const dynamics::Waypoint& w : unflown_) {
    if (!at_rest) {  // passed when the trajectory's sample nearest to it is behind the robot
      const auto nearest = std::min_element(samples.begin(), samples.end(), [&](const auto& a, const auto& b) {
        return (a.position - w.position).squaredNorm() < (b.position - w.position).squaredNorm();
      });
      if (nearest == samples.end() || nearest->time > from.time) break;
    }
    executed_.push_back(w);
  }
  unflown_.clear();
  while (executed_.size() > static_cast<size_t>(options_.execution.backtrack_depth)) executed_.pop_front();
}

std::optional<PlannedMotion> ExplorationPlanner::motion(MotionKind kind, const dynamics::TrajectoryPoint& from,
                                                        std::vector<dynamics::Waypoint> path, const MapView& view,
                                                        bool optional) {
  PlannedMotion m;
  m.kind = kind;
  m.path = std::move(path);
  TimedPath timed = trajectory_->plan(from, {m.path.begin() + 1, m.path.end()}, {checker_.get(), view.esdf});
  if (optional && timed.fallback != Fallback::None) return std::nullopt;
  recordFlown(from);
  const bool fly_on = timed.fallback != Fallback::None && from.velocity.norm() > 0.0 &&
                      !checker_->isTrajectoryValid(timed.trajectory.samples());
  if (fly_on) {
    // A fallback from a moving state brakes straight ahead and flies straight on from where it
    // stops, through space no check has seen. The current trajectory ends at rest at its target:
    // where the map still leaves it free, the robot flies on along it to plan there on arrival,
    // else it brakes; the strategy starts anew where the robot will stop.
    const dynamics::Trajectory rest = current_.after(from.time);
    const bool free = checker_->isTrajectoryValid(rest.samples());
    timed.trajectory = free ? rest : dynamics::brakingTrajectory(from, options_.limits);
    timed.backend = free ? kCurrentTrajectory : kBraking;
    const dynamics::TrajectoryPoint& stop = timed.trajectory.samples().back();
    m.path = {m.path.front(), free ? target_ : dynamics::Waypoint{stop.position, stop.yaw}};
    strategy_->start(m.path.back());
  }
  m.trajectory = std::move(timed.trajectory);
  m.trajectory_backend = std::move(timed.backend);
  m.fallback = timed.fallback;
  has_target_ = true;
  target_ = m.path.back();
  current_kind_ = kind;
  current_ = m.trajectory;
  asked_ahead_ = fly_on;
  next_ask_ = from.time + options_.execution.replan_period;
  return m;
}

std::optional<PlannedMotion> ExplorationPlanner::startupTurn(const RobotState& state, const MapView& view) {
  const double turn = options_.execution.startup_turn;
  const int pieces = static_cast<int>(std::ceil(turn / (0.5 * M_PI) - 1e-9));
  std::vector<dynamics::Waypoint> path{{state.position, state.yaw}};
  for (int k = 1; k <= pieces; ++k)
    path.push_back({state.position, dynamics::angleDifference(state.yaw + turn * k / pieces, 0.0)});
  strategy_->start(path.back());
  return motion(MotionKind::Turn, dynamics::TrajectoryPoint::atRest(state.time, state.position, state.yaw),
                std::move(path), view);
}

std::optional<PlannedMotion> ExplorationPlanner::step(const MapView& view, const RobotState& state, int budget) {
  const bool map_changed = strategy_ && view.revision != revision_;
  if (!strategy_)
    start(view, state);
  else if (map_changed)
    refreshMap(view, state.position, options_.execution.map_update_radius);
  checker_->setRobotPosition(state.position);

  strategy_->spend(std::max(0, budget));
  const bool arrived = reached(state);
  // Flying ahead commits to trajectories of several segments through space the map has since seen
  // more of: one the updated map blocks is replaced at once, from the robot's state on it.
  const bool blocked = map_changed && !arrived && options_.execution.replan == "ahead" &&
                       !checker_->isTrajectoryValid(current_.after(state.time).samples());
  const bool ahead = !arrived && (blocked || plansAhead(state));
  if (!arrived && !ahead) return std::nullopt;
  if (!started_up_) {
    started_up_ = true;
    if (options_.execution.startup_turn > 0.0) return startupTurn(state, view);
  }

  // On arrival the robot starts from rest at its pose; ahead, from where its trajectory has it now,
  // also where it arrives (within reach_distance) while that trajectory still moves it.
  const dynamics::TrajectoryPoint rest = dynamics::TrajectoryPoint::atRest(state.time, state.position, state.yaw);
  const bool still_moving = options_.execution.replan == "ahead" && has_target_ && state.time < current_.endTime() &&
                            current_.sample(state.time).velocity.norm() > 0.0;
  const dynamics::TrajectoryPoint start = ahead || still_moving ? current_.sample(state.time) : rest;
  asked_ahead_ = ahead && current_.endTime() - state.time <= options_.execution.horizon;
  if (ahead) next_ask_ = state.time + options_.execution.replan_period;
  // Asked while the current trajectory is neither blocked nor near its end (the replan period, an
  // obsolete target), a target whose trajectory only the fallback can time is not worth a stop: the
  // current trajectory is flown on.
  const bool optional = ahead && !blocked && current_.endTime() - state.time > options_.execution.horizon;
  if (auto next = strategy_->next(start)) {
    turns_ = 0;
    if (options_.execution.shortcut) next->path = shortcutPath(next->path, *checker_);
    std::optional<PlannedMotion> planned = motion(MotionKind::Explore, start, std::move(next->path), view, optional);
    if (!planned) return std::nullopt;
    PlannedMotion& m = *planned;
    // Back-tracking retraces the path itself: a straight line back to its start may cross walls.
    // (recordFlown trims the executed path before recovery reads it)
    executed_.push_back(m.path.front());
    unflown_.assign(m.path.begin() + 1, m.path.end() - 1);
    m.utility = next->utility;
    m.gain = next->gain;
    m.cost = next->cost;
    return planned;
  }
  if (blocked) {  // no next target: the current one anew from here (or flying on, or braking)
    strategy_->start(target_);
    return motion(current_kind_, start, {{start.position, start.yaw}, target_}, view);
  }
  if (ahead) return std::nullopt;  // fly the current motion to its end; recover there if need be
  // Recovery (from rest): turn in place, then back-track along the executed path.
  recordFlown(dynamics::TrajectoryPoint::atRest(state.time, state.position, state.yaw));
  const dynamics::Waypoint from{state.position, state.yaw};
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
  strategy_->start(target);
  return motion(kind, rest, {from, target}, view);
}

}  // namespace scx::planners
