// # Impact of the confidence threshold tau_c (Sec. VI-C, fig:confidence)
//
// Question: how does raising tau_c (eq:confidence: only completed voxels whose fused occupancy is
// at least that confident enter the map) trade coverage for quality? The paper: a higher threshold
// gives a higher R_o and slightly higher P_o, P_f is unaffected until high tau_c, and E and C drop
// as low-confidence information is discarded; the effect is stronger early (1 min) than later
// (10 min), when confidences have grown. Scored on the unobserved voxels of identical recorded
// input. The paper's later point is 10 min of a 15-min mission; here it is the end of the mission,
// after the worlds are explored.
#include "notebook.h"

#include <algorithm>

using namespace scx::notebook;
using scx::experiments::MapMetrics;
using scx::experiments::RunResult;

namespace {

const std::vector<std::pair<std::string, double>> kTaus = {
    {"tau0", 0.0}, {"tau10", 0.1}, {"tau20", 0.2}, {"tau30", 0.3}, {"tau50", 0.5}, {"tau70", 0.7}, {"tau90", 0.9}};
// The claims compare the unthresholded map with a moderate threshold, where voxels are left to score.
const std::string kLow = "sc_explorer/tau0", kHigh = "sc_explorer/tau50";

std::function<double(const RunResult&)> at(MetricField field, bool late) {
  return [=](const RunResult& run) {
    return scx::experiments::valueAt(run, VoxelSet::Unobserved, field, late ? run.budget_s : earlyTime(run));
  };
}

void claims(const SweepResults& r, Notebook& nb) {
  if (!hasRuns(r, {kLow, kHigh})) return;
  Parts trade;
  for (const bool late : {false, true}) {
    const auto recall = pairedDifference(r, kLow, kHigh, at(&MapMetrics::R_o, late));
    const auto coverage = pairedDifference(r, kLow, kHigh, at(&MapMetrics::C, late));
    trade.add(std::string(late ? "at the end " : "at 1 min ") + "R_o " + plusMinus(recall, 100, 1) + " and C " +
                  plusMinus(coverage, 100, 1) + " points",
              {directionVerdict(recall, +1), directionVerdict(coverage, -1)});
  }
  nb.claim({"threshold_trades_coverage_for_recall",
            "A higher confidence threshold tau_c raises the occupied recall R_o and lowers the coverage C of the "
            "unobserved voxels, early (1 min) and later in the mission (Sec. VI-C, fig:confidence)",
            "tau_c = 0.5 against 0: " + trade.text(), trade.verdict(),
            "Paired by recording (identical frames and completions, occupancy fusion), on the voxels the sensor has "
            "not observed; " +
                std::to_string(r.runsOf(kLow).size()) + " recordings."});
  // The share of C the threshold discards, early minus late: the paper finds it smaller later.
  const auto drop = scx::experiments::meanStd(perPair(r, kLow, kHigh, [](const RunResult& low, const RunResult& high) {
    auto share = [&](bool late) { return 1.0 - at(&MapMetrics::C, late)(high) / at(&MapMetrics::C, late)(low); };
    return share(false) - share(true);
  }));
  nb.claim({"threshold_matters_less_later",
            "Later in the mission the threshold discards less of the coverage than early, as the fused confidences "
            "have grown (Sec. VI-C, fig:confidence)",
            "share of C that tau_c = 0.5 discards, early minus at the end: " + plusMinus(drop, 100, 1) + " points",
            directionVerdict(drop, +1),
            "Per recording, 1 - C(tau_c = 0.5) / C(tau_c = 0) of the unobserved voxels at 1 min minus the same at the "
            "end."});
}

}  // namespace

int main(int argc, char** argv) {
  return runNotebook(argc, argv, "confidence_threshold", "Impact of the confidence threshold (Sec. VI-C)",
                     [](const SweepResults& r, Notebook& nb) {
                       claims(r, nb);
                       const std::vector<std::pair<std::string, MetricField>> metrics = {
                           {"R_o", &MapMetrics::R_o}, {"P", &MapMetrics::P}, {"P_o", &MapMetrics::P_o},
                           {"P_f", &MapMetrics::P_f}, {"E", &MapMetrics::E}, {"C", &MapMetrics::C}};
                       for (const bool late : {false, true}) {
                         std::vector<std::vector<std::string>> rows;
                         for (const auto& [tau, value] : kTaus) {
                           const auto runs = r.runsOf("sc_explorer/" + tau);
                           if (runs.empty()) continue;
                           std::vector<std::string> row = {fixed(value, 1)};
                           for (const auto& [name, field] : metrics) {
                             std::vector<double> values;
                             for (const auto* run : runs) values.push_back(at(field, late)(*run));
                             row.push_back(fixed(100.0 * scx::experiments::meanStd(values).mean));
                           }
                           rows.push_back(row);
                         }
                         nb.section(std::string("Unobserved voxels ") +
                                    (late ? "at the end of the mission" : "early (1 min)") + " [%]");
                         nb.table({"tau_c", "R_o", "P", "P_o", "P_f", "E", "C"}, rows);
                       }
                     });
}
