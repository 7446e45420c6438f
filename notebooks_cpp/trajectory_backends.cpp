// # Rest-to-rest against continuous flight
//
// Question: how much faster do SC-Explorer and Active3D + TSDF explore when the MAV flies through
// its viewpoints without stopping (the `ceres` back-end refining several tree segments at once and
// the next motion planned ahead, from the moving state) than with the paper's execution (each tree
// segment flown from rest to rest by velocity ramps, replanning on arrival)? The paper flies the
// latter and makes no claim on the former; fast exploration planners (FUEL) fly continuously.
//
// Each (world, seed) is flown with every execution, so the speed-ups are paired: T_paper / T - 1 per
// pair, then mean and sample std over the pairs (a pair whose run never reached the target counts
// at the budget). The check (sc_explorer_continuous.yaml on the default world, 5 seeds):
// mean speed until T_M80 at least 0.85 m/s, T_C80 and T_M80 not worse than the paper's execution
// on the same seeds, no collision, fallbacks under 5 % of the trajectories.
#include <map>
#include <optional>

#include "notebook.h"

using namespace scx::notebook;
using scx::experiments::MapMetrics;
using scx::experiments::RunResult;

namespace {

const std::vector<std::pair<std::string, std::string>> kSystems = {{"sc_explorer_continuous", "SC-Explorer"},
                                                                   {"active3d_tsdf_continuous", "Active3D + TSDF"}};
const std::vector<std::pair<std::string, std::string>> kExecutions = {
    {"ramp", "ramp / on arrival (paper)"}, {"ceres", "ceres / on arrival"}, {"continuous", "ceres / ahead"}};

// The runs of a group by (world, seed).
std::map<std::pair<std::string, unsigned long long>, const RunResult*> byPair(const SweepResults& r,
                                                                              const std::string& group) {
  std::map<std::pair<std::string, unsigned long long>, const RunResult*> out;
  for (const RunResult* run : r.runsOf(group)) out[{run->world, run->seed}] = run;
  return out;
}

// Mean and std of a flight figure over a group's runs (NaN values left out).
scx::experiments::MeanStd flightStat(const std::vector<const RunResult*>& runs,
                                     double (*of)(const scx::experiments::FlightSummary&)) {
  std::vector<double> values;
  for (const RunResult* run : runs)
    if (run->flight) values.push_back(of(*run->flight));
  return scx::experiments::meanStd(values);
}

double fallbackShare(const scx::experiments::FlightSummary& f) {
  double n = 0;
  for (const auto& [reason, count] : f.fallbacks) n += count;
  return f.trajectories > 0 ? n / f.trajectories : 0.0;
}

// The check on one world: every condition, with its figure.
void checkOnWorld(const SweepResults& r, const std::string& world, Notebook& nb) {
  const std::string ours = "sc_explorer_continuous/continuous", paper = "sc_explorer_continuous/ramp";
  std::vector<const RunResult*> runs;
  for (const RunResult* run : r.runsOf(ours))
    if (run->world == world) runs.push_back(run);
  if (runs.empty()) return;
  const auto a = byPair(r, paper);
  size_t collisions = 0, slower_c = 0, slower_m = 0, paired = 0;
  for (const RunResult* run : runs) {
    collisions += run->collided;
    if (!a.count({run->world, run->seed})) continue;
    ++paired;
    const RunResult& p = *a.at({run->world, run->seed});
    slower_c += timeTo(*run, &MapMetrics::C, 0.8) > timeTo(p, &MapMetrics::C, 0.8);
    slower_m += timeTo(*run, &MapMetrics::M, 0.8) > timeTo(p, &MapMetrics::M, 0.8);
  }
  const auto speed = flightStat(runs, [](const scx::experiments::FlightSummary& f) { return f.exploring_speed_mps; });
  const auto share = flightStat(runs, fallbackShare);
  nb.section("The issue's check: sc_explorer_continuous.yaml on world " + world);
  nb.table(
      {"condition", "scx", "holds"},
      {{"mean speed until T_M80 >= 0.85 m/s", plusMinus(speed, 1, 2) + " m/s", speed.mean >= 0.85 ? "yes" : "no"},
       {"T_C80 not worse than the paper's execution, same seeds",
        std::to_string(slower_c) + " of " + std::to_string(paired) + " runs slower", slower_c == 0 ? "yes" : "no"},
       {"T_M80 not worse than the paper's execution, same seeds",
        std::to_string(slower_m) + " of " + std::to_string(paired) + " runs slower", slower_m == 0 ? "yes" : "no"},
       {"no collision", std::to_string(collisions) + " of " + std::to_string(runs.size()),
        collisions == 0 ? "yes" : "no"},
       {"fallbacks under 5 % of the trajectories", plusMinus(share, 100, 1) + " %", share.mean < 0.05 ? "yes" : "no"}});
}

}  // namespace

int main(int argc, char** argv) {
  return runNotebook(
      argc, argv, "trajectory_backends", "Rest-to-rest and continuous flight", [](const SweepResults& r, Notebook& nb) {
        nb.section("Speed-up of each execution over the paper's, paired by world and seed");
        std::vector<std::vector<std::string>> rows;
        for (const auto& [system, system_label] : kSystems)
          for (const auto& [execution, label] : kExecutions) {
            const std::string group = system + "/" + execution, paper = system + "/ramp";
            if (execution == "ramp" || r.runsOf(group).empty() || r.runsOf(paper).empty()) continue;
            const auto speed =
                flightStat(r.runsOf(group), [](const scx::experiments::FlightSummary& f) { return f.mean_speed_mps; });
            const auto paper_speed =
                flightStat(r.runsOf(paper), [](const scx::experiments::FlightSummary& f) { return f.mean_speed_mps; });
            rows.push_back({system_label + ", " + label,
                            plusMinus(pairedSpeedUp(r, paper, group, &MapMetrics::C, 0.8).speed_up, 100, 1),
                            plusMinus(pairedSpeedUp(r, paper, group, &MapMetrics::M, 0.8).speed_up, 100, 1),
                            plusMinus(speed, 1, 2) + " (paper's: " + plusMinus(paper_speed, 1, 2) + ")"});
          }
        nb.table({"system, execution", "T_C80 speed-up [%]", "T_M80 speed-up [%]", "mean speed [m/s]"}, rows);
        nb.paragraph(
            "Speed-up T_paper / T - 1 per (world, seed), mean ± sample std over the pairs; positive is faster. "
            "Mean speed: path length over the mission's time, from the flown states.");
        checkOnWorld(r, "w0", nb);
      });
}
