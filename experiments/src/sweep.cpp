#include "scx/experiments/sweep.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>

#include <fmt/format.h>

#include "scx/core/config.h"
#include "scx/core/error.h"
#include "scx/core/files.h"

extern char** environ;

namespace scx::experiments {
namespace {

using Named = std::vector<std::pair<std::string, std::vector<std::string>>>;

// A list of --set assignments.
std::vector<std::string> readAssignments(const YAML::Node& list, const std::string& path) {
  std::vector<std::string> out;
  if (!list || list.IsNull()) return out;
  core::convert(list, path, out);
  for (size_t i = 0; i < out.size(); ++i)
    if (out[i].find('=') == std::string::npos) throw Error(path + "[" + std::to_string(i) + "]: expected key=value");
  return out;
}

// A mapping of names to lists of --set assignments, in file order; its keys are free names.
Named readNamedOverrides(core::ConfigNode& node, const std::string& key, const std::string& fallback) {
  const YAML::Node map = node.yaml()[key];
  node.child(key);  // marks the key as read; the names inside are the user's
  if (!map) return {{fallback, {}}};
  if (!map.IsMap() || map.size() == 0)
    throw Error(node.pathOf(key) + ": expected a non-empty mapping of name: [key=value, ...]");
  Named out;
  for (const auto& kv : map) {
    const std::string name = kv.first.Scalar();
    const std::string path = node.pathOf(key) + "." + name;
    if (name.empty() || name.find_first_of("/ _") != std::string::npos)
      throw Error(path + ": names may not contain '/', ' ' or '_'");
    out.push_back({name, readAssignments(kv.second, path)});
  }
  return out;
}

struct Running {
  pid_t pid;
  std::string id;
};

// SIGINT / SIGTERM during a sweep: its runs are stopped too, so nothing keeps running unseen.
volatile std::sig_atomic_t g_interrupted = 0;
void onInterrupt(int signal) { g_interrupted = signal; }

// Installs onInterrupt (without SA_RESTART, so wait() returns) and restores the old handlers.
class InterruptGuard {
 public:
  InterruptGuard() {
    g_interrupted = 0;
    struct sigaction action {};
    action.sa_handler = onInterrupt;
    sigemptyset(&action.sa_mask);
    sigaction(SIGINT, &action, &old_int_);
    sigaction(SIGTERM, &action, &old_term_);
  }
  ~InterruptGuard() {
    sigaction(SIGINT, &old_int_, nullptr);
    sigaction(SIGTERM, &old_term_, nullptr);
  }

