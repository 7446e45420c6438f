// # Complete SC-aware systems (Sec. VI-G, tab:full, fig:full)
//
// Question: how much faster does SC-Explorer (hierarchical map, tau_c = 0.1, optimistic planning,
// non-blocking rays, the SC gain eq:gain_sc) cover and measure a world than Active3D on a measured
// TSDF (voxblox) or on SCFusion's map, and how close does it come to the Oracle planner?
//
// The paper (Table VI) reports C = 80 % after 8.5 min for SC-Explorer and 14.6 min (not in every
// run) for Active3D + SCFusion, a 73 % speed-up by its T_baseline / T - 1; M = 80 % after 8.0 min
// against 10.8 for Active3D + voxblox (35 %) and 8.2 for the Oracle ("on par"). scx runs the same
// four systems on generated worlds no training data came from, 5 seeds each: the default 12 x 10 m
// apartments (full_systems.yaml, with the frontier planners and both NBV systems in continuous
// flight as extra rows) and the paper's scale (full_systems_paper_scale.yaml); the same notebook
// reads either sweep.
#include <cmath>
#include <string>
#include <tuple>
#include <vector>

#include "notebook.h"

#include "scx/experiments/group_stats.h"

using namespace scx;
using namespace scx::notebook;
using experiments::MapMetrics;

namespace {

const std::string kOurs = "sc_explorer/base", kTsdf = "active3d_tsdf/base", kScFusion = "active3d_scfusion/base",
                  kOracle = "oracle/base", kOursContinuous = "sc_explorer_continuous/base",
                  kTsdfContinuous = "active3d_tsdf_continuous/base";

std::string labelOf(const std::string& group) {
  if (group == kTsdf) return "Active3D + TSDF";
  if (group == kScFusion) return "Active3D + SCFusion";
  if (group == kOracle) return "the Oracle";
  if (group == kTsdfContinuous) return "Active3D + TSDF in continuous flight";
  return group;
}

// "+12 ± 30 % (9 of 15 pairs faster) against X" for each baseline, with its verdict.
Parts fasterThan(const SweepResults& r, const std::string& ours, const std::vector<std::string>& baselines,
                 MetricField field) {
  Parts parts;
  for (const auto& base : baselines) {
    const PairedSpeedUp up = pairedSpeedUp(r, base, ours, field, 0.8);
    parts.add(describe(up) + " against " + labelOf(base), {directionVerdict(up.speed_up, +1)});
  }
  return parts;
}

void claims(const SweepResults& r, Notebook& nb) {
  const std::string runs = std::to_string(r.runsOf(kOurs).size()) + " runs per system (worlds x seeds)";
  if (hasRuns(r, {kOurs, kTsdf, kScFusion})) {
    const Parts cover = fasterThan(r, kOurs, {kTsdf, kScFusion}, &MapMetrics::C);
    nb.claim({"covers_faster",
              "SC-Explorer reaches coverage C = 80 % sooner than Active3D + voxblox (TSDF) and Active3D + SCFusion, "
              "73 % sooner than Active3D (Sec. VI-G, tab:full, fig:full: T_C80 8.5 against 14.6* min)",
              "paired T_C80 speed-up of SC-Explorer " + cover.text(), cover.verdict(),
              "T_C80 per run (" + runs + "), T_baseline / T - 1 per world and seed; T_C80 " +
                  minutesTo(r, kOurs, &MapMetrics::C, 0.8) + " min against " +
                  minutesTo(r, kTsdf, &MapMetrics::C, 0.8) + " and " + minutesTo(r, kScFusion, &MapMetrics::C, 0.8) +
                  " min."});
    const Parts measure = fasterThan(r, kOurs, {kTsdf, kScFusion}, &MapMetrics::M);
    const FlightUntilM80 ours = flightUntilM80(r, kOurs), tsdf = flightUntilM80(r, kTsdf);
    nb.claim({"measures_faster",
              "SC-Explorer measures M = 80 % of the world 35 % sooner than Active3D + voxblox (TSDF) and 65 % sooner "
              "than Active3D + SCFusion (Sec. VI-G, tab:full: T_M80 8.0 against 10.8 and 13.2* min)",
              "paired T_M80 speed-up of SC-Explorer " + measure.text(), measure.verdict(),
              "T_M80 " + minutesTo(r, kOurs, &MapMetrics::M, 0.8) + " min against " +
                  minutesTo(r, kTsdf, &MapMetrics::M, 0.8) + " (TSDF) and " +
                  minutesTo(r, kScFusion, &MapMetrics::M, 0.8) + " min (SCFusion). Until M = 80 % SC-Explorer flies " +
                  ours.text() + ", Active3D + TSDF " + tsdf.text() + ", Active3D + SCFusion " +
                  flightUntilM80(r, kScFusion).text() + ": against Active3D + TSDF " + pathOrSpeed(ours, tsdf) +
                  ". Which component makes the path is separated by the gain study (information_gains: the gain alone "
                  "varied) and the ablation (SC-Explorer without its gain)."});
    const PairedSpeedUp scf = pairedSpeedUp(r, kTsdf, kScFusion, &MapMetrics::M, 0.8);
    nb.claim({"scfusion_slower",
              "Adding SCFusion's completions to Active3D's map slows its exploration slightly (Sec. VI-G, tab:full: "
              "T_M80 13.2* against 10.8 min for voxblox)",
              "paired T_M80 speed-up of Active3D + SCFusion over Active3D + TSDF " + describe(scf),
              directionVerdict(scf.speed_up, -1),
              "T_M80 " + minutesTo(r, kScFusion, &MapMetrics::M, 0.8) + " against " +
                  minutesTo(r, kTsdf, &MapMetrics::M, 0.8) +
                  " min. The shipped network was trained on worlds of the same generator, so the occupied completions "
                  "SCFusion adds are mostly right here (`scx eval-sc`, learning/models/scx_sc_net.eval_test.json); the "
                  "paper's NYU-trained network in a simulator made wrong ones, which block views."});
  }
  if (hasRuns(r, {kOurs, kOracle})) {
    const PairedSpeedUp up = pairedSpeedUp(r, kOracle, kOurs, &MapMetrics::M, 0.8);
    nb.claim({"on_par_with_oracle",
              "SC-Explorer's time to measure M = 80 % is on par with the Oracle's, which plans on the ground truth "
              "(Sec. VI-G, tab:full: T_M80 8.0 against 8.2 min)",
              "paired T_M80 speed-up of SC-Explorer over the Oracle " + describe(up), parityVerdict(up.speed_up),
              "T_M80 " + minutesTo(r, kOurs, &MapMetrics::M, 0.8) + " against " +
                  minutesTo(r, kOracle, &MapMetrics::M, 0.8) + " min (Oracle)."});
  }
  if (hasRuns(r, {kOursContinuous, kTsdfContinuous})) {
    const Parts cover = fasterThan(r, kOursContinuous, {kTsdfContinuous}, &MapMetrics::C);
    const Parts measure = fasterThan(r, kOursContinuous, {kTsdfContinuous}, &MapMetrics::M);
    nb.claim({"faster_in_continuous_flight",
              "The first two claims (SC-Explorer covers and measures sooner than Active3D + TSDF, Sec. VI-G, tab:full) "
              "with both systems flying continuously (scx's extra rows: Ceres-refined 5-segment trajectories, "
              "replanning ahead)",
              "T_C80 " + cover.text() + "; T_M80 " + measure.text(), allOf({cover.verdict(), measure.verdict()}),
              "T_C80 " + minutesTo(r, kOursContinuous, &MapMetrics::C, 0.8) + " against " +
                  minutesTo(r, kTsdfContinuous, &MapMetrics::C, 0.8) + " min, T_M80 " +
                  minutesTo(r, kOursContinuous, &MapMetrics::M, 0.8) + " against " +
                  minutesTo(r, kTsdfContinuous, &MapMetrics::M, 0.8) + " min."});
  }
}

}  // namespace

