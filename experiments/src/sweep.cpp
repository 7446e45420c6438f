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
#include <algorithm>
#include <filesystem>
#include <map>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "scx/core/config.h"
#include "scx/core/error.h"
#include "scx/core/files.h"
#include "scx/experiments/mission_outputs.h"
#include "scx/experiments/report_spec.h"

extern char** environ;

namespace scx::experiments {
namespace {

using Named = std::vector<std::pair<std::string, std::vector<std::string>>>;

// Every entry of a list of --set assignments is key=value.
void requireAssignments(const std::vector<std::string>& list, const std::string& path) {
  for (size_t i = 0; i < list.size(); ++i)
    if (list[i].find('=') == std::string::npos) throw Error(path + "[" + std::to_string(i) + "]: expected key=value");
}

// A list of --set assignments.
std::vector<std::string> readAssignments(const YAML::Node& list, const std::string& path) {
  std::vector<std::string> out;
  if (!list || list.IsNull()) return out;
  core::convert(list, path, out);
  requireAssignments(out, path);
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
  spec.file = path;
  const std::filesystem::path dir = std::filesystem::path(path).parent_path();
  // Scenario files are named relative to the sweep file.
  auto scenarioFile = [&](const std::string& f, const std::string& key) {
    const std::filesystem::path p = dir / f;
    if (!std::filesystem::exists(p)) throw Error(key + ": " + p.string() + " does not exist");
    return p.lexically_normal().string();
  };
  std::vector<std::string> scenarios, files;
  node.get("scenarios", files);
  if (files.empty()) throw Error(node.pathOf("scenarios") + ": a sweep needs a non-empty list of scenario files");
  for (const auto& f : files) scenarios.push_back(scenarioFile(f, node.pathOf("scenarios")));
  std::string record_scenario;
  std::vector<std::string> record_overrides;
  if (node.has("record")) {
    core::ConfigNode record = node.child("record");
    record.get("scenario", record_scenario);
    if (record_scenario.empty()) throw Error(record.pathOf("scenario") + ": the scenario flown with --record is required");
    record_scenario = scenarioFile(record_scenario, record.pathOf("scenario"));
    record.get("overrides", record_overrides);
    requireAssignments(record_overrides, record.pathOf("overrides"));
    record.finish();
  }
  if (node.has("report")) {
    spec.report = YAML::Clone(node.yaml()["report"]);
    node.child("report");  // checked below, once the groups are known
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
  requireAssignments(common, node.pathOf("common"));
  node.finish();

  for (const double seed : seeds)
    if (seed < 0 || seed != std::floor(seed)) throw Error(node.pathOf("seeds") + ": seeds are non-negative integers");
  auto makeRun = [&](const std::string& scenario, const std::string& variant, const std::vector<std::string>& variant_sets,
                     const std::string& world, const std::vector<std::string>& world_sets, double seed) {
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
    return run;
  };
  if (!record_scenario.empty())
    for (const auto& v : variants)
      if (v.first == "record") throw Error(node.pathOf("variants") + ".record: the name is taken by the recording runs");
  // With a recording stage, one recording per world and seed; its followers share its shard.
  std::map<std::pair<std::string, double>, const SweepRun*> recordings;
  if (!record_scenario.empty()) {
    for (const auto& [world, world_sets] : worlds)
      for (const double seed : seeds) {
        SweepRun run = makeRun(record_scenario, "record", record_overrides, world, world_sets, seed);
        run.records = true;
        run.shard_key = spec.runs.size();
        spec.runs.push_back(run);
      }
    for (const auto& r : spec.runs) recordings[{r.world, static_cast<double>(r.seed)}] = &r;
  }
  std::vector<SweepRun> followers;
  for (const auto& scenario : scenarios)
    for (const auto& [variant, variant_sets] : variants)
      for (const auto& [world, world_sets] : worlds)
        for (const double seed : seeds) {
          SweepRun run = makeRun(scenario, variant, variant_sets, world, world_sets, seed);
          run.shard_key = spec.runs.size() + followers.size();
          if (const auto it = recordings.find({world, seed}); it != recordings.end()) {
            run.follows = it->second->id;
            run.shard_key = it->second->shard_key;
          }
          followers.push_back(run);
        }
  spec.runs.insert(spec.runs.end(), followers.begin(), followers.end());
  // A typo in the report section stops the sweep before its missions run.
  if (spec.report) {
    std::vector<std::string> groups;
    for (const auto& r : spec.runs) groups.push_back(r.scenario_name + "/" + r.variant);
    checkReportGroups(readReportSpec(spec.report, "report"), groups);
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

SweepSpec selectRuns(const SweepSpec& spec, const std::vector<std::string>& worlds,
                     const std::vector<unsigned long long>& seeds) {
  auto has = [](const auto& list, const auto& value) { return std::find(list.begin(), list.end(), value) != list.end(); };
  for (const auto& w : worlds)
    if (std::none_of(spec.runs.begin(), spec.runs.end(), [&](const SweepRun& r) { return r.world == w; }))
      throw Error("--worlds: the sweep has no world '" + w + "'");
  for (const auto k : seeds)
    if (std::none_of(spec.runs.begin(), spec.runs.end(), [&](const SweepRun& r) { return r.seed == k; }))
      throw Error("--seeds: the sweep has no seed " + std::to_string(k));
  SweepSpec out = spec;
  out.runs.clear();
  for (const auto& r : spec.runs)
    if ((worlds.empty() || has(worlds, r.world)) && (seeds.empty() || has(seeds, r.seed))) out.runs.push_back(r);
  return out;
}

std::string recordingPath(const std::string& out_dir, const std::string& run_id) {
  return out_dir + "/runs/" + run_id + "/recording.screc";
}

namespace {

// Starts one `scx explore` for a run; its output goes to its own log, where a crash shows.
pid_t spawnRun(const SweepRun& run, const SweepOptions& options, const std::string& out_dir) {
  const std::string dir = out_dir + "/runs/" + run.id;
  core::makeDirectories(dir);
  std::vector<std::string> args = {options.scx_binary, "explore", "--config", run.scenario, "--out", dir};
  for (const auto& o : run.overrides) args.insert(args.end(), {"--set", o});
  for (const auto& o : options.extra_overrides) args.insert(args.end(), {"--set", o});
  if (run.records) args.insert(args.end(), {"--record", recordingPath(out_dir, run.id)});
  if (!run.follows.empty()) args.insert(args.end(), {"--set", "mission.replay=" + recordingPath(out_dir, run.follows)});
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t files;
  posix_spawn_file_actions_init(&files);
  const std::string log = dir + "/explore.log";
  posix_spawn_file_actions_addopen(&files, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&files, STDOUT_FILENO, STDERR_FILENO);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, options.scx_binary.c_str(), &files, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&files);
  if (rc != 0) throw Error("sweep: cannot start " + options.scx_binary + ": " + std::strerror(rc));
  return pid;
}

bool finished(const std::string& out_dir, const std::string& run_id) {
  return std::filesystem::exists(out_dir + "/runs/" + run_id + "/summary.json");
}

// What `scx report` reads besides the runs.
void writeManifest(const SweepSpec& spec, const SweepOptions& options, const std::string& out_dir) {
  nlohmann::json runs = nlohmann::json::array();
  for (const auto& r : spec.runs)
    runs.push_back({{"id", r.id}, {"scenario", r.scenario_name}, {"variant", r.variant}, {"world", r.world},
                    {"seed", r.seed}, {"overrides", r.overrides}, {"records", r.records}, {"follows", r.follows}});
  const nlohmann::json manifest = {{"name", spec.name}, {"file", spec.file}, {"command", options.command},
                                   {"report", yamlToJson(spec.report)}, {"runs", runs}};
  core::writeTextAtomic(out_dir + "/sweep.json", manifest.dump(2) + "\n");
}

}  // namespace

SweepOutcome runSweep(const SweepSpec& spec, const SweepOptions& options, const std::string& out_dir) {
  if (options.jobs < 1) throw Error("--jobs must be at least 1");
  core::makeDirectories(out_dir + "/runs");
  writeManifest(spec, options, out_dir);
  std::vector<const SweepRun*> todo;
  SweepOutcome outcome;
  for (const SweepRun& run : spec.runs) {
    if (static_cast<int>(run.shard_key % options.shard_count) != options.shard_index) continue;
    ++outcome.total;
    if (finished(out_dir, run.id)) {
      ++outcome.skipped;
      continue;
    }
    todo.push_back(&run);
  }

  std::vector<Running> running;
  size_t done = 0;
  const InterruptGuard guard;
  const bool terminal = ::isatty(STDERR_FILENO);
  auto report = [&] {
    if (!terminal) return;
    std::fprintf(stderr, "\rsweep %s: %zu / %zu runs done, %zu running, %zu failed", spec.name.c_str(),
                 done + outcome.skipped, outcome.total, running.size(), outcome.failed.size());
  };
  // A follower waits while its recording is pending or running (other runs start meanwhile); a
  // failed recording fails it.
  auto recordingUnderWay = [&](const SweepRun& run) {
    for (const Running& r : running)
      if (r.id == run.follows) return true;
    for (const SweepRun* t : todo)
      if (t->id == run.follows) return true;
    return false;
  };
  while (!todo.empty() || !running.empty()) {
    if (g_interrupted) {
      for (const Running& r : running) ::kill(r.pid, SIGTERM);
      for (const Running& r : running) ::waitpid(r.pid, nullptr, 0);
      throw Error("sweep interrupted: " + std::to_string(running.size()) +
                  " run(s) stopped; the same command resumes it");
    }
    for (auto it = todo.begin(); it != todo.end() && static_cast<int>(running.size()) < options.jobs;) {
      const SweepRun& run = **it;
      if (!run.follows.empty() && !finished(out_dir, run.follows)) {
        if (recordingUnderWay(run)) {
          ++it;
          continue;
        }
        ++done;
        outcome.failed.push_back(run.id + " (its recording " + run.follows + " failed)");
        it = todo.erase(it);
        continue;
      }
      running.push_back({spawnRun(run, options, out_dir), run.id});
      it = todo.erase(it);
      report();
    }
    if (running.empty()) continue;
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
