#include "scx/experiments/shard_lock.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "scx/core/error.h"
#include "scx/core/files.h"
#include "scx/experiments/child_process.h"

namespace scx::experiments {
namespace {

namespace fs = std::filesystem;

// A lock file still being written by its creator (created, content not yet in) is not stale.
constexpr double kFreshLockSeconds = 60;

std::string hostName() {
  char host[256] = {};
  ::gethostname(host, sizeof(host) - 1);
  return host;
}

// Field 22 of /proc/<pid>/stat (after the parenthesised command name, which may hold spaces); 0
// when the process does not exist.
unsigned long long startTimeOf(long pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
  std::string stat((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const size_t close = stat.rfind(')');
  if (close == std::string::npos) return 0;
  std::istringstream fields(stat.substr(close + 2));
  std::string field;
  for (int k = 3; k <= 22 && fields >> field; ++k)
    if (k == 22) return std::strtoull(field.c_str(), nullptr, 10);
  return 0;
}

std::string lockName(int index, int count) { return fmt::format("shard-{}-of-{}.lock", index, count); }

// Whether the holder still runs: exact on its own host; elsewhere only Slurm can tell.
bool holderLive(const ShardLockHolder& h) {
  if (h.host == hostName()) return h.pid > 0 && startTimeOf(h.pid) == h.start_time;
  if (h.slurm_job.empty()) return true;
  const CommandOutput q = runCommand({"squeue", "--noheader", "--jobs", h.slurm_job, "--format", "%T"});
  if (q.exit_code != 0) return q.output.find("Invalid job id") == std::string::npos;  // no answer: assume it runs
  for (const char* ended : {"COMPLETED", "CANCELLED", "FAILED", "TIMEOUT", "PREEMPTED", "NODE_FAIL", "BOOT_FAIL",
                            "DEADLINE", "OUT_OF_MEMORY"})
    if (q.output.find(ended) != std::string::npos) return false;
  return q.output.find_first_not_of(" \n") != std::string::npos;
}

ShardLockHolder readHolder(const fs::path& file) {
  ShardLockHolder h;
  h.file = file.string();
  h.live = true;
  if (std::sscanf(file.filename().c_str(), "shard-%d-of-%d.lock", &h.index, &h.count) != 2) return h;
  try {
    const nlohmann::json j = nlohmann::json::parse(core::readText(h.file));
    h.host = j.at("host").get<std::string>();
    h.pid = j.at("pid").get<long>();
    h.start_time = j.at("start_time").get<unsigned long long>();
    h.slurm_job = j.at("slurm_job").get<std::string>();
  } catch (const std::exception&) {
    std::error_code ec;
    const auto age = fs::file_time_type::clock::now() - fs::last_write_time(file, ec);
    h.live = !ec && std::chrono::duration<double>(age).count() < kFreshLockSeconds;
    return h;
  }
  h.live = holderLive(h);
  return h;
}

}  // namespace

std::string ShardLockHolder::describe() const {
  return fmt::format("shard {}/{} held by {} pid {}{} ({})", index, count, host.empty() ? "?" : host, pid,
                     slurm_job.empty() ? "" : ", Slurm job " + slurm_job, file);
}

std::vector<ShardLockHolder> shardLocks(const std::string& out_dir) {
  std::vector<ShardLockHolder> out;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(out_dir + "/locks", ec))
    if (entry.path().extension() == ".lock") out.push_back(readHolder(entry.path()));
  return out;
}

ShardLock::ShardLock(const std::string& out_dir, int index, int count) {
  core::makeDirectories(out_dir + "/locks");
  for (const ShardLockHolder& h : shardLocks(out_dir)) {
    if (!h.live) {
      std::error_code ec;
      fs::remove(h.file, ec);  // its holder is gone: a killed sweep's leftover
      continue;
    }
    if (h.count != count)
      throw Error(out_dir + ": " + h.describe() + " splits the sweep differently than --shard " +
                  std::to_string(index) + "/" + std::to_string(count) + "; wait for it or stop it first");
  }
  file_ = out_dir + "/locks/" + lockName(index, count);
  const int fd = ::open(file_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0) {
    const std::string why = errno == EEXIST ? readHolder(file_).describe() : std::strerror(errno);
    file_.clear();
    throw Error(out_dir + ": cannot take shard " + std::to_string(index) + "/" + std::to_string(count) + ": " + why +
                " (if that process is gone, remove the lock file)");
  }
  const char* job = std::getenv("SLURM_JOB_ID");
  const nlohmann::json holder = {{"host", hostName()},
                                 {"pid", static_cast<long>(::getpid())},
                                 {"start_time", startTimeOf(::getpid())},
                                 {"slurm_job", job ? job : ""}};
  const std::string text = holder.dump() + "\n";
  const bool written = ::write(fd, text.data(), text.size()) == static_cast<ssize_t>(text.size()) && ::fsync(fd) == 0;
  ::close(fd);
  if (!written) {
    std::error_code ec;
    fs::remove(file_, ec);
    throw Error(file_ + ": cannot write the lock file");
  }
}

ShardLock::~ShardLock() {
  std::error_code ec;
  if (!file_.empty()) fs::remove(file_, ec);
}

}  // namespace scx::experiments