int main(int argc, char** argv) {
  return runNotebook(
      argc, argv, "full_systems", "Complete SC-aware mapping and planning systems (Sec. VI-G)",
      [](const SweepResults& r, Notebook& nb) {
        claims(r, nb);
        nb.section("scx against the paper's Table VI");
        compareWithPaper(
            nb, r,
            {timeToColumn("T_C80 [min]", &MapMetrics::C, 0.8), timeToColumn("T_C50 [min]", &MapMetrics::C, 0.5),
             timeToColumn("T_M80 [min]", &MapMetrics::M, 0.8), timeToColumn("T_M50 [min]", &MapMetrics::M, 0.5),
             expectedColumn("E_C [%]", &MapMetrics::C), expectedColumn("E_M [%]", &MapMetrics::M)},
            {{"SC-Explorer", kOurs, {"8.5", "3.4", "8.0", "5.1", "67.5", "66.4"}},
             {"Active3D + TSDF", kTsdf, {"-*", "8.2", "10.8", "7.6", "50.3", "56.4"}},
             {"Active3D + SCFusion", kScFusion, {"14.6*", "8.4*", "13.2*", "8.2*", "51.6", "53.2"}},
             {"Oracle", kOracle, {"4.7", "1.2", "8.2", "3.6", "79.4", "69.1"}},
             {"SC-Explorer, continuous flight (scx)", kOursContinuous, {}},
             {"Active3D + TSDF, continuous flight (scx)", kTsdfContinuous, {}},
             {"Frontier + TSDF (scx)", "frontier_tsdf/base", {}},
             {"Frontier + SC map (scx)", "frontier_sc/base", {}}});
        nb.paragraph(
            "`*`: not every run reached the target; such runs count at the budget, so the mean is a lower bound. "
            "n/a: not in the paper. E_C and E_M average over budgets up to this sweep's, not the paper's 15 min.");
        if (hasRuns(r, {kOurs}))
          nb.paragraph(
              "**Scale.** SC-Explorer reaches C = 80 % after " + minutesTo(r, kOurs, &MapMetrics::C, 0.8) +
              " min here (paper: 8.5 min on its three combined scenes, Sec. V-B, fig:simulation); the evaluation grid "
              "of 10 s is the time resolution of every figure.");
      });
}
