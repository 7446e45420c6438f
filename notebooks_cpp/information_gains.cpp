// # Information gains with the network and with the oracle (Sec. VI-F, tab:ig, fig:ig)
//
// Question: which gain measures the world fastest on the hierarchical map, and how much of a gain's
// potential (its performance with perfect completions, the oracle) does the imperfect network
// realise? The paper: the SC-only gains beat the exploration gain, and SC-Gain, Occupied and
// Confidence realise over half of their improvement potential over Exploration with the network.
// The share realised is (T_exp - T_network) / (T_exp - T_oracle) on T_M80.
#include <string>
#include <tuple>
#include <vector>

#include "notebook.h"

using namespace scx::notebook;
using scx::experiments::MapMetrics;

int main(int argc, char** argv) {
  return runNotebook(argc, argv, "information_gains", "Impact of information gains (Sec. VI-F)",
                     [](const SweepResults& r, Notebook& nb) {
    const std::vector<Column> columns = {timeToColumn("T_M80 [min]", &MapMetrics::M, 0.8),
                                         timeToColumn("T_M50 [min]", &MapMetrics::M, 0.5),
                                         expectedColumn("E_M [%]", &MapMetrics::M)};
    const std::vector<std::tuple<std::string, std::string, std::vector<std::string>, std::vector<std::string>>> gains = {
        {"SC-Gain", "sc", {"9.0", "6.0", "63.8"}, {"7.6", "4.8", "67.2"}},
        {"Hybrid", "hybrid", {"10.3", "6.9", "60.5"}, {"10.1", "6.4", "60.3"}},
        {"Occupied", "occ", {"11.1", "5.4", "62.3"}, {"8.2", "5.2", "65.0"}},
        {"Confidence", "conf", {"9.2", "5.9", "63.2"}, {"7.6", "4.8", "67.2"}},
        {"Exp. Gain", "exp", {"10.8", "6.9", "59.0"}, {"10.8", "6.9", "59.0"}}};
    for (const char* source : {"network", "oracle"}) {
      nb.section(std::string("With the ") + source + "'s completions, against the paper's Table V");
      std::vector<PaperRow> rows;
      for (const auto& [label, gain, paper_network, paper_oracle] : gains)
        rows.push_back({label, "sc_explorer/" + gain + "-" + source,
                        std::string(source) == "network" ? paper_network : paper_oracle});
      compareWithPaper(nb, r, columns, rows);
    }
    nb.section("Share of each gain's potential the network realises (T_M80)");
    const double t_exp = meanMinutesTo(r, "sc_explorer/exp-network", &MapMetrics::M, 0.8);
    std::vector<std::vector<std::string>> rows;
    for (const auto& [label, gain, paper_network, paper_oracle] : gains) {
      if (gain == "exp") continue;
      const double net = meanMinutesTo(r, "sc_explorer/" + gain + "-network", &MapMetrics::M, 0.8);
      const double oracle = meanMinutesTo(r, "sc_explorer/" + gain + "-oracle", &MapMetrics::M, 0.8);
      const double paper_share = (10.8 - std::stod(paper_network[0])) / (10.8 - std::stod(paper_oracle[0]));
      rows.push_back({label, fixed(100.0 * (t_exp - net) / (t_exp - oracle), 0) + " %", fixed(100.0 * paper_share, 0) + " %"});
    }
    nb.table({"gain", "scx", "paper"}, rows);
    nb.paragraph("A share is undefined (or meaningless) where the oracle is not faster than the exploration gain.");
  });
}
