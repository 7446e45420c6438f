#pragma once
// What a planner kind implements (registry.h picks it by planner.kind): the smallest interface a
// receding-horizon exploration planner needs. ExplorationPlanner keeps what all kinds share (the
// planning-map snapshot, the collision checker, the gain evaluator, reaching a target, recovery and
// back-tracking, the trajectory back-end) and drives a kind's strategy so:
//   start(root)            plant at the robot's state, forgetting earlier plans (also after recovery)
//   spend(budget)          do `budget` units of work in the kind's own unit (PlannerEntry::budget_unit:
//                          sampling attempts, candidate evaluations); never wall-clock time
//   mapChanged(center, r)  the snapshot was refreshed within r of center (infinite r: everywhere)
//   next(from)             the next target, a path from `from` whose every segment is valid for the
//                          collision checker, or none: once the robot reached its target (`from` at
//                          rest; none makes the caller recover) or, planning ahead, at the state the
//                          robot will have when the current trajectory is left (`from` moving)
//   targetObsolete()       whether the target of the last next() is no longer worth flying to (the
//                          map has changed what it was chosen for): flying ahead, ask next() anew
//   data()                 the planning data (planning_data.h): the tree as it is, or the frontier
//                          viewpoints of the last next(); `chosen` the last target
//   parameters()           name -> value of the kind's parameters (its options section; for an OMPL
//                          planner, its declared ParamSet)
//   setParameter(n, v)     sets one of them (scx::Error naming an unknown one or a bad value)
// Every draw comes from the context's rng: same (map, state, seed, budget), same result.
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <ompl/base/SpaceInformation.h>

#include "scx/core/any_options.h"
#include "scx/core/rng.h"
#include "scx/dynamics/trajectory.h"
#include "scx/dynamics/velocity_ramp.h"
#include "scx/planners/collision_checker.h"
#include "scx/planners/gain.h"
#include "scx/planners/planning_data.h"
#include "scx/planners/planning_map.h"

namespace scx::planners {

struct ExplorationPlannerOptions;

// What the planner shares with its strategy; everything outlives the strategy.
struct StrategyContext {
  const ExplorationPlannerOptions& options;
  const core::AnyOptions& kind_options;  // the kind's options section (its registry entry's type)
  const PlanningMap& map;
  const CollisionChecker& checker;
  GainEvaluator& gain;
  core::Rng& rng;
  ompl::base::SpaceInformationPtr si;  // R^3 x SO(2) on the checker (ompl_space.h)
  std::string section;                 // the kind's options section ("planner.tree"), for errors
};

struct PlannerTarget {
  std::vector<dynamics::Waypoint> path;  // from the robot's pose to the target, at least two waypoints
  double utility = 0.0;                  // what the planner ranked it by
  double gain = 0.0;                     // the planner's score of the target's view
  double cost = 0.0;                     // [s] the planner's estimate of the time to get there
};

class ExplorationStrategy {
 public:
  virtual ~ExplorationStrategy() = default;
  virtual void start(const dynamics::Waypoint& root) = 0;
  virtual void spend(int budget) = 0;
  virtual size_t spent() const = 0;  // budget units spent since construction
  virtual void mapChanged(const Eigen::Vector3d& center, double radius) = 0;
  virtual std::optional<PlannerTarget> next(const dynamics::TrajectoryPoint& from) = 0;
  virtual bool targetObsolete() const { return false; }
  virtual PlanningData data() const = 0;
  virtual std::map<std::string, std::string> parameters() const = 0;
  virtual void setParameter(const std::string& name, const std::string& value) = 0;
};

}  // namespace scx::planners
