// # Impact of the confidence threshold tau_c (Sec. VI-C, fig:confidence)
//
// Question: how does raising tau_c (eq:confidence: only completed voxels whose fused occupancy is
// at least that confident enter the map) trade coverage for quality? The paper: a higher threshold
// gives a higher R_o and slightly higher P_o, P_f is unaffected until high tau_c, and E and C drop
// as low-confidence information is discarded; the effect is stronger early (1 min) than later
// (10 min), when confidences have grown. Scored on the unobserved voxels of identical recorded input.
#include "notebook.h"

#include <algorithm>

using namespace scx::notebook;
using scx::experiments::MapMetrics;

int main(int argc, char** argv) {
  return runNotebook(argc, argv, "confidence_threshold", "Impact of the confidence threshold (Sec. VI-C)",
                     [](const SweepResults& r, Notebook& nb) {
    const std::vector<std::pair<std::string, MetricField>> metrics = {
        {"R_o", &MapMetrics::R_o}, {"P", &MapMetrics::P}, {"P_o", &MapMetrics::P_o},
        {"P_f", &MapMetrics::P_f}, {"E", &MapMetrics::E}, {"C", &MapMetrics::C}};
    for (const double wanted : {60.0, 600.0}) {
      std::vector<std::vector<std::string>> rows;
      double at = wanted;
      for (const char* tau : {"tau0", "tau10", "tau20", "tau30", "tau50", "tau70", "tau90"}) {
        const auto runs = r.runsOf(std::string("sc_explorer/") + tau);
        if (runs.empty()) continue;
        const auto curve = scx::experiments::meanCurve(runs, VoxelSet::Unobserved, &MapMetrics::C);
        at = std::min(wanted, curve.time.back());  // a short (smoke) sweep reads its last time
        std::vector<std::string> row = {tau};
        for (const auto& [name, field] : metrics) {
          std::vector<double> values;
          for (const auto* run : runs) values.push_back(scx::experiments::valueAt(*run, VoxelSet::Unobserved, field, at));
          row.push_back(fixed(100.0 * scx::experiments::meanStd(values).mean));
        }
        rows.push_back(row);
      }
      nb.section("Unobserved voxels at t = " + fixed(at / 60.0) + " min [%]");
      nb.table({"tau_c", "R_o", "P", "P_o", "P_f", "E", "C"}, rows);
    }
    nb.paragraph("Read down a column: the paper expects R_o and P_o to rise and E and C to fall with tau_c, "
                 "more steeply at 1 min than at 10 min.");
  });
}
