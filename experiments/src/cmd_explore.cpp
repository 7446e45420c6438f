// scx explore --config FILE [--set key=value]... [--record FILE] --out DIR
// Runs one mission and writes its metrics, summary, trajectory, maps and plots
// (experiments/mission_outputs.h).
#include <unistd.h>

#include <cstdio>
#include <iostream>
#include <memory>

#include <fmt/format.h>

#include "commands.h"
#include "scx/experiments/mission.h"
#include "scx/experiments/mission_outputs.h"

namespace scx::experiments {
namespace {

struct ExploreArgs {
  std::string config;
  std::vector<std::string> overrides;
  std::string record;
  std::string out;
};

// A one-line progress bar on a terminal: simulated time, coverage and speed-up.
void showProgress(const MissionProgress& p) {
  static int last_second = -1;
  const int second = static_cast<int>(p.sim_time);
  if (second == last_second) return;
  last_second = second;
  constexpr int kWidth = 30;
  const int filled = static_cast<int>(kWidth * p.sim_time / p.budget);
  std::fprintf(stderr, "\r[%s%s] %6.0f / %.0f s  C %5.1f %%  %5.1fx real time", std::string(filled, '#').c_str(),
               std::string(kWidth - filled, '.').c_str(), p.sim_time, p.budget, 100.0 * p.coverage,
               p.wall_time > 0 ? p.sim_time / p.wall_time : 0.0);
  if (p.sim_time >= p.budget) std::fprintf(stderr, "\n");
}

void runExplore(const ExploreArgs& args) {
  const Scenario scenario = Scenario::fromYaml(loadScenario(args.config, args.overrides));
  Mission mission(scenario, args.record);
  const bool terminal = ::isatty(STDERR_FILENO);
  const MissionResult result = mission.run(terminal ? showProgress : std::function<void(const MissionProgress&)>{});
  if (terminal) std::fprintf(stderr, "\n");
  writeMissionOutputs(mission, result, args.out);
  const MapMetrics& f = result.metrics.back().all;
  std::cout << fmt::format("mission: {:.0f} s simulated in {:.1f} s wall ({:.1f}x), {} collision(s); final C {:.3f}, "
                           "M {:.3f}, P {:.3f}\nwrote {}/{{metrics.csv, summary.json, trajectory.csv, nbv.csv, "
                           "maps, plots}}\n",
                           result.sim_time_s, result.wall_time_s, result.sim_time_s / std::max(1e-9, result.wall_time_s),
                           result.collision_time ? 1 : 0, f.C, f.M, f.P, args.out);
}

}  // namespace

void addExploreCommand(CLI::App& app) {
  auto args = std::make_shared<ExploreArgs>();
  CLI::App* cmd = app.add_subcommand("explore", "run one exploration mission from a scenario file");
  cmd->add_option("--config", args->config, "scenario YAML (experiments/configs/*.yaml)")->required()->transform(existingDataFile());
  cmd->add_option("--set", args->overrides, "override a config value: key.path=value (repeatable)");
  cmd->add_option("--record", args->record, "record frames, poses and predictions for replay studies");
  cmd->add_option("--out", args->out, "output directory")->required();
  cmd->callback([args] { runExplore(*args); });
}

}  // namespace scx::experiments
