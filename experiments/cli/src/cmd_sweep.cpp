// scx sweep --config SWEEP.yaml [--jobs N] [--shard i/N] [--worlds A,B] [--seeds 0,1] [--set key=value]... --out DIR
//           [--slurm [--array-size N] [--partition P] [--time HH:MM:SS] [--cpus-per-task C] [--mem M]
//            [--sbatch-arg=ARG]... [--dry-run]]
// scx sweep --status DIR
// Runs the cross product of a sweep file (experiments/sweep.h), one `scx explore` process per run,
// here or as a Slurm job array (experiments/slurm.h); --status tells how far a sweep got.
#include <unistd.h>

#include <filesystem>
#include <iostream>
#include <memory>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "commands.h"
#include "scx/core/error.h"
#include "scx/experiments/slurm.h"
#include "scx/experiments/sweep.h"
#include "scx/experiments/sweep_status.h"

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
  std::string status;
  bool slurm = false;
  SlurmOptions slurm_options;
};

// The arguments that choose the runs and their settings (not how many at once, nor the shard).
std::vector<std::string> selectionArgs(const SweepArgs& args, const std::string& config, const std::string& out) {
  std::vector<std::string> a = {"--config", config};
  if (!args.worlds.empty()) a.insert(a.end(), {"--worlds", fmt::format("{}", fmt::join(args.worlds, ","))});
  if (!args.seeds.empty()) a.insert(a.end(), {"--seeds", fmt::format("{}", fmt::join(args.seeds, ","))});
  for (const auto& o : args.overrides) a.insert(a.end(), {"--set", o});
  a.insert(a.end(), {"--out", out});
  return a;
}

// The running binary's own path: every run executes it, even if build/bin/scx is relinked meanwhile.
std::string ownBinary() { return std::filesystem::read_symlink("/proc/self/exe").string(); }

void submitToSlurm(const SweepArgs& args, const SweepSpec& spec, const SweepOptions& options) {
  const std::string out = std::filesystem::absolute(args.out).lexically_normal().string();
  const std::string config = std::filesystem::absolute(args.config).lexically_normal().string();
  const SlurmSubmission s =
      submitSlurmSweep(spec, options, args.slurm_options, out, ownBinary(), selectionArgs(args, config, out));
  std::string tasks;
  for (const int t : s.tasks) tasks += (tasks.empty() ? "" : ",") + std::to_string(t);
  if (s.tasks.empty())
    std::cout << "sweep " << spec.name << ": nothing to submit (every run is finished or being run); wrote " << s.script
              << "\n";
  else if (args.slurm_options.dry_run)
    std::cout << "sweep " << spec.name << ": wrote " << s.script << "; would submit tasks " << tasks << " of "
              << s.shard_count << " (sbatch --array=" << tasks << " " << s.script << ")\n";
  else
    std::cout << "sweep " << spec.name << ": submitted job " << s.job_id << " (tasks " << tasks << " of "
              << s.shard_count << "); watch it with: scx sweep --status " << args.out << "\n";
}

void runSweepCommand(const SweepArgs& args) {
  if (!args.status.empty()) {
    if (!args.config.empty() || !args.out.empty() || args.slurm)
      throw Error("--status DIR takes no --config, --out or --slurm");
    std::cout << formatSweepStatus(readSweepStatus(args.status));
    return;
  }
  if (args.config.empty() || args.out.empty()) throw Error("--config and --out are required (or --status DIR)");
  const SweepSpec spec = selectRuns(loadSweep(args.config), args.worlds, args.seeds);
  SweepOptions options;
  options.jobs = args.jobs;
  parseShard(args.shard, options.shard_index, options.shard_count);
  options.scx_binary = ownBinary();
  options.extra_overrides = args.overrides;
  std::vector<std::string> command = selectionArgs(args, args.config, args.out);
  if (args.slurm) {
    if (args.shard != "0/1") throw Error("--slurm: the array chooses the shards; give --array-size, not --shard");
    options.command = fmt::format("scx sweep {} --slurm", fmt::join(command, " "));
    submitToSlurm(args, spec, options);
    return;
  }
  options.command = fmt::format("scx sweep {} --jobs {} --shard {}", fmt::join(command, " "), args.jobs, args.shard);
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
  SlurmOptions& slurm = args->slurm_options;
  CLI::App* cmd =
      app.add_subcommand("sweep", "run every mission of a sweep file, resumably, in parallel, sharded or on Slurm");
  cmd->add_option("--config", args->config, "sweep YAML (experiments/sweeps/*.yaml)")->transform(existingDataFile());
  cmd->add_option("--jobs", args->jobs, "missions at once")->check(CLI::PositiveNumber);
  cmd->add_option("--shard", args->shard, "run only shard i of N: i/N (job arrays)");
  cmd->add_option("--worlds", args->worlds, "run only these of the sweep's worlds (comma-separated names)")
      ->delimiter(',');
  cmd->add_option("--seeds", args->seeds, "run only these of the sweep's seeds (comma-separated)")->delimiter(',');
  cmd->add_option("--set", args->overrides, "override applied to every run: key.path=value (repeatable)");
  cmd->add_option("--out", args->out, "output directory");
  cmd->add_option("--status", args->status, "report the state of the sweep in this directory, run nothing");
  cmd->add_flag("--slurm", args->slurm, "submit the sweep as a Slurm job array (DIR/slurm/sweep.sbatch)");
  cmd->add_option("--array-size", slurm.array_size, "--slurm: tasks of the array (default: as many as can run apart)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--partition", slurm.partition, "--slurm: sbatch --partition");
  cmd->add_option("--time", slurm.time, "--slurm: sbatch --time, HH:MM:SS per task");
  cmd->add_option("--cpus-per-task", slurm.cpus_per_task, "--slurm: CPUs per task, one run each")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--mem", slurm.mem, "--slurm: sbatch --mem per task, e.g. 8G");
  cmd->add_option("--sbatch-arg", slurm.sbatch_args,
                  "--slurm: a further sbatch option, as --sbatch-arg=--account=X (repeatable)");
  cmd->add_flag("--dry-run", slurm.dry_run, "--slurm: write the script, submit nothing");
  cmd->callback([args] { runSweepCommand(*args); });
}

}  // namespace scx::experiments
