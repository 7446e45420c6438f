#include "scx/experiments/sweep.h"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>
#include <optional>

#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>

#include "scx/core/error.h"
#include "scx/core/files.h"
#include "scx/core/options.h"
#include "scx/experiments/child_process.h"
#include "scx/experiments/interrupt.h"
#include "scx/experiments/log.h"
#include "scx/experiments/report_spec.h"
#include "scx/experiments/run_folder.h"
#include "scx/experiments/shard_lock.h"
#include "scx/experiments/yaml_json.h"

namespace scx::experiments {
namespace {

// A named override set; a variant may apply to some of the sweep's scenarios only.
struct NamedOverrides {
  std::string name;
  std::vector<std::string> sets;       // --set assignments
  std::vector<std::string> scenarios;  // the scenario names (file stems) it applies to; empty: all
};
using Named = std::vector<NamedOverrides>;

// A scenario's or sweep's name: its file's stem.
std::string stemOf(const std::string& file) { return std::filesystem::path(file).stem().string(); }

// Every entry of a list of --set assignments is key=value.
void requireAssignments(const std::vector<std::string>& list, const std::string& path) {
  for (size_t i = 0; i < list.size(); ++i)
    if (list[i].find('=') == std::string::npos) throw Error(core::elementPath(path, i) + ": expected key=value");
}

// A list of --set assignments.
std::vector<std::string> readAssignments(const YAML::Node& list, const std::string& path) {
  std::vector<std::string> out;
  if (!list || list.IsNull()) return out;
  core::convert(list, path, out);
  requireAssignments(out, path);
  return out;
}

// `record:` of a sweep file.
struct RecordSection : core::Options<RecordSection> {
  std::string scenario;
  std::vector<std::string> overrides;

  template <class V>
  void fields(V& v) {
    v.text("scenario", scenario, "the scenario flown with --record, relative to the sweep file");
    v.value("overrides", overrides, "", "--set assignments of the recording runs");
  }
  void check(const std::string& path) const {
    core::require(!scenario.empty(), path + ".scenario", "the scenario flown with --record is required");
    requireAssignments(overrides, path + ".overrides");
  }
};

// A variant restricted to some scenarios: {scenarios: [names], set: [key=value, ...]}.
struct RestrictedVariant : core::Options<RestrictedVariant> {
  std::vector<std::string> scenarios, set;

  template <class V>
  void fields(V& v) {
    v.value("scenarios", scenarios, "", "the scenario names (file stems) it applies to");
    v.value("set", set, "", "its --set assignments");
  }
  void check(const std::string& path) const {
    core::require(!scenarios.empty(), path + ".scenarios", "expected a non-empty list of scenario names");
    requireAssignments(set, path + ".set");
  }
};

// A sweep file (sweep.h); `variants`, `worlds` and `report` are mappings of the user's names.
struct SweepFile : core::Options<SweepFile> {
  std::string name;
  std::vector<std::string> scenarios;
  std::optional<RecordSection> record;
  YAML::Node report, variants, worlds;
  std::vector<double> seeds;
  int seed_count = 0;
  std::vector<std::string> common;

