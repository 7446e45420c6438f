// # Complete SC-aware systems (Sec. VI-G, tab:full, fig:full)
//
// Question: how much faster does SC-Explorer (hierarchical map, tau_c = 0.1, optimistic planning,
// non-blocking rays, the SC gain eq:gain_sc) cover and measure a world than Active3D on a measured
// TSDF (voxblox) or on SCFusion's map, and how close does it come to the Oracle planner?
//
// The paper (Table VI) reports C = 80 % after 8.5 min for SC-Explorer and 14.6 min (not in every
// run) for Active3D + SCFusion, a 73 % speed-up by its T_baseline / T - 1; M = 80 % after 8.0 min
// against 10.8 for Active3D + voxblox (35 %) and 8.2 for the Oracle ("on par"). scx runs the same
// four systems on generated worlds no training data came from (and on an imported mesh world with
// sensor noise), 5 seeds each.
#include <string>
#include <tuple>
#include <vector>

#include "notebook.h"

#include "scx/experiments/group_stats.h"

using namespace scx;
using namespace scx::notebook;
using experiments::MapMetrics;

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
  });
}
