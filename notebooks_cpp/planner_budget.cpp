// # The planner's sampling budget
//
// Question: how many sampling attempts per simulated second does the NBV planner need? The
// missions issue fixes the default as the lowest rate at which doubling it changes the mean T_C80
// of SC-Explorer by under 5 %. T_C80 varies a lot from world to world and seed to seed and is read
// on the evaluation grid (10 s in this sweep), so a 5 % change between two means of 15 runs may be
// below what the sweep resolves: the table gives each mean's standard error, and the claim says
// where the errors exceed the 5 %. Where no single doubling meets the rule, the notebook falls back
// to its noise-robust reading: the lowest rate whose T_C80 is within 5 % of the mean over all
// higher rates (the plateau that more sampling no longer improves).
#include <algorithm>
#include <cmath>
#include <optional>

#include "notebook.h"
#include "scx/planners/nbv_tree_options.h"

using namespace scx::notebook;
using scx::experiments::MapMetrics;

int main(int argc, char** argv) {
  return runNotebook(
      argc, argv, "planner_budget", "The planner's sampling budget (doubling rule)",
      [](const SweepResults& r, Notebook& nb) {
        struct Rate {
          std::string name;
          double rate;
          scx::experiments::TargetTime t;
          double error() const { return t.seconds.standardError(); }  // of the mean T_C80 [s]
        };
        std::vector<Rate> rates;
        for (const auto& [name, rate] : std::vector<std::pair<std::string, double>>{
                 {"r12", 12}, {"r25", 25}, {"r50", 50}, {"r100", 100}, {"r200", 200}, {"r400", 400}, {"r800", 800}})
          if (const auto runs = r.runsOf("sc_explorer/" + name); !runs.empty())
            rates.push_back({name, rate, scx::experiments::targetTime(runs, VoxelSet::All, &MapMetrics::C, 0.8)});

        std::optional<double> by_doubling, by_plateau;
        std::vector<std::vector<std::string>> rows;
        for (size_t i = 0; i < rates.size(); ++i) {
          const auto& t = rates[i].t.seconds;
          std::string doubling = "-", plateau = "-";
          if (i + 1 < rates.size() && rates[i + 1].rate == 2 * rates[i].rate) {
            const double rel = rates[i + 1].t.seconds.mean / t.mean - 1.0;
            doubling = fixed(100.0 * rel) + " %";
            if (!by_doubling && std::abs(rel) < 0.05) by_doubling = rates[i].rate;
          }
          if (i + 1 < rates.size()) {
            double higher = 0;
            for (size_t k = i + 1; k < rates.size(); ++k) higher += rates[k].t.seconds.mean / (rates.size() - i - 1);
            const double rel = higher / t.mean - 1.0;
            plateau = fixed(100.0 * rel) + " %";
            if (!by_plateau && std::abs(rel) < 0.05) by_plateau = rates[i].rate;
          }
          rows.push_back({fixed(rates[i].rate, 0), std::to_string(rates[i].t.runs),
                          fixed(t.mean) + (rates[i].t.allReached() ? "" : "*"), fixed(rates[i].error()), fixed(t.std),
                          doubling, plateau});
        }
        nb.section("Mean T_C80 per rate, against the doubled rate and against all higher rates");
        nb.table({"attempts / s", "runs", "T_C80 [s]", "standard error [s]", "std [s]", "T_C80(2r) / T_C80(r) - 1",
                  "mean T_C80(> r) / T_C80(r) - 1"},
                 rows);
        const double default_rate = scx::planners::NbvTreeOptions{}.sampling_attempts_per_second;
        if (!rates.empty()) {
          const std::optional<double> picked = by_doubling ? by_doubling : by_plateau;
          // Whether the sweep resolves a 5 % change: every mean's standard error under 5 % of T_C80.
          double lowest_error = INFINITY, highest_error = 0, mean_time = 0;
          for (const auto& rate : rates) {
            lowest_error = std::min(lowest_error, rate.error());
            highest_error = std::max(highest_error, rate.error());
            mean_time += rate.t.seconds.mean / rates.size();
          }
          const bool resolved = highest_error <= 0.05 * mean_time;
          std::string resolution;
          if (!resolved)
            resolution =
                " The means' standard errors (" + fixed(lowest_error) + "-" + fixed(highest_error) +
                " s) are not all under 5 % of T_C80 (" + fixed(0.05 * mean_time) +
                " s): the rule's 5 % is below what the sweep resolves" +
                (by_plateau ? ", and the plateau reading picks " + fixed(*by_plateau, 0) + " attempts/s." : ".");
          const Verdict verdict = by_doubling && *by_doubling == default_rate && resolved ? Verdict::Holds
                                  : picked && *picked == default_rate                     ? Verdict::Partly
                                                                                          : Verdict::DoesNotHold;
          nb.claim(
              {"default_budget_holds",
               "Not the paper's (scx's rule): the planner's default budget of " + fixed(default_rate, 0) +
                   " sampling attempts per simulated second is the lowest at which doubling changes the mean T_C80 "
                   "of SC-Explorer by under 5 %",
               by_doubling  ? "the doubling rule picks " + fixed(*by_doubling, 0) + " attempts/s"
               : by_plateau ? "no doubling changes T_C80 by under 5 %; the plateau reading picks " +
                                  fixed(*by_plateau, 0) + " attempts/s"
                            : "no rate meets the rule",
               verdict,
               "Holds where the doubling rule picks the default and the sweep resolves 5 %, partly where it picks the "
               "default unresolved or only the plateau reading (within 5 % of the mean over all higher rates) does; "
               "mean T_C80 over " +
                   std::to_string(rates.front().t.runs) + " runs per rate (table below)." + resolution});
        }
        if (by_doubling)
          nb.paragraph("**The doubling rule picks " + fixed(*by_doubling, 0) + " attempts per simulated second.**");
        else if (by_plateau)
          nb.paragraph(
              "**No single doubling changes T_C80 by under 5 %** (the changes are within the standard errors). "
              "**The plateau reading picks " +
              fixed(*by_plateau, 0) +
              " attempts per simulated second**: the lowest rate within 5 % of the mean over all higher rates.");
        else
          nb.paragraph("**No rate meets the rule** on this sweep: extend it to higher rates or more seeds.");
      });
}
