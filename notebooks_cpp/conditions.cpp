// # Under which conditions does SC-aware planning explore faster, and why
//
// The paper's headline (tab:full, Sec. VI-G): SC-Explorer reaches a measured volume of M = 80 %
// about 35 % sooner than Active3D + voxblox (T_M80 8.0 against 10.8 min), which does not reach a
// coverage of C = 80 % in every run. scx's earlier full-system study found SC-Explorer slower than
// its Active3D + TSDF baseline. This notebook asks which conditions decide the ordering.
//
// Every comparison pairs an SC-Explorer group with a baseline group flown on the same (world, seed)
// under the same condition: the speed-up T_baseline / T_SC-Explorer - 1 per pair (positive: SC-
// Explorer faster; a run that never reached the target counts at the budget), then mean ± sample
// std over the pairs, and the pairs in which SC-Explorer was faster. The factors, each changed
// alone from the shipped systems (experiments/sweeps/conditions.yaml, default worlds):
//   (a) the gain on SC-Explorer's own stack (exp, sc, hybrid, occ, conf) against Active3D + TSDF;
//   (b) the oracle: the ground truth inside each prediction volume, or the release's whole oracle
//       map from t = 0, under the `sc` gain;
//   (d) the release's recovery and collision checking (the defaults) or scx's own earlier choices,
//       for all three systems;
//   (c) where the prediction volume sits, with oracle completions (conditions_placement.yaml);
//   (e) worlds of the paper's scale (conditions_paper_scale.yaml), tab:full's rows;
//   (f) domain shift: the apartment-trained network on noisy depth of offices
//       (conditions_domain_shift.yaml), and noise alone on apartments (conditions_noise.yaml).
// The other sweeps are read with --also (their groups differ from this sweep's).
// A condition reproduces tab:full's ordering when scx's SC-Explorer is faster (slower) than the
// baseline where the paper's is, on average and in most pairs.
#include <algorithm>
#include <fstream>
#include <sstream>

#include "notebook.h"
#include "scx/core/error.h"
#include "scx/experiments/run_folder.h"

using namespace scx::notebook;
using scx::experiments::MapMetrics;
using scx::experiments::RunResult;

