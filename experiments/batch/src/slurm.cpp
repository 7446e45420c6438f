#include "scx/experiments/slurm.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include <fmt/format.h>

#include "scx/core/error.h"
#include "scx/core/files.h"
#include "scx/experiments/child_process.h"
#include "scx/experiments/run_folder.h"
#include "scx/experiments/shard_lock.h"

namespace scx::experiments {
namespace {

// One word for bash, whatever it holds.
std::string shellQuoted(const std::string& s) {
  std::string out = "'";
  for (const char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// "0-3,5,7-8"
std::string arraySpec(const std::vector<int>& tasks) {
  std::string out;
  for (size_t i = 0; i < tasks.size();) {
    size_t j = i;
    while (j + 1 < tasks.size() && tasks[j + 1] == tasks[j] + 1) ++j;
    out += (out.empty() ? "" : ",") + (j == i ? std::to_string(tasks[i]) : fmt::format("{}-{}", tasks[i], tasks[j]));
    i = j + 1;
  }
  return out;
}

// Array indices of the sweep's earlier jobs that Slurm still lists as pending or running.
std::set<int> queuedTasks(const std::string& out_dir) {
  std::set<int> out;
  for (const std::string& job : slurmJobIds(out_dir)) {
    const CommandOutput q = runCommand({"squeue", "--noheader", "--array", "--jobs", job, "--format", "%K %T"});
    if (q.exit_code != 0) continue;
    std::istringstream lines(q.output);
    int task = 0;
    std::string state;
    while (lines >> task >> state)
      if (state == "PENDING" || state == "RUNNING" || state == "CONFIGURING" || state == "COMPLETING" ||
          state == "REQUEUED" || state == "SUSPENDED")
        out.insert(task);
  }
  return out;
}

// One task per shard key: a selection (--worlds, --seeds) leaves gaps in the keys, which become
// array indices that are not submitted, so that every task still gets one group of runs.
size_t shardKeyBound(const SweepSpec& spec) {
  size_t bound = 0;
  for (const auto& r : spec.runs) bound = std::max(bound, r.shard_key + 1);
  return bound;
}

std::string script(const SweepSpec& spec, const SlurmOptions& slurm, const std::string& out_dir, int shard_count,
                   const std::string& cwd, const std::string& scx_binary, const std::vector<std::string>& task_args) {
  std::ostringstream s;
  s << "#!/bin/bash\n# Written by scx sweep --slurm: task i of the array runs shard i/" << shard_count
    << " of the sweep.\n"
    << "#SBATCH --job-name=" << shellQuoted("scx-" + spec.name) << "\n"
    << "#SBATCH --output=" << shellQuoted(out_dir + "/slurm/%A_%a.log") << "\n"
    << "#SBATCH --chdir=" << shellQuoted(cwd) << "\n"
    << "#SBATCH --cpus-per-task=" << slurm.cpus_per_task << "\n";
  if (!slurm.partition.empty()) s << "#SBATCH --partition=" << shellQuoted(slurm.partition) << "\n";
  if (!slurm.time.empty()) s << "#SBATCH --time=" << shellQuoted(slurm.time) << "\n";
  if (!slurm.mem.empty()) s << "#SBATCH --mem=" << shellQuoted(slurm.mem) << "\n";
  for (const auto& a : slurm.sbatch_args) s << "#SBATCH " << a << "\n";
  s << "exec " << shellQuoted(scx_binary) << " sweep";
  for (const auto& a : task_args) s << " " << shellQuoted(a);
  s << " --shard \"${SLURM_ARRAY_TASK_ID}/" << shard_count << "\" --jobs \"${SLURM_CPUS_PER_TASK:-1}\"\n";
  return s.str();
}

}  // namespace

void SlurmOptions::validate() const {
  if (array_size < 0) throw Error("--array-size: must be at least 1");
  if (cpus_per_task < 1) throw Error("--cpus-per-task: must be at least 1");
  if (!time.empty() && time.find_first_not_of("0123456789:-") != std::string::npos)
    throw Error("--time " + time + ": expected HH:MM:SS (or D-HH:MM:SS, MM)");
  for (const auto& a : sbatch_args)
    if (a.rfind("-", 0) != 0 || a.find('\n') != std::string::npos)
      throw Error("--sbatch-arg " + a + ": expected one sbatch option such as --account=NAME");
}

std::vector<std::string> slurmJobIds(const std::string& out_dir) {
  std::vector<std::string> out;
  std::ifstream in(out_dir + "/slurm/jobs.txt");
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) out.push_back(line.substr(0, line.find(' ')));
  return out;
}

SlurmSubmission submitSlurmSweep(const SweepSpec& spec, const SweepOptions& options, const SlurmOptions& slurm,
                                 const std::string& out_dir, const std::string& scx_binary,
                                 const std::vector<std::string>& task_args) {
  slurm.validate();
  checkSettingsUnchanged(spec, options, out_dir);
  const int groups = static_cast<int>(shardKeyBound(spec));
  SlurmSubmission out;
  out.shard_count = slurm.array_size > 0 ? std::min(slurm.array_size, groups) : groups;
  core::makeDirectories(out_dir + "/slurm");
  core::makeDirectories(out_dir + "/runs");
  writeSweepManifest(spec, options, out_dir);
  out.script = out_dir + "/slurm/sweep.sbatch";
  core::writeTextAtomic(out.script, script(spec, slurm, out_dir, out.shard_count,
                                           std::filesystem::current_path().string(), scx_binary, task_args));

  // Only shards with a run left to do that nobody is doing.
  std::set<int> busy = queuedTasks(out_dir);
  for (const ShardLockHolder& h : shardLocks(out_dir))
    if (h.live && h.count == out.shard_count) busy.insert(h.index);
  std::set<int> todo;
  for (const SweepRun& run : spec.runs) {
    const int shard = static_cast<int>(shardOf(run, out.shard_count));
    if (!busy.count(shard) && !runFinished(out_dir + "/runs/" + run.id)) todo.insert(shard);
  }
  out.tasks.assign(todo.begin(), todo.end());
  if (slurm.dry_run || out.tasks.empty()) return out;
  const CommandOutput submitted = runCommand({"sbatch", "--parsable", "--array=" + arraySpec(out.tasks), out.script});
  if (submitted.exit_code != 0)
    throw Error("sbatch " + out.script + " failed" +
                (submitted.exit_code < 0 ? ": cannot run sbatch (is Slurm's client installed?)"
                                         : ": " + submitted.output.substr(0, submitted.output.find('\n'))));
  out.job_id = submitted.output.substr(0, submitted.output.find_first_of(";\n"));
  std::ofstream(out_dir + "/slurm/jobs.txt", std::ios::app) << out.job_id << " " << arraySpec(out.tasks) << "\n";
  return out;
}

}  // namespace scx::experiments
