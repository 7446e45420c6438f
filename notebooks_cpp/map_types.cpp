// # Scene-completed mapping performance (Sec. VI-D, tab:map_type, fig:map_type)
//
// Question: given identical sensor data and completions, which map type holds the most true
// information (coverage C), at what precision P? The paper: Hierarchical has the highest E and C,
// early and at the end; Measured the highest P (about 90 %, limited by integration and
// discretisation); SC Layer alone a steady P of about 75 %; Confidence and SCFusion in between.
#include "notebook.h"

using namespace scx::notebook;
using scx::experiments::MapMetrics;

int main(int argc, char** argv) {
  return runNotebook(argc, argv, "map_types", "Scene-completed mapping performance (Sec. VI-D)",
                     [](const SweepResults& r, Notebook& nb) {
    nb.section("scx against the paper's Table III (final F and expected E, whole map) [%]");
    compareWithPaper(nb, r,
                     {finalColumn("F_E", &MapMetrics::E), expectedColumn("E_E", &MapMetrics::E),
                      finalColumn("F_P", &MapMetrics::P), expectedColumn("E_P", &MapMetrics::P),
                      finalColumn("F_C", &MapMetrics::C), expectedColumn("E_C", &MapMetrics::C)},
                     {{"Hierarchical", "sc_explorer/hierarchical", {"95.9", "76.8", "85.5", "84.5", "81.9", "65.0"}},
                      {"Confidence", "sc_explorer/confidence", {"95.0", "73.7", "86.1", "85.4", "81.8", "63.0"}},
                      {"SC Layer", "sc_explorer/sclayer", {"91.9", "73.9", "72.2", "73.2", "66.3", "54.0"}},
                      {"Measured", "sc_explorer/measured", {"82.5", "55.6", "88.9", "89.4", "73.3", "49.6"}},
                      {"SCFusion", "sc_explorer/scfusion", {"92.8", "65.1", "88.1", "87.3", "81.8", "57.1"}}});
  });
}
