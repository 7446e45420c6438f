#pragma once
// A sweep as a Slurm job array: DIR/slurm/sweep.sbatch, whose task i runs
// `scx sweep ... --shard i/N --jobs <its CPUs>` against the same DIR, with the scx binary, the sweep
// file and DIR as absolute paths and the submitter's working directory as the job's (--chdir), so
// that relative paths in settings (a model file) resolve as they did for the submitter. Submitting
// again submits only the shards with a run that is neither finished nor being run (a live shard
// lock, or a task Slurm still lists as pending or running). Job ids go to DIR/slurm/jobs.txt.
#include <string>
#include <vector>

#include "scx/experiments/sweep.h"

namespace scx::experiments {

struct SlurmOptions {
  // N of --shard i/N; 0: one per group of runs that must share a shard (a recording and its followers).
  int array_size = 0;
  std::string partition, time, mem;  // sbatch --partition, --time (HH:MM:SS), --mem; empty: Slurm's default
  int cpus_per_task = 1;
  std::vector<std::string> sbatch_args;  // further sbatch options, each one #SBATCH line
  bool dry_run = false;                  // write the script, submit nothing
  void validate() const;
};

struct SlurmSubmission {
  std::string script;      // DIR/slurm/sweep.sbatch
  int shard_count = 0;     // N
  std::vector<int> tasks;  // the array indices submitted (or, dry, that would be)
  std::string job_id;      // empty when dry or nothing was left to submit
};

// `task_args`: the arguments of `scx sweep` every task gets besides --shard and --jobs (absolute
// paths). Refuses changed settings as a local resume does (checkSettingsUnchanged).
SlurmSubmission submitSlurmSweep(const SweepSpec& spec, const SweepOptions& options, const SlurmOptions& slurm,
                                 const std::string& out_dir, const std::string& scx_binary,
                                 const std::vector<std::string>& task_args);

// The job ids DIR/slurm/jobs.txt lists (empty for a local sweep).
std::vector<std::string> slurmJobIds(const std::string& out_dir);

}  // namespace scx::experiments
