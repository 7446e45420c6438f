#include "scx/experiments/run_results.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <map>
#include <sstream>

#include <fmt/format.h>

#include "scx/core/error.h"
#include "scx/core/files.h"
#include "scx/experiments/run_folder.h"

namespace scx::experiments {
namespace {

// A mission's last sample lands on its budget, up to the 3 decimals of metrics.csv.
constexpr double kTimeTolerance = 1e-3;

nlohmann::json readJson(const std::string& path) {
  if (!std::filesystem::exists(path)) throw Error(path + ": missing");
  try {
    return nlohmann::json::parse(core::readText(path));
  } catch (const nlohmann::json::parse_error& e) {
    throw Error(path + ": malformed JSON (" + e.what() + ")");
  }
}

double number(const nlohmann::json& j, const std::string& key, const std::string& path) {
  if (!j.is_object() || !j.contains(key) || !j[key].is_number())
    throw Error(path + ": '" + key + "' missing or not a number");
  return j[key].get<double>();
}

// summary.json's "flight" section (scx::Error naming a malformed field).
FlightSummary readFlight(const nlohmann::json& j, const std::string& path) {
  FlightSummary f;
  f.path_length_m = number(j, "path_length_m", path);
  f.mean_speed_mps = number(j, "mean_speed_mps", path);
  f.exploring_speed_mps = j.contains("exploring_speed_mps") && j["exploring_speed_mps"].is_null()
                              ? std::numeric_limits<double>::quiet_NaN()
                              : number(j, "exploring_speed_mps", path);
  // Written since the stall count was added; NaN in older summaries, like a run that never reached M80.
  const auto optional_number = [&](const char* key) {
    return !j.contains(key) || j[key].is_null() ? std::numeric_limits<double>::quiet_NaN() : number(j, key, path);
  };
  f.path_to_m80_m = optional_number("path_to_m80_m");
  f.stalls = optional_number("stalls");
  const auto tracking = j.contains("tracking_error_m") ? j["tracking_error_m"] : nlohmann::json();
  f.tracking_mean_m = number(tracking, "mean", path + " tracking_error_m");
  f.tracking_max_m = number(tracking, "max", path + " tracking_error_m");
  f.trajectories = number(j, "trajectories", path);
  if (!j.contains("fallbacks") || !j["fallbacks"].is_object())
    throw Error(path + ": 'fallbacks' missing or not an object");
  for (const auto& [reason, count] : j["fallbacks"].items()) f.fallbacks[reason] = number(j["fallbacks"], reason, path);
  return f;
}

// summary.json's "clearance" section, with the body radius of its config.
ClearanceSummary readClearance(const nlohmann::json& summary, const std::string& path) {
  const nlohmann::json& j = summary["clearance"];
  ClearanceSummary c;
  c.min_m = number(j, "min_m", path + " clearance");
  c.p01_m = number(j, "p01_m", path + " clearance");
  c.below_radius_s = number(j, "below_radius_s", path + " clearance");
  const nlohmann::json* body = &summary;
  for (const char* key : {"config", "mission", "body_radius"})
    body = body && body->is_object() && body->contains(key) ? &(*body)[key] : nullptr;
  c.body_radius_m = body && body->is_number() ? body->get<double>() : std::numeric_limits<double>::quiet_NaN();
  return c;
}

std::vector<std::string> split(const std::string& s, const std::string& separator) {
  std::vector<std::string> out;
  size_t start = 0;
  for (size_t at; (at = s.find(separator, start)) != std::string::npos; start = at + separator.size())
    out.push_back(s.substr(start, at - start));
  out.push_back(s.substr(start));
  return out;
}

}  // namespace

std::vector<const RunResult*> SweepResults::runsOf(const std::string& group) const {
  std::vector<const RunResult*> out;
  for (const auto& r : runs)
    if (r.group == group) out.push_back(&r);
  return out;
}

RunResult loadRun(const std::string& run_dir, const std::string& id) {
  const std::vector<std::string> parts = split(id, "__");
  if (parts.size() != 4 || parts[3].rfind("seed", 0) != 0 || parts[3].size() == 4 ||
      parts[3].find_first_not_of("0123456789", 4) != std::string::npos)
    throw Error("run id '" + id + "': expected <scenario>__<variant>__<world>__seed<k>");
  RunResult run;
  run.id = id;
  run.dir = run_dir;
  run.group = parts[0] + "/" + parts[1];
  run.world = parts[2];
  run.seed = std::stoull(parts[3].substr(4));
  const std::string summary_path = run_dir + "/summary.json";
  const nlohmann::json summary = readJson(summary_path);
  run.budget_s = number(summary, "budget_s", summary_path);
  run.collided = number(summary, "collisions", summary_path) > 0;
  if (summary.contains("flight")) run.flight = readFlight(summary["flight"], summary_path + " flight");
  if (summary.contains("clearance") && !summary["clearance"].is_null())
    run.clearance = readClearance(summary, summary_path);
  run.plan_ms_per_s = std::numeric_limits<double>::quiet_NaN();
  if (summary.contains("stage_wall_time_s") && summary["stage_wall_time_s"].is_object() &&
      summary["stage_wall_time_s"].contains("plan") && summary.contains("sim_time_s")) {
    const double sim = number(summary, "sim_time_s", summary_path);
    if (sim > 0)
      run.plan_ms_per_s =
          1000.0 * number(summary["stage_wall_time_s"], "plan", summary_path + " stage_wall_time_s") / sim;
  }
  if (summary.contains("scx") && summary["scx"].is_object() && summary["scx"].contains("commit") &&
      summary["scx"]["commit"].is_string())
    run.commit = summary["scx"]["commit"];
  run.metrics = readMetricsCsv(run_dir + "/metrics.csv");
  return run;
}

SweepResults loadSweepResults(const std::string& dir, bool skip_missing) {
  const std::string path = dir + "/sweep.json";
  if (!std::filesystem::exists(path))
    throw Error(path +
                ": missing (scx sweep writes it; rerunning the sweep's command writes it without "
                "rerunning finished runs)");
  const nlohmann::json sweep = readJson(path);
  if (!sweep.is_object() || !sweep.contains("name") || !sweep["name"].is_string() || !sweep.contains("runs") ||
      !sweep["runs"].is_array())
    throw Error(path + ": expected an object with 'name' (a string) and 'runs' (a list)");
  SweepResults out;
  out.dir = dir;
  out.name = sweep["name"];
  if (sweep.contains("file") && sweep["file"].is_string()) out.file = sweep["file"];
  if (sweep.contains("command") && sweep["command"].is_string()) out.command = sweep["command"];
  out.report = sweep.value("report", nlohmann::json());
  for (size_t i = 0; i < sweep["runs"].size(); ++i) {
    const nlohmann::json& entry = sweep["runs"][i];
    if (!entry.is_object() || !entry.contains("id") || !entry["id"].is_string())
      throw Error(path + ": runs[" + std::to_string(i) + "] has no 'id' string");
    const std::string id = entry["id"];
    const std::string run_dir = dir + "/runs/" + id;
    // Only the completion marker, written after every other output, says a run is whole.
    if (!runFinished(run_dir)) {
      if (!skip_missing)
        throw Error(run_dir + "/" + kCompletionMarker +
                    ": missing (the run has not finished, was stopped or failed: see its explore.log; "
                    "--skip-missing reports without it)");
      out.notes.push_back("run " + id + " left out: it is not finished (not run yet, stopped or failed)");
      continue;
    }
    RunResult run = loadRun(run_dir, id);
    const double end = run.metrics.back().time;
    if (end < run.budget_s - kTimeTolerance) {
      out.notes.push_back(fmt::format("run {} left out: its metrics.csv ends at {:g} s, before its budget of {:g} s",
                                      id, end, run.budget_s));
      continue;
    }
    out.runs.push_back(std::move(run));
  }
  if (out.runs.empty()) throw Error(path + ": no finished runs to report");
  for (const auto& r : out.runs)
    if (std::find(out.groups.begin(), out.groups.end(), r.group) == out.groups.end()) out.groups.push_back(r.group);
  return out;
}

}  // namespace scx::experiments
