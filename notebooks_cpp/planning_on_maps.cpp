// # Exploration on scene-completed maps (Sec. VI-E, tab:map_exp, fig:map_exp)
//
// Question: with the classical volumetric gain eq:gain_exploration held fixed, which map lets the
// planner cover (C) and measure (M) the world fastest? The paper finds its hierarchical map best
// (Optimistic 9.5 min to C = 80 %), SC-Blocking a little slower (erroneous predicted occupied
// voxels block views), and SC Layer and SCFusion slower than planning on the measured map alone:
// completions added to a map can hurt planning.
#include "notebook.h"

using namespace scx::notebook;
using scx::experiments::MapMetrics;

int main(int argc, char** argv) {
  return runNotebook(argc, argv, "planning_on_maps", "Exploration on scene-completed maps (Sec. VI-E)",
                     [](const SweepResults& r, Notebook& nb) {
    nb.section("scx against the paper's Table IV");
    compareWithPaper(nb, r,
                     {timeToColumn("T_C80 [min]", &MapMetrics::C, 0.8), timeToColumn("T_C50 [min]", &MapMetrics::C, 0.5),
                      timeToColumn("T_M80 [min]", &MapMetrics::M, 0.8), timeToColumn("T_M50 [min]", &MapMetrics::M, 0.5),
                      expectedColumn("E_C [%]", &MapMetrics::C), expectedColumn("E_M [%]", &MapMetrics::M)},
                     {{"Optimistic", "sc_explorer/optimistic", {"9.5", "3.7", "10.0", "6.8", "65.5", "60.8"}},
                      {"Confidence", "sc_explorer/confidence", {"10.1", "3.6", "10.4", "7.0", "63.9", "58.7"}},
                      {"SC-Blocking", "sc_explorer/scblocking", {"10.9", "3.2", "10.8", "6.9", "64.4", "59.0"}},
                      {"SC Layer", "sc_explorer/sclayer", {"-*", "3.4", "-*", "9.2*", "55.7", "44.8"}},
                      {"SCFusion", "sc_explorer/scfusion", {"-*", "8.6", "13.2*", "8.2*", "49.6", "53.2"}},
                      {"Exploration", "sc_explorer/exploration", {"-*", "8.2", "10.8*", "7.6", "50.3", "56.4"}}});
    nb.paragraph("`*`: not every run reached the target (counted at the budget). The report below adds the "
                 "speed-ups against Exploration and the collision rate of each map: optimistic planning on "
                 "completed maps trades safety for speed (the paper saw one collision of Confidence).");
  });
}
