// # The planner's sampling budget (issues 6 and 7)
//
// Question: how many sampling attempts per simulated second does the NBV planner need? The
// missions issue fixes the default as the lowest rate at which doubling it changes the mean T_C80
// of SC-Explorer on the default world by under 5 %. T_C80 varies a lot from seed to seed, so the
// table also gives the standard error of each mean: a change smaller than the errors is noise.
#include "notebook.h"

#include <cmath>

using namespace scx::notebook;
using scx::experiments::MapMetrics;

int main(int argc, char** argv) {
  return runNotebook(argc, argv, "planner_budget", "The planner's sampling budget (doubling rule)",
                     [](const SweepResults& r, Notebook& nb) {
    const std::vector<std::pair<std::string, double>> rates = {
        {"r12", 12}, {"r25", 25}, {"r50", 50}, {"r100", 100}, {"r200", 200}};
    std::vector<std::vector<std::string>> rows;
    std::string chosen;
    for (size_t i = 0; i < rates.size(); ++i) {
      const auto runs = r.runsOf("sc_explorer/" + rates[i].first);
      if (runs.empty()) continue;
      const auto t = scx::experiments::targetTime(runs, VoxelSet::All, &MapMetrics::C, 0.8);
      const double se = t.seconds.std / std::sqrt(static_cast<double>(t.runs));
      std::string change = "-";
      if (i + 1 < rates.size() && !r.runsOf("sc_explorer/" + rates[i + 1].first).empty()) {
        const auto doubled = scx::experiments::targetTime(r.runsOf("sc_explorer/" + rates[i + 1].first), VoxelSet::All,
                                                          &MapMetrics::C, 0.8);
        const double rel = doubled.seconds.mean / t.seconds.mean - 1.0;
        change = fixed(100.0 * rel) + " %";
        if (chosen.empty() && std::abs(rel) < 0.05) chosen = rates[i].first;
      }
      rows.push_back({fixed(rates[i].second, 0), std::to_string(t.runs), fixed(t.seconds.mean) + (t.allReached() ? "" : "*"),
                      fixed(se), fixed(t.seconds.std), change});
    }
    nb.section("Mean T_C80 per rate, and the change when the rate doubles");
    nb.table({"attempts / s", "runs", "T_C80 [s]", "standard error [s]", "std [s]", "T_C80(2r) / T_C80(r) - 1"}, rows);
    nb.paragraph(chosen.empty() ? "**No rate meets the rule** on this sweep: extend it to higher rates or more seeds."
                                : "**The rule picks " + chosen.substr(1) + " attempts per simulated second.**");
  });
}
