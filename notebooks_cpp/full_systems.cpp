// # Complete SC-aware systems (Sec. VI-G, tab:full, fig:full)
//
// Question: how much faster does SC-Explorer (hierarchical map, tau_c = 0.1, optimistic planning,
// non-blocking rays, the SC gain eq:gain_sc) cover and measure a world than Active3D on a measured
// TSDF (voxblox) or on SCFusion's map, and how close does it come to the Oracle planner?
//
// The paper (Table VI) reports C = 80 % after 8.5 min for SC-Explorer and 14.6 min (not in every
// run) for Active3D + SCFusion, a 73 % speed-up by its T_baseline / T - 1; M = 80 % after 8.0 min
// against 10.8 for Active3D + voxblox (35 %) and 8.2 for the Oracle ("on par"). scx runs the same
// four systems on generated worlds no training data came from, 5 seeds each.
#include <string>
#include <tuple>
#include <vector>

#include "notebook.h"

#include "scx/experiments/group_stats.h"

using namespace scx;
using namespace scx::notebook;
using experiments::MapMetrics;

namespace {

const std::string kOurs = "sc_explorer/base", kTsdf = "active3d_tsdf/base", kScFusion = "active3d_scfusion/base";

// The group's mean of a metric over all voxels at `time` [s], in percent.
std::string percentAt(const SweepResults& r, const std::string& group, MetricField field, double time) {
  double sum = 0.0;
  for (const auto* run : r.runsOf(group)) sum += experiments::valueAt(*run, experiments::VoxelSet::All, field, time);
  return fixed(100.0 * sum / static_cast<double>(r.runsOf(group).size()), 1) + " %";
}

std::string finalPercent(const SweepResults& r, const std::string& group, MetricField field) {
  return fixed(100.0 * experiments::finalValue(r.runsOf(group), experiments::VoxelSet::All, field).mean, 1) + " %";
}

// Where scx's answer differs from the paper's, and why: the figures are computed from the runs; the
// reasons are what the runs show, and the tests that would decide what they do not.
void explainDifferences(const SweepResults& r, Notebook& nb) {
  if (r.runsOf(kOurs).empty() || r.runsOf(kTsdf).empty() || r.runsOf(kScFusion).empty()) return;
  // The figures below read the curves at up to 3 minutes (the smoke version's runs are shorter).
  const auto& first = r.runsOf(kOurs).front()->metrics;
  for (const auto& run : r.runs)
    if (run.metrics.size() < 2 || run.metrics.back().time < 180.0) return;
  const double grid = first[1].time - first[0].time;
  const double t_ours = meanMinutesTo(r, kOurs, &MapMetrics::C, 0.8);
  nb.section("Where scx differs from the paper, and why");
  nb.paragraph(
      "**Scale.** The generated apartments (12 x 10 m, 4 to 6 rooms: `sim::GeneratorOptions`) are much smaller "
      "than the paper's environment (three scenes combined: its simulation environment, Sec. V-B, figure fig:simulation). SC-Explorer reaches C = 80 % after " +
      fixed(t_ours, 1) + " min here against 8.5 min there, and after 3 of the 15 minutes SC-Explorer has explored E = " +
      percentAt(r, kOurs, &MapMetrics::E, 180.0) + " of the world, Active3D + TSDF " +
      percentAt(r, kTsdf, &MapMetrics::E, 180.0) + ". All times are therefore short (and E_C, E_M high), and the evaluation "
      "grid (" + fixed(grid, 0) + " s, the scenarios' `mission.eval_period`) is " + fixed(100.0 * grid / 60.0 / t_ours, 0) +
      " % of SC-Explorer's T_C80: differences under one grid step are not resolved.");
  const double vs_tsdf = experiments::speedUp(meanMinutesTo(r, kTsdf, &MapMetrics::C, 0.8), t_ours);
  const double vs_tsdf_m = experiments::speedUp(meanMinutesTo(r, kTsdf, &MapMetrics::M, 0.8),
                                                meanMinutesTo(r, kOurs, &MapMetrics::M, 0.8));
  nb.paragraph(
      std::string("**SC-Explorer against Active3D + TSDF.** ") +
      (vs_tsdf >= 0.0 ? "SC-Explorer is faster here as in the paper" : "Unlike in the paper, SC-Explorer is slower here") +
      ": speed-up " + fixed(100.0 * vs_tsdf, 0) + " % to C = 80 % and " + fixed(100.0 * vs_tsdf_m, 0) +
      " % to M = 80 % (paper: Active3D + voxblox did not reach C = 80 % in every run; +35 % to M = 80 %). The "
      "measured volume M after 30 and 60 s is " + percentAt(r, kOurs, &MapMetrics::M, 30.0) + " and " +
      percentAt(r, kOurs, &MapMetrics::M, 60.0) + " for SC-Explorer against " + percentAt(r, kTsdf, &MapMetrics::M, 30.0) +
      " and " + percentAt(r, kTsdf, &MapMetrics::M, 60.0) +
      " for Active3D + TSDF, so the difference lies in where the planners fly, not in how the maps are scored. "
      "Scale alone does not explain it: in the scale check on 20 x 15 m worlds (`experiments/results/"
      "full_systems_large/`: 2 worlds x 2 seeds, evaluated every 10 s, run at a later commit) SC-Explorer is "
      "still slower, T_C80 5.9 against 5.0 min (-15 %), in 3 of the 4 paired runs. What is left to test is the "
      "map and the gain, which `experiments/sweeps/planning_on_maps.yaml` and `information_gains.yaml` separate.");
  nb.paragraph(
      "**Final coverage.** C levels off at " + finalPercent(r, kOurs, &MapMetrics::C) + " (SC-Explorer) and " +
      finalPercent(r, kTsdf, &MapMetrics::C) + " (Active3D + TSDF) but at " + finalPercent(r, kScFusion, &MapMetrics::C) +
      " on SCFusion's map. The TSDF maps classify an observed voxel with a distance below one voxel as occupied "
      "(as the paper's release does), so free voxels up to a voxel in front of every surface count as occupied: "
      "final P_o " + finalPercent(r, kTsdf, &MapMetrics::P_o) + " and R_f " + finalPercent(r, kTsdf, &MapMetrics::R_f) +
      " on Active3D + TSDF against P_o " + finalPercent(r, kScFusion, &MapMetrics::P_o) + " on SCFusion's occupancy octree. That explains a part of the lead in C of Active3D + SCFusion, "
      "here the fastest system after the Oracle where the paper found it the slowest; it also measures faster (M = " +
      percentAt(r, kScFusion, &MapMetrics::M, 30.0) + " after 30 s, T_M80 " + minutesTo(r, kScFusion, &MapMetrics::M, 0.8) +
      " min against " + minutesTo(r, kTsdf, &MapMetrics::M, 0.8) + " for Active3D + TSDF).");
  nb.paragraph(
      "**No domain shift.** The shipped network was trained on worlds of the same generator (world seeds from 1000 "
      "on), so on these worlds its completions are as good as on its test split (`scx eval-sc`: IoU 0.741 in the "
      "camera's room); the paper's network was trained on NYU and deployed in a simulator, and its wrong "
      "predictions are what slowed SCFusion (they block views) and what SC-Explorer's confidence threshold and "
      "optimistic planning guard against. Here the predictions SCFusion takes as occupied are mostly right, and the "
      "guards cost SC-Explorer time without saving it any: a hypothesis. The imported office "
      "world with sensor noise (`experiments/worlds/office_mesh`, a world of the other sweeps) is the domain-shift "
      "case; this study did not run it.");
}

}  // namespace

