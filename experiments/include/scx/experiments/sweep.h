#pragma once
// Sweeps: the cross product of scenario files, named override sets, worlds and seeds, each run a
// separate `scx explore` process (a crash loses one run, not the sweep, and is reported), resumable
// (a run whose summary.json exists is skipped) and shardable (--shard i/N takes every N-th run, so
// one sweep spreads over machines as a job array).
//
// SWEEP.yaml:
//   name: full_systems
//   scenarios: [../configs/sc_explorer.yaml, ../configs/active3d_tsdf.yaml]  # relative to this file
//   variants:                       # named override sets (default: one set "base" without overrides)
//     base: []
//     no_confidence: ["map.view.kind=hierarchical"]
//   worlds:                         # named world overrides (default: the scenarios' own world)
//     w1000: ["world.seed=1000"]
//     office: ["world.generator.style=office", "world.seed=1001"]
//   seeds: [0, 1, 2, 3, 4]          # or `seed_count: 5` for 0..4
//   common: ["mission.budget_s=600"]  # applied to every run, before the variant's and the world's
// Runs land in OUT/runs/<scenario>__<variant>__<world>__seed<k>/ with the process's log beside them.
#include <string>
#include <vector>

namespace scx::experiments {

struct SweepRun {
  std::string id;
  std::string scenario;                 // path of the scenario file
  std::vector<std::string> overrides;   // --set assignments, in order
  std::string scenario_name, variant, world;
  unsigned long long seed = 0;
};

struct SweepSpec {
  std::string name;
  std::vector<SweepRun> runs;           // the cross product, in a fixed order
};

// Reads a sweep file (scx::Error naming the file and the key on a problem).
SweepSpec loadSweep(const std::string& path);

struct SweepOptions {
  int jobs = 1;          // processes at once
  int shard_index = 0;   // this shard takes runs with index % shard_count == shard_index
  int shard_count = 1;
  std::string scx_binary;  // the `scx` executable that runs each mission
  std::vector<std::string> extra_overrides;  // appended to every run (e.g. for smoke versions)
};

struct SweepOutcome {
  size_t total = 0, skipped = 0, succeeded = 0;
  std::vector<std::string> failed;  // ids of runs whose process failed
};

// Parses "i/N" (scx::Error otherwise).
void parseShard(const std::string& text, int& index, int& count);

SweepOutcome runSweep(const SweepSpec& spec, const SweepOptions& options, const std::string& out_dir);

}  // namespace scx::experiments
