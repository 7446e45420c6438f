#pragma once
// A finished sweep read back for `scx report`: DIR/sweep.json (written by scx sweep) and, per
// finished run (its completion marker, experiments/run_folder.h), DIR/runs/<id>/summary.json and
// metrics.csv (experiments/mission_outputs.h).
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "scx/experiments/metrics_file.h"

namespace scx::experiments {

// How a run flew (summary.json's "flight"; mission_outputs.h).
struct FlightSummary {
  double path_length_m = 0, mean_speed_mps = 0;
  double exploring_speed_mps = 0;  // path length until T_M80 over T_M80; NaN where M never reached 80 %
  double path_to_m80_m = 0;        // path length until T_M80; NaN where M never reached 80 %
  double stalls = 0;               // metrics.h's stallCount of M before T_M80 (or the budget)
  double tracking_mean_m = 0, tracking_max_m = 0;
  double trajectories = 0;                  // motions that move the robot (not turns in place)
  std::map<std::string, double> fallbacks;  // by reason (planners::Fallback's names), among them
};

// How close the body came to the ground truth (summary.json's "clearance"; clearance.h).
struct ClearanceSummary {
  double min_m = 0, p01_m = 0, below_radius_s = 0;
  double body_radius_m = 0;  // mission.body_radius of the run's config; NaN where absent
};

struct RunResult {
  std::string id;     // <scenario>__<variant>__<world>__seed<k>
  std::string dir;    // its run folder (motions.csv, trajectory.csv, ... beside the files read here)
  std::string group;  // <scenario>/<variant>
  std::string world;
  unsigned long long seed = 0;
  double budget_s = 0;
  bool collided = false;
  std::vector<MetricsSample> metrics;         // NaN where a ratio's denominator is empty
  std::optional<FlightSummary> flight;        // absent in the summaries of scx before it
  std::optional<ClearanceSummary> clearance;  // absent before it, and null for a replay
  double plan_ms_per_s = 0;                   // the plan stage's wall time per simulated second (NaN where absent)
  std::string commit;                         // the commit of the scx that made it (summary.json's scx.commit)
};

struct SweepResults {
  std::string dir;
  std::string name;
  std::string file;                 // the sweep file, when sweep.json names it
  std::string command;              // the command that ran the sweep, when sweep.json has it
  nlohmann::json report;            // its report section, or null
  std::vector<RunResult> runs;      // in the sweep's order
  std::vector<std::string> groups;  // in order of first appearance
  std::vector<std::string> notes;   // runs left out, and why

  std::vector<const RunResult*> runsOf(const std::string& group) const;
};

RunResult loadRun(const std::string& run_dir, const std::string& id);

// Every run of DIR/sweep.json. A run without its completion marker (experiments/run_folder.h) is an
// error, or with skip_missing a note (an unfinished shard, a crashed or killed mission). A run whose metrics stop short of its budget is left
// out with a note: a mission writes its last sample at the budget, also after a collision, so its
// final and expected figures would not be comparable.
SweepResults loadSweepResults(const std::string& dir, bool skip_missing);

}  // namespace scx::experiments