int main(int argc, char** argv) {
  return runNotebook(argc, argv, "full_systems", "Complete SC-aware mapping and planning systems (Sec. VI-G)",
                     [](const SweepResults& r, Notebook& nb) {
    nb.section("scx against the paper's Table VI");
    compareWithPaper(nb, r,
                     {timeToColumn("T_C80 [min]", &MapMetrics::C, 0.8), timeToColumn("T_C50 [min]", &MapMetrics::C, 0.5),
                      timeToColumn("T_M80 [min]", &MapMetrics::M, 0.8), timeToColumn("T_M50 [min]", &MapMetrics::M, 0.5),
                      expectedColumn("E_C [%]", &MapMetrics::C), expectedColumn("E_M [%]", &MapMetrics::M)},
                     {{"SC-Explorer", "sc_explorer/base", {"8.5", "3.4", "8.0", "5.1", "67.5", "66.4"}},
                      {"Active3D + TSDF", "active3d_tsdf/base", {"-*", "8.2", "10.8", "7.6", "50.3", "56.4"}},
                      {"Active3D + SCFusion", "active3d_scfusion/base", {"14.6*", "8.4*", "13.2*", "8.2*", "51.6", "53.2"}},
                      {"Oracle", "oracle/base", {"4.7", "1.2", "8.2", "3.6", "79.4", "69.1"}}});
    nb.paragraph("`*`: not every run reached the target; such runs count at the budget, so the mean is a lower bound.");

    // The paper's headline numbers are speed-ups of SC-Explorer: T_baseline / T_SC-Explorer - 1.
    nb.section("Speed-ups of SC-Explorer (T_baseline / T_SC-Explorer - 1)");
    std::vector<std::vector<std::string>> rows;
    for (const auto& [label, group, paper_c80, paper_m80] :
         std::vector<std::tuple<std::string, std::string, std::string, std::string>>{
             {"Active3D + TSDF", "active3d_tsdf/base", "- (not reached in every run)", "35 %"},
             {"Active3D + SCFusion", "active3d_scfusion/base", "72 % (text: 73 %)", "65 %"},
             {"Oracle", "oracle/base", "-45 %", "3 % (on par)"}}) {
      if (r.runsOf(group).empty() || r.runsOf("sc_explorer/base").empty()) continue;
      auto speedUp = [&](MetricField f) {
        const double s = experiments::speedUp(meanMinutesTo(r, group, f, 0.8), meanMinutesTo(r, "sc_explorer/base", f, 0.8));
        return fixed(100.0 * s, 0) + " %";
      };
      rows.push_back({label, speedUp(&MapMetrics::C), paper_c80, speedUp(&MapMetrics::M), paper_m80});
    }
    nb.table({"against", "C = 80 % (scx)", "C = 80 % (paper)", "M = 80 % (scx)", "M = 80 % (paper)"}, rows);
    explainDifferences(r, nb);
  });
}
