#pragma once
// Hand-made sweep outputs for the report tests: sweep.json plus, per run, summary.json,
// metrics.csv and the completion marker as scx explore writes them, with coverage curves chosen so that every figure of the
// report is known exactly.
#include <algorithm>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "scx/core/files.h"
#include "scx/experiments/mission_outputs.h"
#include "scx/experiments/run_folder.h"

namespace scx::test {

struct FixtureRun {
  std::string id;
  std::vector<double> times;  // [s]
  std::vector<double> C;      // also M; E = min(1, C + 0.1), P = 0.9, unobserved_C = C / 2, others 0.5
  double budget_s = 180;
  int collisions = 0;
  nlohmann::json flight = nullptr;     // summary.json's "flight", where not null
  nlohmann::json clearance = nullptr;  // summary.json's "clearance", where not null
  double body_radius = -1;             // config.mission.body_radius, where not negative
  double plan_s = -1;                  // the plan stage's wall time over the budget, where not negative
  std::string commit = "f00d";         // summary.json's scx.commit
};

inline void writeFixtureRun(const std::string& dir, const FixtureRun& run) {
  std::vector<experiments::MetricsSample> samples;
  for (size_t i = 0; i < run.times.size(); ++i) {
    experiments::MetricsSample s;
    s.time = run.times[i];
    s.all = {std::min(1.0, run.C[i] + 0.1), run.C[i], run.C[i], 0.9, 0.5, 0.5, 0.5, 0.5};
    s.unobserved = {0.5, run.C[i] / 2, 0.0, 0.5, 0.5, 0.5, 0.5, 0.5};
    samples.push_back(s);
  }
  const std::string run_dir = dir + "/runs/" + run.id;
  core::makeDirectories(run_dir);
  experiments::writeMetricsCsv(samples, run_dir + "/metrics.csv");
  nlohmann::json summary = {{"seed", 0},
                            {"budget_s", run.budget_s},
                            {"collisions", run.collisions},
                            {"scx", {{"version", "0.4.0"}, {"commit", run.commit}}}};
  if (!run.flight.is_null()) summary["flight"] = run.flight;
  if (!run.clearance.is_null()) summary["clearance"] = run.clearance;
  if (run.body_radius >= 0) summary["config"] = {{"mission", {{"body_radius", run.body_radius}}}};
  if (run.plan_s >= 0) summary.update({{"sim_time_s", run.budget_s}, {"stage_wall_time_s", {{"plan", run.plan_s}}}});
  core::writeTextAtomic(run_dir + "/summary.json", summary.dump());
  experiments::markRunFinished(run_dir, {});
}

// Writes DIR/sweep.json (with `report`, which may be null) and the runs.
inline void writeFixtureSweep(const std::string& dir, const std::vector<FixtureRun>& runs,
                              const nlohmann::json& report = nullptr, const std::string& command = "") {
  nlohmann::json sweep = {{"name", "fixture"}, {"report", report}, {"runs", nlohmann::json::array()}};
  if (!command.empty()) sweep.update({{"command", command}, {"file", "fixture.yaml"}});
  for (const auto& r : runs) {
    sweep["runs"].push_back({{"id", r.id}});
    writeFixtureRun(dir, r);
  }
  core::makeDirectories(dir);
  core::writeTextAtomic(dir + "/sweep.json", sweep.dump(2));
}

// sc/base reaches C = 50 % at 60 and 120 s, 80 % at 120 and 180 s; a3d/base reaches 50 % in one of
// its runs (120 s) and 80 % in none, and one of its runs collided; oracle/base is a single run.
inline std::vector<FixtureRun> fixtureRuns() {
  const std::vector<double> t = {0, 60, 120, 180};
  return {{"sc__base__w0__seed0", t, {0, 0.5, 0.8, 0.9}},
          {"sc__base__w0__seed1", t, {0, 0.4, 0.7, 0.8}},
          {"a3d__base__w0__seed0", t, {0, 0.3, 0.5, 0.7}},
          {"a3d__base__w1__seed1", t, {0, 0.2, 0.3, 0.4}, 180, 1},
          {"oracle__base__w0__seed0", t, {0, 0.9, 1.0, 1.0}}};
}

}  // namespace scx::test
