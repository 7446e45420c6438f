#pragma once
// The lock a sweep shard holds in its output folder, DIR/locks/shard-<i>-of-<N>.lock, so that two
// processes never own the same run, also on a file system shared by several nodes: it is created
// with O_EXCL and names its holder (host, pid and the process's start time, Slurm job id). Shards
// i != j of one N run side by side; a second holder of a shard, or a shard of another N while one
// is held, is refused. A lock whose holder is gone (a SIGKILL leaves its file) is taken over:
// on the same host when the pid no longer runs with that start time, on another host when Slurm
// no longer lists its job.
#include <string>
#include <vector>

namespace scx::experiments {

struct ShardLockHolder {
  std::string file;
  int index = 0, count = 1;
  std::string host;
  long pid = 0;
  unsigned long long start_time = 0;  // /proc/<pid>/stat field 22: tells a reused pid apart
  std::string slurm_job;              // SLURM_JOB_ID, or empty
  bool live = false;                  // the holder still runs (or cannot be shown gone)
  std::string describe() const;       // "shard 0/4 held by host pid 123 (Slurm job 77)"
};

// Every lock file in DIR/locks, with its holder's liveness.
std::vector<ShardLockHolder> shardLocks(const std::string& out_dir);

class ShardLock {
 public:
  // scx::Error naming the holder when the shard (or an overlapping one) is held.
  ShardLock(const std::string& out_dir, int index, int count);
  ~ShardLock();
  ShardLock(const ShardLock&) = delete;
  ShardLock& operator=(const ShardLock&) = delete;

 private:
  std::string file_;
};

}  // namespace scx::experiments
