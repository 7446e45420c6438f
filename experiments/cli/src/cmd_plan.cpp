// scx plan --config FILE [--set key=value]... (--maps RUN_DIR | --replay RECORDING --at T)
//          [--pose x,y,z,yaw_deg] [--budget-s S] --out DIR
// Runs the scenario's planner once, fresh, on a fixed map: the one a run saved (RUN_DIR/measured.map
// and sc_layer.map, the robot at the last row of RUN_DIR/trajectory.csv) or the one a recording had
// at sim time T (its frames and completions re-fused up to T, the robot where it was then); --pose
// puts the robot elsewhere. The planner gets the budget of S simulated seconds in its own unit
// (registry.h), from an empty start, as a mission's planner would have after S seconds.
// Writes DIR/plan.json (README: "Planners on identical maps") and DIR/candidates.ply.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "scx/core/error.h"
#include "scx/core/files.h"
#include "scx/experiments/mission.h"
#include "scx/experiments/mission_outputs.h"
#include "scx/experiments/plan_once.h"

namespace scx::experiments {
namespace {

struct PlanArgs {
  std::string config;
  std::vector<std::string> overrides;
  std::string maps;
  std::string replay;
  double at = -1.0;
  std::string pose;
  double budget_s = 2.0;
  std::string out;
};

planners::RobotState lastTrajectoryState(const std::string& run_dir) {
  const std::string path = run_dir + "/trajectory.csv";
  std::ifstream in(path);
  if (!in) throw Error(path + ": cannot be read (the run directory of `scx explore`?)");
  std::string line, last;
  std::getline(in, line);
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  std::istringstream row(last);
  planners::RobotState s;
  char comma;
  if (!(row >> s.time >> comma >> s.position.x() >> comma >> s.position.y() >> comma >> s.position.z() >> comma >>
        s.yaw))
    throw Error(path + ": no state rows (expected time_s,x,y,z,yaw_rad,...)");
  return s;
}

planners::RobotState parsePose(const std::string& text, double time) {
  std::istringstream in(text);
  planners::RobotState s;
  double yaw_deg;
  char c1, c2, c3;
  if (!(in >> s.position.x() >> c1 >> s.position.y() >> c2 >> s.position.z() >> c3 >> yaw_deg) || c1 != ',' ||
      c2 != ',' || c3 != ',' || !std::isfinite(s.position.sum() + yaw_deg))
    throw Error("--pose: expected x,y,z,yaw_deg, got '" + text + "'");
  s.yaw = yaw_deg * M_PI / 180.0;
  s.time = time;
  return s;
}

void writeCandidatesPly(const planners::PlanningData& data, const std::string& path) {
  double top = 0.0;
  for (const auto& c : data.candidates) top = std::max(top, c.utility);
  std::ostringstream out;
  out << "ply\nformat ascii 1.0\ncomment scx plan candidates: blue (low utility) to red (high), the chosen one green\n"
      << "element vertex " << data.candidates.size()
      << "\nproperty float x\nproperty float y\nproperty float z\nproperty uchar red\nproperty uchar green\n"
      << "property uchar blue\nend_header\n";
  for (const auto& c : data.candidates) {
    const double u = top > 0 ? std::clamp(c.utility / top, 0.0, 1.0) : 0.0;
    const bool chosen = c.id == data.chosen;
    out << fmt::format("{:.4f} {:.4f} {:.4f} {} {} {}\n", c.position.x(), c.position.y(), c.position.z(),
                       chosen ? 0 : static_cast<int>(255 * u), chosen ? 255 : 0,
                       chosen ? 0 : static_cast<int>(255 * (1 - u)));
  }
  core::writeTextAtomic(path, out.str());
}

void runPlan(const PlanArgs& args) {
  if (args.maps.empty() == args.replay.empty())
    throw Error("plan: give exactly one of --maps RUN_DIR and --replay FILE");
  if (!args.replay.empty() && !(args.at > 0.0)) throw Error("--at: a positive sim time [s] is needed with --replay");
  if (!(args.budget_s >= 0.0 && args.budget_s <= 3600.0)) throw Error("--budget-s: must be in [0, 3600] s");
  YAML::Node root = loadScenario(args.config, args.overrides);
  if (!args.replay.empty()) {
    root["mission"]["replay"] = args.replay;
    root["mission"]["budget_s"] = args.at;
  }
  const Scenario scenario = Scenario::fromYaml(root);
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  Mission mission(scenario);
  planners::RobotState state;
  if (!args.replay.empty()) {
    const MissionResult replayed = mission.run();
    const dynamics::MavState& last = replayed.flown.back();
    state = {last.position, last.yaw, last.time};
  } else {
    mission.loadMaps(args.maps);
    state = lastTrajectoryState(args.maps);
  }
  if (!args.pose.empty()) state = parsePose(args.pose, state.time);
  const planners::MapView view = mission.plannerView();
  const auto t1 = Clock::now();

  const PlanOutcome outcome = planOnce(mission, view, mission.scenario().planner, scenario.seed, state, args.budget_s);

  nlohmann::json j = planJson(outcome, state, args.budget_s);
  j["config"] = yamlToJson(scenario.resolved);
  j["source"] = args.replay.empty() ? nlohmann::json{{"maps", args.maps}}
                                    : nlohmann::json{{"replay", args.replay}, {"at_s", args.at}};
  j["timings_s"] = {{"maps", std::chrono::duration<double>(t1 - t0).count()}, {"plan", outcome.plan_wall_s}};
  core::makeDirectories(args.out);
  core::writeTextAtomic(args.out + "/plan.json", j.dump(2) + "\n");
  writeCandidatesPly(outcome.data, args.out + "/candidates.ply");
  const auto& motion = outcome.motion;
  std::cout << fmt::format(
      "plan: {} with {} {} from ({:.2f}, {:.2f}, {:.2f}): {}; {} candidates\nwrote {}/{{plan.json, "
      "candidates.ply}}\n",
      outcome.kind, outcome.budget, outcome.unit, state.position.x(), state.position.y(), state.position.z(),
      motion ? fmt::format("{} to ({:.2f}, {:.2f}, {:.2f}), utility {:.4g}", planners::toString(motion->kind),
                           motion->path.back().position.x(), motion->path.back().position.y(),
                           motion->path.back().position.z(), motion->utility)
             : std::string("no motion"),
      outcome.data.candidates.size(), args.out);
}

}  // namespace

void addPlanCommand(CLI::App& app) {
  auto args = std::make_shared<PlanArgs>();
  CLI::App* cmd = app.add_subcommand("plan", "run the scenario's planner once on a saved or replayed map");
  cmd->add_option("--config", args->config, "scenario YAML (experiments/configs/*.yaml)")
      ->required()
      ->transform(existingDataFile());
  cmd->add_option("--set", args->overrides, "override a config value: key.path=value (repeatable)");
  cmd->add_option("--maps", args->maps, "run directory of `scx explore` (measured.map, sc_layer.map, trajectory.csv)");
  cmd->add_option("--replay", args->replay, "recording of `scx explore --record`");
  cmd->add_option("--at", args->at, "sim time [s] of the recording to plan at");
  cmd->add_option("--pose", args->pose, "robot pose x,y,z,yaw_deg (default: where the run was)");
  cmd->add_option("--budget-s", args->budget_s, "the planner's budget, in simulated seconds of its rate (default 2)");
  cmd->add_option("--out", args->out, "output directory")->required();
  cmd->callback([args] { runPlan(*args); });
}

}  // namespace scx::experiments