namespace {

struct Comparison {
  std::string factor, condition, ours, baseline;
  // tab:full's ordering of SC-Explorer against this baseline, to C = 80 % and to M = 80 % (empty: no
  // claim): faster than both Active3D systems; 45 % slower than the Oracle to C80, within 3 % to M80.
  std::string paper_c = "faster", paper_m = "faster";
};

const std::vector<Comparison> kComparisons = {
    {"(d) recovery, collision checking", "the release's (default)", "sc_explorer/release", "active3d_tsdf/release"},
    {"(d) recovery, collision checking", "scx's own earlier choices", "sc_explorer/scx", "active3d_tsdf/scx"},
    {"(d) against Active3D + SCFusion", "the release's (default)", "sc_explorer/release", "active3d_scfusion/release"},
    {"(d) against Active3D + SCFusion", "scx's own earlier choices", "sc_explorer/scx", "active3d_scfusion/scx"},
    {"(d) within a system", "SC-Explorer: the release's against scx's own", "sc_explorer/release", "sc_explorer/scx",
     "", ""},
    {"(d) within a system", "Active3D + TSDF: the release's against scx's own", "active3d_tsdf/release",
     "active3d_tsdf/scx", "", ""},
    {"(d) within a system", "Active3D + SCFusion: the release's against scx's own", "active3d_scfusion/release",
     "active3d_scfusion/scx", "", ""},
    {"(a) gain on SC-Explorer's stack", "sc (eq:gain_sc, the paper's)", "sc_explorer/release", "active3d_tsdf/release"},
    {"(a) gain on SC-Explorer's stack", "exp (eq:gain_exploration)", "sc_explorer/exp", "active3d_tsdf/release"},
    {"(a) gain on SC-Explorer's stack", "hybrid (eq:gain_hybrid)", "sc_explorer/hybrid", "active3d_tsdf/release"},
    {"(a) gain on SC-Explorer's stack", "occ (eq:gain_occ)", "sc_explorer/occ", "active3d_tsdf/release"},
    {"(a) gain on SC-Explorer's stack", "conf (eq:gain_conf)", "sc_explorer/conf", "active3d_tsdf/release"},
    {"(b) oracle completions, sc gain", "ground truth in each prediction volume", "sc_explorer/oraclevolume",
     "active3d_tsdf/release"},
    {"(b) oracle completions, sc gain", "the release's oracle map from t = 0", "sc_explorer/oraclemap",
     "active3d_tsdf/release"},
    {"(c) prediction volume placement, oracle", "centred 2.4 m ahead (scx's)", "sc_explorer/oraclevolume",
     "active3d_tsdf/release"},
    {"(c) prediction volume placement, oracle", "centred 3.4 m ahead", "sc_explorer/oracleahead34",
     "active3d_tsdf/release"},
    {"(c) prediction volume placement, oracle", "from the returns' minimum corner (the release's)",
     "sc_explorer/oraclepointsmin", "active3d_tsdf/release"},
    {"(c) within SC-Explorer, oracle", "3.4 m ahead against 2.4 m ahead", "sc_explorer/oracleahead34",
     "sc_explorer/oraclevolume", "", ""},
    {"(c) within SC-Explorer, oracle", "the returns' minimum corner against 2.4 m ahead", "sc_explorer/oraclepointsmin",
     "sc_explorer/oraclevolume", "", ""},
    {"(e) paper-scale worlds", "24 x 16 m flats, 15-min budget", "sc_explorer/base", "active3d_tsdf/base"},
    {"(e) paper-scale worlds, against SCFusion", "24 x 16 m flats, 15-min budget", "sc_explorer/base",
     "active3d_scfusion/base"},
    {"(e) paper-scale worlds, against the Oracle", "24 x 16 m flats, 15-min budget", "sc_explorer/base", "oracle/base",
     "slower", ""},
    {"(f) domain shift", "offices, noisy depth, apartment-trained network", "sc_explorer/shift", "active3d_tsdf/shift"},
    {"(f) domain shift, against SCFusion", "offices, noisy depth, apartment-trained network", "sc_explorer/shift",
     "active3d_scfusion/shift"},
    {"(f) noise alone", "apartments (the training family), noisy depth", "sc_explorer/noisy", "active3d_tsdf/noisy"},
    {"(f) noise alone, against SCFusion", "apartments (the training family), noisy depth", "sc_explorer/noisy",
     "active3d_scfusion/noisy"},
    {"(f) noise, within a system", "SC-Explorer: noisy against noise-free depth", "sc_explorer/noisy",
     "sc_explorer/release", "", ""},
    {"(f) noise, within a system", "Active3D + TSDF: noisy against noise-free depth", "active3d_tsdf/noisy",
     "active3d_tsdf/release", "", ""},
};

std::string count(const PairedSpeedUp& p) { return std::to_string(p.faster) + " of " + std::to_string(p.pairs); }

// faster / slower / mixed: the sign of the mean speed-up, where most pairs agree with it.
std::string ordering(const PairedSpeedUp& p) {
  if (p.pairs == 0) return "-";
  if (p.speed_up.mean > 0 && 2 * p.faster > p.pairs) return "faster";
  if (p.speed_up.mean < 0 && 2 * p.faster < p.pairs) return "slower";
  return "mixed";
}

// What a run's planner chose until M reached 80 % (its motions.csv): exploring motions, the share of
// them aimed at a target of zero utility, and recoveries (turns in place and back-tracks).
struct Choices {
  double explore = 0, zero_utility = 0, recoveries = 0;
};

Choices choicesUntilM80(const RunResult& run) {
  const double until = timeTo(run, &MapMetrics::M, 0.8);
  const std::string path = scx::experiments::motionRecordsPath(run.dir);
  std::ifstream in(path);
  if (!in) throw scx::Error(path + ": missing");
  std::string line;
  std::getline(in, line);
  if (line.rfind("time_s,kind,", 0) != 0) throw scx::Error(path + ": expected the header time_s,kind,...");
  Choices c;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream row(line);
    for (std::string cell; std::getline(row, cell, ',');) cells.push_back(cell);
    if (cells.size() < 7) throw scx::Error(path + ": a row with fewer than 7 columns: " + line);
    if (std::stod(cells[0]) > until) break;
    if (cells[1] == "explore") {
      ++c.explore;
      c.zero_utility += std::stod(cells[6]) == 0.0;
    } else {
      ++c.recoveries;
    }
  }
  return c;
}

// Per group: how far and fast it flew until M = 80 % and what its planner chose on the way.
void howTheyFlew(const SweepResults& r, const std::vector<std::string>& groups, Notebook& nb) {
  std::vector<std::vector<std::string>> rows;
  for (const std::string& g : groups) {
    std::vector<double> path, speed, explore, zero, recoveries;
    size_t collided = 0;
    for (const RunResult* run : r.runsOf(g)) {
      collided += run->collided;
      const Choices c = choicesUntilM80(*run);
      explore.push_back(c.explore);
      zero.push_back(c.explore > 0 ? c.zero_utility / c.explore : 0.0);
      recoveries.push_back(c.recoveries);
      if (run->flight) {
        speed.push_back(run->flight->exploring_speed_mps);
        path.push_back(run->flight->exploring_speed_mps * timeTo(*run, &MapMetrics::M, 0.8));
      }
    }
    using scx::experiments::meanStd;
    rows.push_back({g, std::to_string(r.runsOf(g).size()), plusMinus(meanStd(path), 1, 0),
                    plusMinus(meanStd(speed), 1, 2), plusMinus(meanStd(explore), 1, 0),
                    plusMinus(meanStd(zero), 100, 0), plusMinus(meanStd(recoveries), 1, 1), std::to_string(collided)});
  }
  nb.table({"group", "runs", "path until T_M80 [m]", "speed until T_M80 [m/s]", "explore motions",
            "zero-utility targets [%]", "turns + back-tracks", "runs that collided"},
           rows);
}

}  // namespace

