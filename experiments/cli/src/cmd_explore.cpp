// scx explore --config FILE [--set key=value]... [--record FILE] [--force] [--progress] --out DIR
// Runs one mission and writes its metrics, summary, trajectory, maps and plots
// (experiments/mission_outputs.h), then the completion marker (experiments/run_folder.h).
// metrics.csv is rewritten (atomically) at every evaluation, with a progress line on stderr when it
// is a terminal or with --progress. SIGINT / SIGTERM ends the flight: the outputs are written with
// "completed": false in summary.json, no completion marker, and the command fails (exit 2).
#include <unistd.h>

#include <csignal>
#include <iostream>
#include <memory>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "commands.h"
#include "scx/core/error.h"
#include "scx/experiments/interrupt.h"
#include "scx/experiments/log.h"
#include "scx/experiments/mission.h"
#include "scx/experiments/mission_outputs.h"
#include "scx/experiments/run_folder.h"

namespace scx::experiments {
namespace {

struct ExploreArgs {
  std::string config;
  std::vector<std::string> overrides;
  std::string record;
  std::string out;
  bool force = false;
  bool progress = false;
};

// "explore: 120 / 900 s, C 0.412, M 0.315, wall 35 s (3.4x real time), ETA 3 min 48 s"
std::string progressLine(const MissionProgress& p) {
  const MapMetrics& m = p.metrics->back().all;
  const double rate = p.wall_time > 0 ? p.sim_time / p.wall_time : 0.0;
  return fmt::format("explore: {:.0f} / {:.0f} s, C {:.3f}, M {:.3f}, wall {} ({:.1f}x real time), ETA {}", p.sim_time,
                     p.budget, m.C, m.M, formatDuration(p.wall_time), rate,
                     rate > 0 ? formatDuration((p.budget - p.sim_time) / rate) : std::string("unknown"));
}

void runExplore(const ExploreArgs& args) {
  const Scenario scenario = Scenario::fromYaml(loadScenario(args.config, args.overrides));
  prepareRunFolder(args.out, args.force);
  const InterruptGuard interrupt;  // a Ctrl-C during the set-up stops the mission at its start
  Mission mission(scenario, args.record);
  spdlog::info("set-up: {} observable voxels of {:.3f} m", mission.groundTruth().observableCount(),
               mission.groundTruth().voxelSize());
  const bool show = args.progress || ::isatty(STDERR_FILENO);
  MissionObserver observer;
  observer.evaluated = [&](const MissionProgress& p) {
    writeMetricsCsv(*p.metrics, args.out + "/metrics.csv");  // atomic: a reader sees a whole file
    if (show) spdlog::info(progressLine(p));
  };
  observer.stop = [] { return interruptSignal() != 0; };
  const MissionResult result = mission.run(observer);
  writeMissionOutputs(mission, result, args.out);
  if (!result.completed)
    throw Error(fmt::format(
        "mission stopped by {} at {:.1f} of {:.0f} s; wrote what it had to {} (summary.json: "
        "\"completed\": false)",
        interruptSignal() == SIGINT ? "SIGINT" : "SIGTERM", result.sim_time_s, scenario.mission.budget_s, args.out));
  markRunFinished(args.out, {args.config, args.overrides, args.record});
  const MapMetrics& f = result.metrics.back().all;
  std::cout << fmt::format(
      "mission: {:.0f} s simulated in {:.1f} s wall ({:.1f}x), {} collision(s); final C {:.3f}, "
      "M {:.3f}, P {:.3f}\nwrote {}/{{metrics.csv, summary.json, trajectory.csv, motions.csv, "
      "maps, plots}}\n",
      result.sim_time_s, result.wall_time_s, result.sim_time_s / std::max(1e-9, result.wall_time_s),
      result.collision_time ? 1 : 0, f.C, f.M, f.P, args.out);
}

}  // namespace

void addExploreCommand(CLI::App& app) {
  auto args = std::make_shared<ExploreArgs>();
  CLI::App* cmd = app.add_subcommand("explore", "run one exploration mission from a scenario file");
  cmd->add_option("--config", args->config, "scenario YAML (experiments/configs/*.yaml)")
      ->required()
      ->transform(existingDataFile());
  cmd->add_option("--set", args->overrides, "override a config value: key.path=value (repeatable)");
  cmd->add_option("--record", args->record, "record frames, poses and predictions for replay studies");
  cmd->add_option("--out", args->out, "output directory (new or empty)")->required();
  cmd->add_flag("--force", args->force, "write into a non-empty --out, replacing scx's own files there (others stay)");
  cmd->add_flag("--progress", args->progress,
                "a progress line per evaluation period on stderr also when stderr is no terminal");
  cmd->callback([args] { runExplore(*args); });
}

}  // namespace scx::experiments
