// scx sweep --config SWEEP.yaml [--jobs N] [--shard i/N] [--worlds A,B] [--seeds 0,1] [--set key=value]... --out DIR
// Runs the cross product of a sweep file (experiments/sweep.h), one `scx explore` process per run.
#include <unistd.h>

#include <iostream>
#include <memory>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "commands.h"
#include "scx/core/error.h"
#include "scx/experiments/sweep.h"

namespace scx::experiments {
namespace {

struct SweepArgs {
  std::string config;
  int jobs = 1;
  std::string shard = "0/1";
  std::vector<std::string> overrides;
  std::vector<std::string> worlds;
  std::vector<unsigned long long> seeds;
  std::string out;
};

void runSweepCommand(const SweepArgs& args) {
  const SweepSpec spec = selectRuns(loadSweep(args.config), args.worlds, args.seeds);
  SweepOptions options;
  options.jobs = args.jobs;
  parseShard(args.shard, options.shard_index, options.shard_count);
  // Every run executes the very binary this sweep started as, even if build/bin/scx is relinked
  // meanwhile (the linker replaces the file; the running image stays reachable through /proc).
  options.scx_binary = "/proc/" + std::to_string(::getpid()) + "/exe";
  options.extra_overrides = args.overrides;
  options.command = "scx sweep --config " + args.config + " --jobs " + std::to_string(args.jobs) + " --shard " + args.shard;
  if (!args.worlds.empty()) options.command += fmt::format(" --worlds {}", fmt::join(args.worlds, ","));
  if (!args.seeds.empty()) options.command += fmt::format(" --seeds {}", fmt::join(args.seeds, ","));
  for (const auto& o : args.overrides) options.command += " --set " + o;
  options.command += " --out " + args.out;
  const SweepOutcome o = runSweep(spec, options, args.out);
  std::cout << "sweep " << spec.name << ": " << o.total << " runs in shard " << args.shard << ", " << o.skipped
            << " already done, " << o.succeeded << " succeeded, " << o.failed.size() << " failed; results in "
            << args.out << "/runs\n";
  if (!o.failed.empty()) {
    std::string ids;
    for (const auto& id : o.failed) ids += (ids.empty() ? "" : ", ") + id;
    throw Error(std::to_string(o.failed.size()) + " run(s) failed (see runs/<id>/explore.log): " + ids);
  }
}

}  // namespace

void addSweepCommand(CLI::App& app) {
  auto args = std::make_shared<SweepArgs>();
  CLI::App* cmd = app.add_subcommand("sweep", "run every mission of a sweep file, resumably, in parallel or sharded");
  cmd->add_option("--config", args->config, "sweep YAML (experiments/sweeps/*.yaml)")->required()->transform(existingDataFile());
  cmd->add_option("--jobs", args->jobs, "missions at once")->check(CLI::PositiveNumber);
  cmd->add_option("--shard", args->shard, "run only shard i of N: i/N (job arrays)");
  cmd->add_option("--worlds", args->worlds, "run only these of the sweep's worlds (comma-separated names)")->delimiter(',');
  cmd->add_option("--seeds", args->seeds, "run only these of the sweep's seeds (comma-separated)")->delimiter(',');
  cmd->add_option("--set", args->overrides, "override applied to every run: key.path=value (repeatable)");
  cmd->add_option("--out", args->out, "output directory")->required();
  cmd->callback([args] { runSweepCommand(*args); });
}

}  // namespace scx::experiments
