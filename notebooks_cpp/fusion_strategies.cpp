// # Incremental fusion of scene completions (Sec. VI-B, fig:fusion_quality, fig:fusion_coverage)
//
// Question: does fusing the network's completions with the paper's occupancy fusion
// (eq:fusion_occupancy, which treats a prediction as a detected object) make the occupied recall R_o
// of the completed-but-unobserved voxels rise over time, while probabilistic fusion, counting and
// overwriting ("none") let it fall? The paper explains the fall: free space predicted where the
// network missed an object is fused with high confidence. SCFusion fuses occupied predictions only,
// so its R_o is 100 % by construction.
//
// Setup (experiments/sweeps/fusion_strategies.yaml): the SC-unaware planner is flown and recorded
// once per world and seed; every strategy fuses exactly those frames and completions. Scored on
// the voxels the sensor has not observed, as the paper does.
#include "notebook.h"

#include <algorithm>
#include <cmath>
#include <map>

using namespace scx::notebook;
using scx::experiments::MapMetrics;
using scx::experiments::RunResult;

namespace {

const std::vector<std::string> kStrategies = {"occupancy", "probabilistic", "counting", "scfusion", "none"};
const std::vector<std::string> kOthers = {"probabilistic", "counting", "none"};  // SCFusion: R_o 100 % by construction

std::string group(const std::string& strategy) { return "sc_explorer/" + strategy; }

// Least-squares slope of a run's unobserved R_o from the early point to its end [per minute].
double recallSlope(const RunResult& run) {
  double n = 0, st = 0, sv = 0, stt = 0, stv = 0;
  for (const auto& s : run.metrics) {
    if (s.time < earlyTime(run) - 1e-9 || !std::isfinite(s.unobserved.R_o)) continue;
    const double m = s.time / 60.0;
    n += 1, st += m, sv += s.unobserved.R_o, stt += m * m, stv += m * s.unobserved.R_o;
  }
  const double d = n * stt - st * st;
  return n < 2 || d == 0 ? NAN : (n * stv - st * sv) / d;
}

scx::experiments::MeanStd slopes(const SweepResults& r, const std::string& strategy) {
  std::vector<double> v;
  for (const auto* run : r.runsOf(group(strategy))) v.push_back(recallSlope(*run));
  return scx::experiments::meanStd(v);
}

void claims(const SweepResults& r, Notebook& nb) {
  std::vector<std::string> groups;
  for (const auto& s : kStrategies) groups.push_back(group(s));
  if (!hasRuns(r, groups)) return;
  const size_t runs = r.runsOf(group("occupancy")).size();
  const auto occupancy = slopes(r, "occupancy");
  Parts recall(", ");
  recall.add("R_o slope of occupancy fusion " + plusMinus(occupancy, 100, 2) + " %/min",
             {directionVerdict(occupancy, +1)});
  for (const auto& s : kOthers) {
    const auto other = slopes(r, s);
    recall.add(s + " " + plusMinus(other, 100, 2), {directionVerdict(other, -1)});
  }
  nb.claim({"occupancy_recall_rises",
            "Occupancy fusion is the only strategy whose occupied recall R_o of the unobserved voxels rises over the "
            "mission; probabilistic fusion, counting and no fusion fall (Sec. VI-B, fig:fusion_quality)",
            recall.text() + " %/min (mean ± std over runs)", recall.verdict(),
            "Least-squares slope of each run's R_o on the voxels the sensor has not observed, from 1 min to the end, "
            "over " +
                std::to_string(runs) +
                " recordings per strategy (identical frames and completions); SCFusion's "
                "R_o is 100 % by construction and is left out."});

  auto meanP = [](const RunResult& run) { return expectedOf(run, VoxelSet::Unobserved, &MapMetrics::P); };
  Parts precision(", ");
  for (const auto& s : kOthers) {
    const auto d = pairedDifference(r, group(s), group("occupancy"), meanP);
    precision.add(plusMinus(d, 100, 1) + " points over " + s, {directionVerdict(d, +1)});
  }
  nb.claim({"occupancy_precision_highest",
            "Occupancy fusion keeps a higher overall precision P of the unobserved voxels than probabilistic fusion, "
            "counting and no fusion (Sec. VI-B, fig:fusion_quality)",
            "time-averaged P of occupancy fusion " + precision.text(), precision.verdict(),
            "P averaged over the mission (eq:metric_expected on the unobserved voxels), paired by recording."});

  auto earlyC = [](const RunResult& run) {
    return scx::experiments::valueAt(run, VoxelSet::Unobserved, &MapMetrics::C, earlyTime(run));
  };
  auto lastC = [](const RunResult& run) { return finalOf(run, VoxelSet::Unobserved, &MapMetrics::C); };
  const auto early = pairedDifference(r, group("scfusion"), group("occupancy"), earlyC);
  const auto late = pairedDifference(r, group("scfusion"), group("occupancy"), lastC);
  nb.claim({"occupancy_covers_earlier",
            "Occupancy fusion adds more true information early than SCFusion (free-space completions too), and both "
            "converge to a similar coverage C (Sec. VI-B, fig:fusion_coverage)",
            "C of the unobserved voxels, occupancy minus SCFusion: " + plusMinus(early, 100, 1) + " points at 1 min, " +
                plusMinus(late, 100, 1) + " points at the end",
            allOf({directionVerdict(early, +1), parityVerdict(late)}),
            "Coverage of the voxels the sensor has not observed, paired by recording; \"similar\" read as on par."});
}

}  // namespace

int main(int argc, char** argv) {
  return runNotebook(
      argc, argv, "fusion_strategies", "Incremental fusion of scene completions (Sec. VI-B)",
      [](const SweepResults& r, Notebook& nb) {
        claims(r, nb);
        nb.section("Occupied recall R_o of the unobserved voxels over time (mean curve)");
        std::vector<std::vector<std::string>> rows;
        for (const auto& strategy : kStrategies) {
          const auto runs = r.runsOf(group(strategy));
          if (runs.empty()) continue;
          const auto curve = scx::experiments::meanCurve(runs, VoxelSet::Unobserved, &MapMetrics::R_o);
          const double early = earlyTime(*runs.front());
          const auto first =
              std::find_if(curve.time.begin(), curve.time.end(), [&](double t) { return t >= early - 1e-9; });
          if (first == curve.time.end()) continue;
          const size_t i = static_cast<size_t>(first - curve.time.begin());
          rows.push_back({strategy, fixed(100.0 * curve.mean[i]) + " % at " + fixed(curve.time[i] / 60.0) + " min",
                          fixed(100.0 * curve.mean.back()) + " % at " + fixed(curve.time.back() / 60.0) + " min",
                          plusMinus(slopes(r, strategy), 100, 2) + " %/min"});
        }
        nb.table({"strategy", "R_o early", "R_o final", "slope per run (mean ± std)"}, rows);
      });
}
