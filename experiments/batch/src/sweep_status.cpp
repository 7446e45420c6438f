#include "scx/experiments/sweep_status.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "scx/core/error.h"
#include "scx/core/files.h"
#include "scx/experiments/child_process.h"
#include "scx/experiments/run_folder.h"
#include "scx/experiments/slurm.h"
#include "scx/experiments/sweep.h"

namespace scx::experiments {
namespace {

struct LogEnd {
  bool ended = false;  // the sweep appended how the process ended
  bool succeeded = false;
  std::string error;  // the first error line, else the ending line
};

LogEnd readLog(const std::string& path) {
  LogEnd out;
  std::ifstream in(path);
  std::string first_error, last;
  for (std::string line; std::getline(in, line);) {
    if (line.empty()) continue;
    if (first_error.empty() && line.rfind("scx: ", 0) == 0) first_error = line;
    last = line;
  }
  if (last.rfind(kExitLinePrefix, 0) != 0) return out;
  out.ended = true;
  out.succeeded = last == std::string(kExitLinePrefix) + "exit status 0";
  out.error = first_error.empty() ? last : first_error;
  return out;
}

// Lines of `command` that Slurm answered with, prefixed by the command's name.
void addAnswer(std::vector<std::string>& out, const std::vector<std::string>& command) {
  const CommandOutput q = runCommand(command);
  if (q.exit_code != 0) return;
  std::istringstream lines(q.output);
  for (std::string line; std::getline(lines, line);)
    if (line.find_first_not_of(' ') != std::string::npos) out.push_back(command[0] + ": " + line);
}

}  // namespace

const char* toString(RunState state) {
  switch (state) {
    case RunState::Finished:
      return "finished";
    case RunState::Failed:
      return "failed";
    case RunState::Running:
      return "running";
    case RunState::Missing:
      return "missing";
  }
  return "?";
}

size_t SweepStatus::count(RunState state) const {
  return static_cast<size_t>(
      std::count_if(runs.begin(), runs.end(), [&](const RunStatus& r) { return r.state == state; }));
}

SweepStatus readSweepStatus(const std::string& out_dir) {
  const std::string path = out_dir + "/sweep.json";
  if (!std::filesystem::exists(path)) throw Error(path + ": missing (is " + out_dir + " the --out of a sweep?)");
  nlohmann::json manifest;
  try {
    manifest = nlohmann::json::parse(core::readText(path));
  } catch (const nlohmann::json::parse_error& e) {
    throw Error(path + ": malformed JSON (" + e.what() + ")");
  }
  if (!manifest.is_object() || !manifest.contains("runs") || !manifest["runs"].is_array())
    throw Error(path + ": expected an object with 'runs' (a list)");
  SweepStatus status;
  status.name = manifest.value("name", "");
  status.locks = shardLocks(out_dir);
  for (const auto& entry : manifest["runs"]) {
    if (!entry.is_object() || !entry.contains("id") || !entry["id"].is_string())
      throw Error(path + ": a run without an 'id' string");
    RunStatus run;
    run.id = entry["id"];
    const std::string dir = out_dir + "/runs/" + run.id;
    const size_t key = entry.value("shard_key", size_t{0});
    const bool owner_live = std::any_of(status.locks.begin(), status.locks.end(), [&](const ShardLockHolder& h) {
      return h.live && static_cast<int>(key % static_cast<size_t>(h.count)) == h.index;
    });
    const LogEnd log = readLog(dir + "/" + kSweepLog);
    if (runFinished(dir)) {
      run.state = RunState::Finished;
    } else if (log.ended && !log.succeeded) {
      run.state = RunState::Failed;
      run.error = log.error;
    } else if (!log.ended && owner_live && std::filesystem::exists(dir + "/" + kSweepLog)) {
      run.state = RunState::Running;
    }
    status.runs.push_back(run);
  }
  for (const std::string& job : slurmJobIds(out_dir)) {
    addAnswer(status.scheduler, {"squeue", "--noheader", "--array", "--jobs", job, "--format", "%i %T %M %R"});
    addAnswer(status.scheduler, {"sacct", "--noheader", "--allocations", "--parsable2", "--jobs", job, "--format",
                                 "JobID,State,ExitCode,Elapsed"});
  }
  return status;
}

std::string formatSweepStatus(const SweepStatus& s) {
  std::string out = fmt::format("sweep {}: {} runs: {} finished, {} failed, {} running, {} missing\n", s.name,
                                s.runs.size(), s.count(RunState::Finished), s.count(RunState::Failed),
                                s.count(RunState::Running), s.count(RunState::Missing));
  for (const auto& r : s.runs)
    if (r.state != RunState::Finished)
      out += fmt::format("  {:8} {}{}\n", toString(r.state), r.id, r.error.empty() ? "" : ": " + r.error);
  for (const auto& h : s.locks)
    if (h.live) out += "  lock: " + h.describe() + "\n";
  for (const auto& line : s.scheduler) out += "  " + line + "\n";
  return out;
}

}  // namespace scx::experiments
