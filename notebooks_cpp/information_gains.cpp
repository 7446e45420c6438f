// # Information gains with the network and with the oracle (Sec. VI-F, tab:ig, fig:ig)
//
// Question: which gain measures the world fastest on the hierarchical map, and how much of a gain's
// potential (its performance with perfect completions, the oracle) does the imperfect network
// realise? The paper: the SC-only gains beat the exploration gain, and SC-Gain, Occupied and
// Confidence realise over half of their improvement potential over Exploration with the network.
// The share realised is (T_exp - T_network) / (T_exp - T_oracle) on T_M80. scx has two oracles:
// `oracle`, the ground truth inside each prediction volume (the network's place), and `oraclemap`,
// the release's oracle map (the whole ground truth of observable space from t = 0).
#include <string>
#include <tuple>
#include <vector>

#include "notebook.h"

using namespace scx::notebook;
using scx::experiments::MapMetrics;
using scx::experiments::RunResult;

namespace {

struct Gain {
  std::string label, name;
  std::vector<std::string> paper_network, paper_oracle;  // T_M80, T_M50, E_M
};
const std::vector<Gain> kGains = {{"SC-Gain", "sc", {"9.0", "6.0", "63.8"}, {"7.6", "4.8", "67.2"}},
                                  {"Hybrid", "hybrid", {"10.3", "6.9", "60.5"}, {"10.1", "6.4", "60.3"}},
                                  {"Occupied", "occ", {"11.1", "5.4", "62.3"}, {"8.2", "5.2", "65.0"}},
                                  {"Confidence", "conf", {"9.2", "5.9", "63.2"}, {"7.6", "4.8", "67.2"}},
                                  {"Exp. Gain", "exp", {"10.8", "6.9", "59.0"}, {"10.8", "6.9", "59.0"}}};
const std::vector<std::string> kScOnly = {"sc", "occ", "conf"};
const std::vector<std::pair<std::string, std::string>> kOracles = {{"oracle", "oracle volumes"},
                                                                   {"oraclemap", "oracle map"}};

std::string group(const std::string& gain, const std::string& source) { return "sc_explorer/" + gain + "-" + source; }

// (T_exp - T_network) / (T_exp - T_oracle) of the group means, T_M80 [min].
double shareRealised(const SweepResults& r, const std::string& gain, const std::string& oracle) {
  const double t_exp = meanMinutesTo(r, group("exp", "network"), &MapMetrics::M, 0.8);
  return (t_exp - meanMinutesTo(r, group(gain, "network"), &MapMetrics::M, 0.8)) /
         (t_exp - meanMinutesTo(r, group(gain, oracle), &MapMetrics::M, 0.8));
}

void claims(const SweepResults& r, Notebook& nb) {
  std::vector<std::string> groups;
  for (const auto& g : kGains)
    for (const char* source : {"network", "oracle", "oraclemap"}) groups.push_back(group(g.name, source));
  if (!hasRuns(r, groups)) return;
  const std::string how = "T_M80 per run, T_baseline / T - 1 per world and seed (" +
                          std::to_string(r.runsOf(group("sc", "network")).size()) + " pairs).";
  // (1) With the network: the SC-only gains beat the exploration gain, Hybrid in between.
  Parts beat;
  const FlightUntilM80 exp_flight = flightUntilM80(r, group("exp", "network"));
  std::string flights = "Until M = 80 % the exploration gain flies " + exp_flight.text();
  for (const auto& gain : kScOnly) {
    const PairedSpeedUp up = pairedSpeedUp(r, group("exp", "network"), group(gain, "network"), &MapMetrics::M, 0.8);
    beat.add(gain + " " + describe(up), {directionVerdict(up.speed_up, +1)});
    const FlightUntilM80 flight = flightUntilM80(r, group(gain, "network"));
    flights += "; " + gain + " " + flight.text() + ", " + pathOrSpeed(flight, exp_flight);
  }
  const PairedSpeedUp hybrid =
      pairedSpeedUp(r, group("exp", "network"), group("hybrid", "network"), &MapMetrics::M, 0.8);
  const PairedSpeedUp sc_over_hybrid =
      pairedSpeedUp(r, group("hybrid", "network"), group("sc", "network"), &MapMetrics::M, 0.8);
  beat.add("", {directionVerdict(hybrid.speed_up, +1), directionVerdict(sc_over_hybrid.speed_up, +1)});
  nb.claim({"sc_gains_beat_exploration_gain",
            "With the network's completions the SC-only gains (SC-Gain, Occupied, Confidence) measure M = 80 % sooner "
            "than the exploration gain, Hybrid in between (Sec. VI-F, tab:ig, fig:ig)",
            "T_M80 speed-up over the exploration gain: " + beat.text() + "; Hybrid " + describe(hybrid) +
                ", SC-Gain over Hybrid " + describe(sc_over_hybrid),
            beat.verdict(), how + " " + flights + "."});
  // (2) With perfect completions SC-Gain measures up to 30 % sooner than the exploration gain.
  Parts potential;
  // eq:gain_sc and eq:gain_hybrid count the voxels a prediction reached, not its labels: with the
  // oracle inside the network's prediction volumes they see what they see with the network.
  std::string alike;
  for (const auto& g : kGains)
    if (g.name != "exp")
      alike += (alike.empty() ? "" : ", ") + g.name + " " +
               pairsAlike(r, group(g.name, "network"), group(g.name, "oracle"),
                          [](const RunResult& run) { return expectedOf(run, VoxelSet::All, &MapMetrics::M); });
  for (const auto& [oracle, label] : kOracles) {
    const PairedSpeedUp up = pairedSpeedUp(r, group("exp", oracle), group("sc", oracle), &MapMetrics::M, 0.8);
    potential.add(label + " " + describe(up), {directionVerdict(up.speed_up, +1)});
  }
  nb.claim(
      {"oracle_potential",
       "With perfect completions SC-Gain measures M = 80 % up to 30 % sooner than the exploration gain (Sec. VI-F, "
       "tab:ig: 7.6 against 10.8 min)",
       "T_M80 speed-up of SC-Gain over the exploration gain, each with the oracle's completions: " + potential.text(),
       potential.verdict(),
       how +
           " Both oracle definitions; the paper's is the ground truth as the SC layer (the oracle map). Runs "
           "with the oracle volumes identical to the network's (the same E_M): " +
           alike +
           "; eq:gain_sc and eq:gain_hybrid count the voxels a prediction reached, which the oracle volumes "
           "share with the network, and only eq:gain_occ and eq:gain_conf read the predicted labels."});
  // (3) The network realises over half of each SC-only gain's potential; SC-Gain 17 % over Exploration.
  Parts realised(", ");
  for (const auto& gain : kScOnly)
    for (const auto& [oracle, label] : kOracles) {
      const double share = shareRealised(r, gain, oracle);
      const PairedSpeedUp up = pairedSpeedUp(r, group("exp", "network"), group(gain, oracle), &MapMetrics::M, 0.8);
      // A share means something only where the oracle is faster than the exploration gain.
      const bool has_potential = directionVerdict(up.speed_up, +1) == Verdict::Holds;
      realised.add(gain + " " + fixed(100.0 * share, 0) + " % (" + label + (has_potential ? ")" : ", no potential)"),
                   {has_potential && share > 0.5 ? Verdict::Holds : Verdict::DoesNotHold});
    }
  nb.claim(
      {"network_realises_half",
       "With the network, SC-Gain, Occupied and Confidence realise over 50 % of their improvement potential over "
       "the exploration gain, (T_exp - T_network) / (T_exp - T_oracle) of T_M80 (Sec. VI-F, tab:ig)",
       "share realised: " + realised.text(), realised.verdict(),
       "Shares of the group means; a share counts only where the gain with the oracle is faster than the exploration "
       "gain beyond two standard errors (otherwise there is no potential to realise)."});
}

}  // namespace

int main(int argc, char** argv) {
  return runNotebook(argc, argv, "information_gains", "Impact of information gains (Sec. VI-F)",
                     [](const SweepResults& r, Notebook& nb) {
                       claims(r, nb);
                       const std::vector<Column> columns = {timeToColumn("T_M80 [min]", &MapMetrics::M, 0.8),
                                                            timeToColumn("T_M50 [min]", &MapMetrics::M, 0.5),
                                                            expectedColumn("E_M [%]", &MapMetrics::M)};
                       for (const char* source : {"network", "oracle", "oraclemap"}) {
                         nb.section(std::string("With the ") + source + "'s completions, against the paper's Table V");
                         std::vector<PaperRow> rows;
                         for (const auto& g : kGains)
                           rows.push_back({g.label, group(g.name, source),
                                           std::string(source) == "network" ? g.paper_network : g.paper_oracle});
                         compareWithPaper(nb, r, columns, rows);
                       }
                     });
}
