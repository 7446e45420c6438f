#pragma once
// One planning step from a fresh planner on a fixed map and robot state: what `scx plan` writes and
// the open-loop comparison of planners scores (notebooks_cpp/open_loop_planners.cpp). The planner
// gets the budget of budget_s simulated seconds in its kind's unit and starts empty, as a mission's
// planner would after budget_s seconds.
#include <cstdint>
#include <map>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "scx/experiments/mission.h"
#include "scx/planners/exploration_planner.h"

namespace scx::experiments {

struct PlanOutcome {
  std::string kind;
  std::optional<planners::PlannedMotion> motion;  // none: nothing was worth a visit
  planners::PlanningData data;
  std::map<std::string, std::string> parameters;
  std::string unit;        // of the budget
  int budget = 0;          // units granted
  size_t spent = 0;        // units spent
  double true_gain = 0.0;  // of the view at the motion's end (trueViewGain); 0 without one
  double plan_wall_s = 0.0;
};

PlanOutcome planOnce(const Mission& mission, const planners::MapView& view,
                     const planners::ExplorationPlannerOptions& options, uint64_t seed,
                     const planners::RobotState& state, double budget_s);

// The observable voxels not yet measured in `view` that the camera would see from `pose` (the
// oracle's `sc` gain on the ground truth with blocking rays, in the window of the pose's yaw): what
// a view truly adds.
double trueViewGain(const Mission& mission, const planners::MapView& view, const dynamics::Waypoint& pose);

// The outcome as plan.json's keys kind, parameters, budget, target, candidates, clusters, tour,
// chosen (README: "Planners on identical maps").
nlohmann::json planJson(const PlanOutcome& outcome, const planners::RobotState& state, double budget_s);

}  // namespace scx::experiments
