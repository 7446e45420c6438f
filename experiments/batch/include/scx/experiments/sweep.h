#pragma once
// Sweeps: the cross product of scenario files, named override sets, worlds and seeds, each run a
// separate `scx explore` process (a crash loses one run, not the sweep, and is reported; it dies
// with the sweep), resumable (a run with its completion marker, experiments/run_folder.h, is
// skipped; any other is rerun) and shardable (--shard i/N takes every N-th run, so one sweep spreads
// over machines as a job array, experiments/slurm.h; each shard holds a lock,
// experiments/shard_lock.h). A sweep's settings are part of its identity: a resume whose --set
// differs from what its finished runs were made with is refused, naming the differences.
//
// SWEEP.yaml:
//   name: full_systems
//   scenarios: [../configs/sc_explorer.yaml, ../configs/active3d_tsdf.yaml]  # relative to this file
//   variants:                       # named override sets (default: one set "base" without overrides)
//     base: []
//     noconfidence: ["map.view.kind=hierarchical"]
//     exp: {scenarios: [sc_explorer], set: ["planner.gain.kind=exp"]}  # for these scenarios only
//   worlds:                         # named world overrides (default: the scenarios' own world)
//     w1000: ["world.seed=1000"]
//     office: ["world.generator.style=office", "world.seed=1001"]
//   seeds: [0, 1, 2, 3, 4]          # or `seed_count: 5` for 0..4
//   common: ["mission.budget_s=600"]  # applied to every run, before the variant's and the world's
//   record:                         # optional: a recorded-prediction study (Sec. VI-B to VI-D)
//     scenario: ../configs/active3d_tsdf.yaml
//     overrides: ["predictor.kind=network", "mission.predict_rate=1"]
//   report: {...}                   # optional: the layout of `scx report` (experiments/report_spec.h)
// Runs land in OUT/runs/<scenario>__<variant>__<world>__seed<k>/ with the process's log beside them
// (explore.log, whose last line the sweep appends: how the process ended). Run ids are unique.
// With `record`, that scenario is first flown once per world and seed with --record (run
// <scenario>__record__<world>__seed<k>, file recording.screc in its folder), and every other run of
// that world and seed follows it (mission.replay): all of them fuse identical frames and completions.
// OUT/sweep.json lists the runs, the report section and the command, for `scx report`.
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

namespace scx::experiments {

inline constexpr const char* kSweepLog = "explore.log";        // in each run's folder
inline constexpr const char* kExitLinePrefix = "scx sweep: ";  // the log's last line: how the run ended
inline constexpr const char* kReplayKey = "mission.replay";    // where a follower's recording lies

struct SweepRun {
  std::string id;
  std::string scenario;                // path of the scenario file
  std::vector<std::string> overrides;  // --set assignments, in order
  std::string scenario_name, variant, world;
  unsigned long long seed = 0;
  bool records = false;  // flown with --record, for the runs that follow it
  std::string follows;   // id of the recording run this one replays (empty: none)
  size_t shard_key = 0;  // runs of one key land in one shard (a recording and its followers)
};

struct SweepSpec {
  std::string name;
  std::string file;            // the sweep file
  std::vector<SweepRun> runs;  // recording runs first, then the cross product, in a fixed order
  YAML::Node report;           // the `report:` section (null when absent)
};

// Reads a sweep file (scx::Error naming the file and the key on a problem).
SweepSpec loadSweep(const std::string& path);

struct SweepOptions {
  int jobs = 1;         // processes at once
  int shard_index = 0;  // this shard takes runs with index % shard_count == shard_index
  int shard_count = 1;
  std::string scx_binary;                    // the `scx` executable that runs each mission
  std::vector<std::string> extra_overrides;  // appended to every run (e.g. for smoke versions)
  std::string command;                       // the command line, recorded in sweep.json
};

struct SweepOutcome {
  size_t total = 0, skipped = 0, succeeded = 0;
  std::vector<std::string> failed;  // ids of runs whose process failed
};

// The runs of the given worlds and seeds only (all when a list is empty), e.g. for a one-seed smoke
// version; scx::Error when a name or seed is not in the sweep.
SweepSpec selectRuns(const SweepSpec& spec, const std::vector<std::string>& worlds,
                     const std::vector<unsigned long long>& seeds);

// Parses "i/N" (scx::Error otherwise).
void parseShard(const std::string& text, int& index, int& count);

// The recording a run of `follows` replays, inside out_dir.
std::string recordingPath(const std::string& out_dir, const std::string& run_id);

// The shard of N that owns a run.
size_t shardOf(const SweepRun& run, int shard_count);

// Refuses (scx::Error) when OUT's finished runs were made with other overrides than these options
// give them, naming each difference.
void checkSettingsUnchanged(const SweepSpec& spec, const SweepOptions& options, const std::string& out_dir);

// OUT/sweep.json: what `scx report` and `scx sweep --status` read besides the runs.
void writeSweepManifest(const SweepSpec& spec, const SweepOptions& options, const std::string& out_dir);

// Runs this shard's unfinished runs (after checkSettingsUnchanged, holding the shard's lock).
SweepOutcome runSweep(const SweepSpec& spec, const SweepOptions& options, const std::string& out_dir);

}  // namespace scx::experiments