  template <class V>
  void fields(V& v) {
    v.text("name", name, "the sweep's name (default: the file's stem)");
    v.value("scenarios", scenarios, "", "scenario files, relative to the sweep file");
    v.optionalSection("record", record, "a recording stage the other runs follow");
    v.yaml("report", report, "the layout of scx report (report_spec.h)");
    v.yaml("variants", variants, "named override sets");
    v.yaml("worlds", worlds, "named world overrides");
    v.value("seeds", seeds, "", "the seeds (or seed_count)");
    v.number("seed_count", seed_count, core::Range::nonNegative(), "", "seeds 0 .. seed_count - 1");
    v.value("common", common, "", "--set assignments of every run, before the variant's and the world's");
  }
  void check(const std::string& path) const {
    core::require(!scenarios.empty(), core::keyPath(path, "scenarios"),
                  "a sweep needs a non-empty list of scenario files");
    core::require(!seeds.empty() || seed_count >= 1, core::keyPath(path, "seeds"),
                  "give 'seeds' (a list) or 'seed_count' (>= 1)");
    for (const double seed : seeds)
      core::require(seed >= 0 && seed == std::floor(seed), core::keyPath(path, "seeds"),
                    "seeds are non-negative integers");
    requireAssignments(common, core::keyPath(path, "common"));
  }
};

// A mapping of names to lists of --set assignments, in file order; its keys are free names. Where
// `restrictable`, an entry may instead be a RestrictedVariant.
Named readNamedOverrides(const YAML::Node& map, const std::string& key, const std::string& fallback,
                         bool restrictable) {
  if (!map || map.IsNull()) return {{fallback, {}, {}}};
  if (!map.IsMap() || map.size() == 0) throw Error(key + ": expected a non-empty mapping of name: [key=value, ...]");
  Named out;
  for (const auto& kv : map) {
    const std::string name = kv.first.Scalar();
    const std::string path = key + "." + name;
    if (name.empty() || name.find_first_of("/ _") != std::string::npos)
      throw Error(path + ": names may not contain '/', ' ' or '_'");
    if (restrictable && kv.second.IsMap()) {
      RestrictedVariant entry;
      entry.read(core::ConfigNode(kv.second, path));
      entry.validate(path);
      out.push_back({name, entry.set, entry.scenarios});
    } else {
      out.push_back({name, readAssignments(kv.second, path), {}});
    }
  }
  return out;
}

using Clock = std::chrono::steady_clock;
double secondsSince(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

struct Running {
  pid_t pid;
  std::string id;
  Clock::time_point start;  // for the log only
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
  SweepFile file;
  file.name = stemOf(path);
  file.read(core::ConfigNode(root, ""));
  file.validate("");
  SweepSpec spec;
  spec.name = file.name;
  spec.file = path;
  const std::filesystem::path dir = std::filesystem::path(path).parent_path();
  // Scenario files are named relative to the sweep file.
  auto scenarioFile = [&](const std::string& f, const std::string& key) {
    const std::filesystem::path p = dir / f;
    if (!std::filesystem::exists(p)) throw Error(key + ": " + p.string() + " does not exist");
    return p.lexically_normal().string();
  };
  std::vector<std::string> scenarios;
  for (const auto& f : file.scenarios) scenarios.push_back(scenarioFile(f, "scenarios"));
  const std::string record_scenario = file.record ? scenarioFile(file.record->scenario, "record.scenario") : "";
  const std::vector<std::string> record_overrides = file.record ? file.record->overrides : std::vector<std::string>{};
  spec.report = file.report;
  const Named variants = readNamedOverrides(file.variants, "variants", "base", true);
  const Named worlds = readNamedOverrides(file.worlds, "worlds", "default", false);
  std::vector<double> seeds = file.seeds;
  if (seeds.empty())
    for (int k = 0; k < file.seed_count; ++k) seeds.push_back(k);
  const std::vector<std::string>& common = file.common;

  auto makeRun = [&](const std::string& scenario, const std::string& variant,
                     const std::vector<std::string>& variant_sets, const std::string& world,
                     const std::vector<std::string>& world_sets, double seed) {
    SweepRun run;
    run.scenario = scenario;
    run.scenario_name = stemOf(scenario);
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
      if (v.name == "record") throw Error("variants.record: the name is taken by the recording runs");
  for (const auto& v : variants)
    for (const auto& name : v.scenarios)
      if (std::none_of(scenarios.begin(), scenarios.end(), [&](const std::string& f) { return stemOf(f) == name; }))
        throw Error("variants." + v.name + ".scenarios: no scenario '" + name + "' in this sweep");
  // With a recording stage, one recording per world and seed; its followers share its shard.
  std::map<std::pair<std::string, double>, const SweepRun*> recordings;
  if (!record_scenario.empty()) {
    for (const auto& [world, world_sets, unused] : worlds)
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
    for (const auto& [variant, variant_sets, only] : variants) {
      if (!only.empty() && std::find(only.begin(), only.end(), stemOf(scenario)) == only.end()) continue;
      for (const auto& [world, world_sets, unused] : worlds)
        for (const double seed : seeds) {
          SweepRun run = makeRun(scenario, variant, variant_sets, world, world_sets, seed);
          run.shard_key = spec.runs.size() + followers.size();
          if (const auto it = recordings.find({world, seed}); it != recordings.end()) {
            run.follows = it->second->id;
            run.shard_key = it->second->shard_key;
          }
          followers.push_back(run);
        }
    }
  spec.runs.insert(spec.runs.end(), followers.begin(), followers.end());
  // Two runs of one id would share a folder and count twice in the report.
  std::map<std::string, size_t> ids;
  for (const auto& r : spec.runs)
    if (++ids[r.id] == 2)
      throw Error(path + ": run " + r.id + " appears twice (a seed, world, variant or scenario name listed twice?)");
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
  auto has = [](const auto& list, const auto& value) {
    return std::find(list.begin(), list.end(), value) != list.end();
  };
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

std::string runDir(const std::string& out_dir, const std::string& run_id) { return out_dir + "/runs/" + run_id; }
std::string logPath(const std::string& out_dir, const std::string& run_id) {
  return runDir(out_dir, run_id) + "/" + kSweepLog;
}

// The --set list a run is made with, apart from where its recording lies (not a setting of it).
std::vector<std::string> plannedOverrides(const SweepRun& run, const SweepOptions& options) {
  std::vector<std::string> out = run.overrides;
  out.insert(out.end(), options.extra_overrides.begin(), options.extra_overrides.end());
  return out;
}

// Starts one `scx explore` for a run; its output goes to its own log, where a crash shows. The
// child dies with the sweep, so a killed sweep leaves no mission running unseen.
pid_t spawnRun(const SweepRun& run, const SweepOptions& options, const std::string& out_dir) {
  const std::string dir = runDir(out_dir, run.id);
  core::makeDirectories(dir);
  std::vector<std::string> args = {options.scx_binary, "explore", "--force", "--config", run.scenario, "--out", dir};
  for (const auto& o : plannedOverrides(run, options)) args.insert(args.end(), {"--set", o});
  if (run.records) args.insert(args.end(), {"--record", recordingPath(out_dir, run.id)});
  if (!run.follows.empty())
    args.insert(args.end(), {"--set", std::string(kReplayKey) + "=" + recordingPath(out_dir, run.follows)});
  core::writeTextAtomic(logPath(out_dir, run.id), "");
  return startChild(args, {logPath(out_dir, run.id), true});
}

// The last line of a run's log says how its process ended (`scx sweep --status` reads it).
void appendExitLine(const std::string& out_dir, const std::string& run_id, int status) {
  const std::string line = WIFEXITED(status)
                               ? fmt::format("{}exit status {}\n", kExitLinePrefix, WEXITSTATUS(status))
                               : fmt::format("{}killed by signal {}\n", kExitLinePrefix, WTERMSIG(status));
  if (FILE* f = std::fopen(logPath(out_dir, run_id).c_str(), "a")) {
    std::fputs(line.c_str(), f);
    std::fclose(f);
  }
}

bool finished(const std::string& out_dir, const std::string& run_id) { return runFinished(runDir(out_dir, run_id)); }

// key -> value of a list of assignments; a later one wins, as in loadScenario.
std::map<std::string, std::string> assignmentsByKey(const std::vector<std::string>& list) {
  std::map<std::string, std::string> out;
  for (const auto& a : list) {
    const size_t eq = a.find('=');
    if (a.substr(0, eq) != kReplayKey) out[a.substr(0, eq)] = eq == std::string::npos ? "" : a.substr(eq + 1);
  }
  return out;
}

// "key=now (was before)" for every key whose value differs.
std::vector<std::string> differences(const std::vector<std::string>& planned, const std::vector<std::string>& made) {
  const auto now = assignmentsByKey(planned), before = assignmentsByKey(made);
  std::vector<std::string> out;
  for (const auto& [key, value] : now) {
    const auto it = before.find(key);
    if (it == before.end())
      out.push_back(key + "=" + value + " (was not set)");
    else if (it->second != value)
      out.push_back(key + "=" + value + " (was " + it->second + ")");
  }
  for (const auto& [key, value] : before)
    if (!now.count(key)) out.push_back(key + " not set (was " + value + ")");
  return out;
}

}  // namespace

void writeSweepManifest(const SweepSpec& spec, const SweepOptions& options, const std::string& out_dir) {
  nlohmann::json runs = nlohmann::json::array();
  for (const auto& r : spec.runs)
    runs.push_back({{"id", r.id},
                    {"scenario", r.scenario_name},
                    {"variant", r.variant},
                    {"world", r.world},
                    {"seed", r.seed},
                    {"overrides", r.overrides},
                    {"records", r.records},
                    {"follows", r.follows},
                    {"shard_key", r.shard_key}});
  // The shards of one sweep (a job array's tasks) keep the manifest, and so the command, that
  // their sweep's start wrote, rather than each naming itself.
  const std::string path = out_dir + "/sweep.json";
  if (options.shard_count > 1 && std::filesystem::exists(path)) {
    try {
      if (nlohmann::json::parse(core::readText(path)).value("runs", nlohmann::json()) == runs) return;
    } catch (const nlohmann::json::exception&) {
      // rewritten below
    }
  }
  const nlohmann::json manifest = {{"name", spec.name},
                                   {"file", spec.file},
                                   {"command", options.command},
                                   {"set", options.extra_overrides},
                                   {"report", yamlToJson(spec.report)},
                                   {"runs", runs}};
  core::writeTextAtomic(path, manifest.dump(2) + "\n");
}

void checkSettingsUnchanged(const SweepSpec& spec, const SweepOptions& options, const std::string& out_dir) {
  std::map<std::string, std::vector<std::string>> runs_by_change;
  for (const SweepRun& run : spec.runs) {
    if (!finished(out_dir, run.id)) continue;
    for (const auto& d :
         differences(plannedOverrides(run, options), finishedRunSettings(runDir(out_dir, run.id)).overrides))
      runs_by_change[d].push_back(run.id);
  }
  if (runs_by_change.empty()) return;
  std::string what;
  for (const auto& [change, ids] : runs_by_change)
    what += fmt::format("{}{} ({} run(s), e.g. {})", what.empty() ? "" : "; ", change, ids.size(), ids.front());
  throw Error(out_dir + ": its finished runs were made with other settings: " + what +
              ". A sweep's settings are part of its identity: rerun with the same --set, or use another --out");
}

size_t shardOf(const SweepRun& run, int shard_count) { return run.shard_key % static_cast<size_t>(shard_count); }

SweepOutcome runSweep(const SweepSpec& spec, const SweepOptions& options, const std::string& out_dir) {
  if (options.jobs < 1) throw Error("--jobs must be at least 1");
  checkSettingsUnchanged(spec, options, out_dir);
  core::makeDirectories(out_dir + "/runs");
  const ShardLock lock(out_dir, options.shard_index, options.shard_count);
  writeSweepManifest(spec, options, out_dir);
  std::vector<const SweepRun*> todo;
  SweepOutcome outcome;
  for (const SweepRun& run : spec.runs) {
    if (shardOf(run, options.shard_count) != static_cast<size_t>(options.shard_index)) continue;
    ++outcome.total;
    if (finished(out_dir, run.id)) {
      ++outcome.skipped;
      continue;
    }
    todo.push_back(&run);
  }

  std::vector<Running> running;
  const size_t to_run = todo.size();
  size_t done = 0, started = 0;
  const InterruptGuard guard;  // SIGINT / SIGTERM: the runs are stopped too, nothing keeps running unseen
  const auto sweep_start = Clock::now();
  spdlog::info("sweep {}: {} runs in this shard, {} already finished, {} to run, {} at once", spec.name, outcome.total,
               outcome.skipped, to_run, options.jobs);
  // The estimate assumes that the runs left take as long as those done (the wall time is only shown).
  auto ended = [&](const Running& r, const std::string& how) {
    const size_t left = to_run - done;
    spdlog::info("sweep {}: [{}/{}] {} {} after {}; {} left{}", spec.name, done, to_run, r.id, how,
                 formatDuration(secondsSince(r.start)), left,
                 left > 0 ? ", ETA " + formatDuration(secondsSince(sweep_start) / static_cast<double>(done) *
                                                      static_cast<double>(left))
                          : std::string());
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
    if (interruptSignal()) {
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
        spdlog::warn("sweep {}: [{}/{}] {} not run: its recording {} failed", spec.name, done, to_run, run.id,
                     run.follows);
        it = todo.erase(it);
        continue;
      }
      running.push_back({spawnRun(run, options, out_dir), run.id, Clock::now()});
      spdlog::info("sweep {}: [{}/{}] {} started", spec.name, ++started, to_run, run.id);
      it = todo.erase(it);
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
      if (!interruptSignal()) appendExitLine(out_dir, running[k].id, status);  // a stopped run is not a failed one
      if (WIFEXITED(status) && WEXITSTATUS(status) == 0 && finished(out_dir, running[k].id)) {
        ++outcome.succeeded;
        ended(running[k], "finished");
      } else {
        outcome.failed.push_back(running[k].id);
        ended(running[k], "FAILED (see its " + std::string(kSweepLog) + ")");
      }
      running.erase(running.begin() + static_cast<long>(k));
      break;
    }
  }
  return outcome;
}

}  // namespace scx::experiments
