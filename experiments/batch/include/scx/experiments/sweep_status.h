#pragma once
// `scx sweep --status DIR`: the state of every run of a sweep, from what its folder holds (the
// completion marker, the run's log and its last line, the shard locks) and, for a Slurm sweep,
// from what squeue and sacct say of its jobs where they answer.
#include <string>
#include <vector>

#include "scx/experiments/shard_lock.h"

namespace scx::experiments {

enum class RunState { Finished, Failed, Running, Missing };
const char* toString(RunState state);

struct RunStatus {
  std::string id;
  RunState state = RunState::Missing;
  std::string error;  // Failed: the first line of its error
};

struct SweepStatus {
  std::string name;
  std::vector<RunStatus> runs;  // in the sweep's order
  std::vector<ShardLockHolder> locks;
  std::vector<std::string> scheduler;  // squeue / sacct lines about the sweep's Slurm jobs
  size_t count(RunState state) const;
};

// scx::Error when DIR/sweep.json is missing or malformed.
SweepStatus readSweepStatus(const std::string& out_dir);
std::string formatSweepStatus(const SweepStatus& status);

}  // namespace scx::experiments
