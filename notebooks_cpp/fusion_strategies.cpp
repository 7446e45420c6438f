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

namespace {

// Least-squares slope of the finite points [per minute].
double slopePerMinute(const std::vector<double>& t, const std::vector<double>& v) {
  double n = 0, st = 0, sv = 0, stt = 0, stv = 0;
  for (size_t i = 0; i < t.size(); ++i) {
    if (!std::isfinite(v[i])) continue;
    const double m = t[i] / 60.0;
    n += 1, st += m, sv += v[i], stt += m * m, stv += m * v[i];
  }
  const double d = n * stt - st * st;
  return n < 2 || d == 0 ? NAN : (n * stv - st * sv) / d;
}

}  // namespace

int main(int argc, char** argv) {
  return runNotebook(argc, argv, "fusion_strategies", "Incremental fusion of scene completions (Sec. VI-B)",
                     [](const SweepResults& r, Notebook& nb) {
    // R_o from the first evaluation at or after one minute (the paper's early point; half the
    // budget for shorter runs) to the end.
    nb.section("Occupied recall R_o of the unobserved voxels over time");
    std::vector<std::vector<std::string>> rows;
    std::map<std::string, double> slope;
    for (const char* strategy : {"occupancy", "probabilistic", "counting", "scfusion", "none"}) {
      const auto runs = r.runsOf(std::string("sc_explorer/") + strategy);
      if (runs.empty()) continue;
      const auto curve = scx::experiments::meanCurve(runs, VoxelSet::Unobserved, &MapMetrics::R_o);
      const double early = std::min(60.0, curve.time.back() / 2.0);
      std::vector<double> t, v;
      for (size_t i = 0; i < curve.time.size(); ++i)
        if (curve.time[i] >= early - 1e-9) t.push_back(curve.time[i]), v.push_back(curve.mean[i]);
      if (t.empty()) continue;
      slope[strategy] = slopePerMinute(t, v);
      const double change = v.back() - v.front();
      const char* trend = std::abs(change) < 0.01 ? "flat" : change > 0 ? "rises" : "falls";
      rows.push_back({strategy, fixed(100.0 * v.front()) + " % at " + fixed(t.front() / 60.0) + " min",
                      fixed(100.0 * v.back()) + " % at " + fixed(t.back() / 60.0) + " min",
                      fixed(100.0 * slope[strategy], 2) + " %/min", trend});
    }
    nb.table({"strategy", "R_o early", "R_o final", "least-squares slope", "trend"}, rows);
    // The paper's claim as a yes/no: occupancy rises while probabilistic, counting and none fall.
    auto has = [&](const char* s) { return slope.count(s) && std::isfinite(slope[s]); };
    if (has("occupancy") && has("probabilistic") && has("counting") && has("none")) {
      const bool holds = slope["occupancy"] > 0 && slope["probabilistic"] < 0 && slope["counting"] < 0 && slope["none"] < 0;
      nb.paragraph(std::string("**The paper's finding ") + (holds ? "holds" : "does not hold") +
                   " here**: occupancy fusion's R_o slope is " + fixed(100.0 * slope["occupancy"], 2) +
                   " %/min; probabilistic " + fixed(100.0 * slope["probabilistic"], 2) + ", counting " +
                   fixed(100.0 * slope["counting"], 2) + ", none " + fixed(100.0 * slope["none"], 2) +
                   " %/min. SCFusion's R_o is 100 % by construction wherever it has occupied voxels.");
    } else {
      nb.paragraph("Not every strategy has runs: the paper's finding cannot be checked on this sweep.");
    }
  });
}
