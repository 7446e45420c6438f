#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>

#include <gtest/gtest.h>

#include "scx/core/error.h"
#include "scx/core/files.h"
#include "scx/experiments/shard_lock.h"
#include "test_util.h"

using namespace scx;
using namespace scx::experiments;

namespace {

// The pid of a process that has ended.
long deadPid() {
  const pid_t pid = ::fork();
  if (pid == 0) ::_exit(0);
  ::waitpid(pid, nullptr, 0);
  return pid;
}

std::string hostName() {
  char host[256] = {};
  ::gethostname(host, sizeof(host) - 1);
  return host;
}

}  // namespace

TEST(ShardLock, OneHolderPerShardShardsOfOneSplitSideBySide) {
  const std::string dir = test::tempPath("lock_holders");
  {
    const ShardLock a(dir, 0, 2);
    const ShardLock b(dir, 1, 2);  // the other shard of the same split
    const std::string again = test::errorOf([&] { ShardLock c(dir, 0, 2); });
    EXPECT_NE(
        again.find("cannot take shard 0/2: shard 0/2 held by " + hostName() + " pid " + std::to_string(::getpid())),
        std::string::npos)
        << again;
    // Another split of the same runs would overlap the held shards.
    EXPECT_NE(test::errorOf([&] { ShardLock d(dir, 0, 3); }).find("splits the sweep differently than --shard 0/3"),
              std::string::npos);
    const auto locks = shardLocks(dir);
    ASSERT_EQ(locks.size(), 2u);
    EXPECT_TRUE(locks[0].live && locks[1].live);
  }
  EXPECT_TRUE(shardLocks(dir).empty());  // released with their holders
  const ShardLock e(dir, 0, 3);
}

TEST(ShardLock, LockOfAKilledHolderIsTakenOver) {
  const std::string dir = test::tempPath("lock_stale");
  core::makeDirectories(dir + "/locks");
  core::writeTextAtomic(dir + "/locks/shard-0-of-1.lock", "{\"host\": \"" + hostName() +
                                                              "\", \"pid\": " + std::to_string(deadPid()) +
                                                              ", \"start_time\": 1, \"slurm_job\": \"\"}");
  // Our own pid with another start time: a reused pid, not the holder.
  core::writeTextAtomic(dir + "/locks/shard-0-of-2.lock", "{\"host\": \"" + hostName() +
                                                              "\", \"pid\": " + std::to_string(::getpid()) +
                                                              ", \"start_time\": 1, \"slurm_job\": \"\"}");
  for (const auto& h : shardLocks(dir)) EXPECT_FALSE(h.live) << h.file;
  const ShardLock lock(dir, 0, 1);
  const auto locks = shardLocks(dir);
  ASSERT_EQ(locks.size(), 1u);
  EXPECT_TRUE(locks[0].live);
  EXPECT_EQ(locks[0].pid, ::getpid());
}

TEST(ShardLock, HolderOnAnotherHostWithoutSlurmIsNotTakenOver) {
  const std::string dir = test::tempPath("lock_remote");
  core::makeDirectories(dir + "/locks");
  core::writeTextAtomic(dir + "/locks/shard-0-of-1.lock",
                        "{\"host\": \"elsewhere.example\", \"pid\": 1, \"start_time\": 1, \"slurm_job\": \"\"}");
  EXPECT_NE(test::errorOf([&] { ShardLock l(dir, 0, 1); }).find("held by elsewhere.example pid 1"), std::string::npos);
}