int main(int argc, char** argv) {
  return runNotebook(
      argc, argv, "conditions", "Under which conditions SC-Explorer explores faster",
      [](const SweepResults& r, Notebook& nb) {
        nb.paragraph(
            "Paired by (world, seed): speed-up T_baseline / T_SC-Explorer - 1 per pair, mean ± sample std "
            "over the pairs (positive: SC-Explorer faster; unreached targets count at the budget), and the "
            "pairs in which SC-Explorer reached the target first. Times are means over the runs [min], `*` "
            "where a run never reached the target.");
        nb.section("Each factor");
        std::vector<std::vector<std::string>> rows, verdicts;
        for (const Comparison& c : kComparisons) {
          if (r.runsOf(c.ours).empty() || r.runsOf(c.baseline).empty()) continue;
          const PairedSpeedUp up_c = pairedSpeedUp(r, c.baseline, c.ours, &MapMetrics::C, 0.8);
          const PairedSpeedUp up_m = pairedSpeedUp(r, c.baseline, c.ours, &MapMetrics::M, 0.8);
          rows.push_back(
              {c.factor, c.condition, c.ours + " vs " + c.baseline,
               minutesTo(r, c.ours, &MapMetrics::C, 0.8) + " / " + minutesTo(r, c.baseline, &MapMetrics::C, 0.8),
               minutesTo(r, c.ours, &MapMetrics::M, 0.8) + " / " + minutesTo(r, c.baseline, &MapMetrics::M, 0.8),
               plusMinus(up_c.speed_up, 100, 1), count(up_c), plusMinus(up_m.speed_up, 100, 1), count(up_m)});
          const bool holds =
              (c.paper_c.empty() || ordering(up_c) == c.paper_c) && (c.paper_m.empty() || ordering(up_m) == c.paper_m);
          const bool claimed = !c.paper_c.empty() || !c.paper_m.empty();
          verdicts.push_back({c.factor + ": " + c.condition, c.baseline, ordering(up_c), ordering(up_m),
                              claimed ? (holds ? "yes" : "no") : "(no claim)",
                              "T_M80 " + plusMinus(up_m.speed_up, 100, 1) + " % (" + count(up_m) +
                                  " pairs faster), T_C80 " + plusMinus(up_c.speed_up, 100, 1) + " % (" + count(up_c) +
                                  ")"});
        }
        nb.table({"factor", "condition", "group vs baseline", "T_C80 [min]", "T_M80 [min]", "T_C80 speed-up [%]",
                  "faster to C80", "T_M80 speed-up [%]", "faster to M80"},
                 rows);
        nb.section("How each group flew until M = 80 %");
        nb.paragraph(
            "Means ± std over a group's runs, until its M reached 80 % (the budget where it never did): the path "
            "flown, its mean speed, the exploring motions the planner chose (motions.csv), the share of them aimed at "
            "a target worth nothing (the NBV tree flying its best child at utility 0, as Active3D does), the "
            "recoveries, and the runs that collided (a mission ends at its first collision; its metrics stay "
            "frozen until the budget).");
        std::vector<std::string> groups;
        for (const std::string& g : r.groups)
          if (std::any_of(kComparisons.begin(), kComparisons.end(),
                          [&](const Comparison& c) { return c.ours == g || c.baseline == g; }))
            groups.push_back(g);
        howTheyFlew(r, groups, nb);
        nb.section("Where scx reproduces tab:full's ordering");
        nb.paragraph(
            "Each group against its baseline: faster or slower where the mean speed-up and most pairs agree, "
            "mixed otherwise. tab:full's ordering: SC-Explorer faster than Active3D + voxblox and than Active3D + "
            "SCFusion to C = 80 % and to M = 80 %, slower than the Oracle to C = 80 % (and within 3 % of it to "
            "M = 80 %, no claim). `reproduces`: scx's ordering is the paper's on every target it claims.");
        nb.table({"condition", "baseline", "to C = 80 %", "to M = 80 %", "reproduces", "evidence"}, verdicts);
      });
}
