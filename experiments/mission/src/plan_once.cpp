#include "scx/experiments/plan_once.h"

#include <chrono>
#include <cmath>

#include "scx/planners/gain.h"

namespace scx::experiments {

PlanOutcome planOnce(const Mission& mission, const planners::MapView& view,
                     const planners::ExplorationPlannerOptions& options, uint64_t seed,
                     const planners::RobotState& state, double budget_s) {
  const auto start = std::chrono::steady_clock::now();
  planners::ExplorationPlanner planner(options, seed);
  PlanOutcome out;
  out.kind = options.kind;
  out.unit = planner.entry().budget_unit;
  out.budget = planner.budget(budget_s);
  planners::MapView v = view;
  v.ground_truth = planner.plansOnGroundTruth() ? &mission.groundTruth() : nullptr;
  out.motion = planner.step(v, state, out.budget);
  out.plan_wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  out.data = planner.strategy()->data();
  out.parameters = planner.strategy()->parameters();
  out.spent = planner.strategy()->spent();
  if (out.motion) out.true_gain = trueViewGain(mission, view, out.motion->path.back());
  return out;
}

double trueViewGain(const Mission& mission, const planners::MapView& view, const dynamics::Waypoint& pose) {
  const planners::ExplorationPlannerOptions& o = mission.scenario().planner;
  planners::PlanningMap truth(o.bounds, view.map->voxelSize());
  truth.updateFromGroundTruth(mission.groundTruth(), *view.map, pose.position,
                              o.gain.ray_casting.range + 2.0 * view.map->voxelSize());
  planners::GainOptions options = o.gain;
  options.kind = "sc";
  options.ray_casting.mode = "blocking";
  planners::GainEvaluator gain(truth, options);
  std::vector<planners::VisibleVoxel> visible;
  gain.evaluate(pose.position, pose.yaw, visible);
  // The window of sections centred on the pose's yaw.
  const int n = options.yaw_sections;
  const int first = static_cast<int>(std::lround(pose.yaw / (2.0 * M_PI / n) - 0.5 * options.yaw_window));
  double sum = 0.0;
  for (const auto& v : visible)
    if (((v.section - first) % n + n) % n < options.yaw_window)
      sum += v.weight * gain.entry().value(truth.code(v.index));
  return sum;
}

nlohmann::json planJson(const PlanOutcome& o, const planners::RobotState& state, double budget_s) {
  nlohmann::json j;
  j["kind"] = o.kind;
  j["parameters"] = o.parameters;
  j["state"] = {{"position", {state.position.x(), state.position.y(), state.position.z()}},
                {"yaw", state.yaw},
                {"time_s", state.time}};
  j["budget"] = {{"seconds", budget_s}, {"units", o.budget}, {"unit", o.unit}, {"spent", o.spent}};
  j["target"] = nullptr;
  if (o.motion) {
    nlohmann::json path = nlohmann::json::array();
    for (const auto& w : o.motion->path) path.push_back({w.position.x(), w.position.y(), w.position.z(), w.yaw});
    j["target"] = {{"kind", planners::toString(o.motion->kind)},
                   {"path", path},
                   {"utility", o.motion->utility},
                   {"predicted_gain", o.motion->gain},
                   {"cost_s", o.motion->cost},
                   {"duration_s", o.motion->trajectory.endTime() - state.time},
                   {"backend", o.motion->trajectory_backend},
                   {"true_gain", o.true_gain}};
  }
  nlohmann::json candidates = nlohmann::json::array();
  for (const auto& c : o.data.candidates)
    candidates.push_back({{"id", c.id},
                          {"parent", c.parent},
                          {"cluster", c.cluster},
                          {"position", {c.position.x(), c.position.y(), c.position.z()}},
                          {"yaw", c.yaw},
                          {"gain", c.gain},
                          {"cost_s", c.cost},
                          {"utility", c.utility}});
  j["candidates"] = candidates;
  nlohmann::json clusters = nlohmann::json::array();
  for (const auto& c : o.data.clusters)
    clusters.push_back(
        {{"id", c.id}, {"centroid", {c.centroid.x(), c.centroid.y(), c.centroid.z()}}, {"voxels", c.voxels.size()}});
  j["clusters"] = clusters;
  j["tour"] = o.data.tour;
  j["chosen"] = o.data.chosen;
  return j;
}

}  // namespace scx::experiments