 private:
  struct sigaction old_int_ {}, old_term_ {};
};

}  // namespace

void parseShard(const std::string& text, int& index, int& count) {
  int i = -1, n = -1;
  char tail = 0;
  if (std::sscanf(text.c_str(), "%d/%d%c", &i, &n, &tail) != 2 || n < 1 || i < 0 || i >= n)
    throw Error("--shard " + text + ": expected i/N with 0 <= i < N");
  index = i;
  count = n;
}

namespace {

SweepSpec readSweep(const std::string& path) {
  const YAML::Node root = core::loadYamlFile(path);
  if (!root || !root.IsMap()) throw Error(path + ": a sweep file must be a YAML mapping");
  core::ConfigNode node(root, "");
  SweepSpec spec;
  spec.name = std::filesystem::path(path).stem().string();
  node.get("name", spec.name);
  const std::filesystem::path dir = std::filesystem::path(path).parent_path();
  std::vector<std::string> scenarios, files;
  node.get("scenarios", files);
  if (files.empty()) throw Error(node.pathOf("scenarios") + ": a sweep needs a non-empty list of scenario files");
  for (const auto& f : files) {
    const std::filesystem::path p = dir / f;
    if (!std::filesystem::exists(p)) throw Error(node.pathOf("scenarios") + ": " + p.string() + " does not exist");
    scenarios.push_back(p.lexically_normal().string());
  }
  const Named variants = readNamedOverrides(node, "variants", "base");
  const Named worlds = readNamedOverrides(node, "worlds", "default");
  std::vector<double> seeds;
  int seed_count = 0;
  node.get("seeds", seeds);
  node.get("seed_count", seed_count);
  if (seeds.empty()) {
    if (seed_count < 1) throw Error(path + ": give 'seeds' (a list) or 'seed_count' (>= 1)");
    for (int k = 0; k < seed_count; ++k) seeds.push_back(k);
  }
  std::vector<std::string> common;
  node.get("common", common);
  node.finish();

  for (const auto& scenario : scenarios)
    for (const auto& [variant, variant_sets] : variants)
      for (const auto& [world, world_sets] : worlds)
        for (const double seed : seeds) {
          if (seed < 0 || seed != std::floor(seed)) throw Error(node.pathOf("seeds") + ": seeds are non-negative integers");
          SweepRun run;
          run.scenario = scenario;
          run.scenario_name = std::filesystem::path(scenario).stem().string();
          run.variant = variant;
          run.world = world;
          run.seed = static_cast<unsigned long long>(seed);
          run.id = fmt::format("{}__{}__{}__seed{}", run.scenario_name, variant, world, run.seed);
          run.overrides = common;
          run.overrides.insert(run.overrides.end(), variant_sets.begin(), variant_sets.end());
          run.overrides.insert(run.overrides.end(), world_sets.begin(), world_sets.end());
          run.overrides.push_back("seed=" + std::to_string(run.seed));
          spec.runs.push_back(run);
        }
  return spec;
}

}  // namespace

SweepSpec loadSweep(const std::string& path) {
  try {
    return readSweep(path);
  } catch (const Error& e) {
    const std::string what = e.what();
    throw Error(what.rfind(path, 0) == 0 ? what : path + ": " + what);
  }
}

SweepOutcome runSweep(const SweepSpec& spec, const SweepOptions& options, const std::string& out_dir) {
  if (options.jobs < 1) throw Error("--jobs must be at least 1");
  core::makeDirectories(out_dir + "/runs");
  std::vector<const SweepRun*> todo;
  SweepOutcome outcome;
  for (size_t i = 0; i < spec.runs.size(); ++i) {
    if (static_cast<int>(i % options.shard_count) != options.shard_index) continue;
    ++outcome.total;
    if (std::filesystem::exists(out_dir + "/runs/" + spec.runs[i].id + "/summary.json")) {
      ++outcome.skipped;
      continue;
    }
    todo.push_back(&spec.runs[i]);
  }

  std::vector<Running> running;
  size_t next = 0, done = 0;
  const InterruptGuard guard;
  const bool terminal = ::isatty(STDERR_FILENO);
  auto report = [&] {
    if (!terminal) return;
    std::fprintf(stderr, "\rsweep %s: %zu / %zu runs done, %zu running, %zu failed", spec.name.c_str(),
                 done + outcome.skipped, outcome.total, running.size(), outcome.failed.size());
  };
  while (next < todo.size() || !running.empty()) {
    if (g_interrupted) {
      for (const Running& r : running) ::kill(r.pid, SIGTERM);
      for (const Running& r : running) ::waitpid(r.pid, nullptr, 0);
      throw Error("sweep interrupted: " + std::to_string(running.size()) +
                  " run(s) stopped; the same command resumes it");
    }
    while (next < todo.size() && static_cast<int>(running.size()) < options.jobs) {
      const SweepRun& run = *todo[next++];
      const std::string dir = out_dir + "/runs/" + run.id;
      core::makeDirectories(dir);
      std::vector<std::string> args = {options.scx_binary, "explore", "--config", run.scenario, "--out", dir};
      for (const auto& o : run.overrides) args.insert(args.end(), {"--set", o});
      for (const auto& o : options.extra_overrides) args.insert(args.end(), {"--set", o});
      std::vector<char*> argv;
      for (auto& a : args) argv.push_back(a.data());
      argv.push_back(nullptr);
      // Each run's output goes to its own log; a crash shows there and in the sweep's outcome.
      posix_spawn_file_actions_t files;
      posix_spawn_file_actions_init(&files);
      const std::string log = dir + "/explore.log";
      posix_spawn_file_actions_addopen(&files, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      posix_spawn_file_actions_adddup2(&files, STDOUT_FILENO, STDERR_FILENO);
      pid_t pid = 0;
      const int rc = posix_spawn(&pid, options.scx_binary.c_str(), &files, nullptr, argv.data(), environ);
      posix_spawn_file_actions_destroy(&files);
      if (rc != 0) throw Error("sweep: cannot start " + options.scx_binary + ": " + std::strerror(rc));
      running.push_back({pid, run.id});
      report();
    }
    int status = 0;
    const pid_t pid = ::wait(&status);
    if (pid < 0) {
      if (errno == EINTR) continue;
      break;
    }
    for (size_t k = 0; k < running.size(); ++k) {
      if (running[k].pid != pid) continue;
      ++done;
      if (WIFEXITED(status) && WEXITSTATUS(status) == 0)
        ++outcome.succeeded;
      else
        outcome.failed.push_back(running[k].id);
      running.erase(running.begin() + static_cast<long>(k));
      break;
    }
    report();
  }
  if (terminal) std::fprintf(stderr, "\n");
  return outcome;
}

}  // namespace scx::experiments
