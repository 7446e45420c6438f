// # Ablation of SC-Explorer (Sec. VI-H, tab:ablation)
//
// Question: what does each component contribute? Each row removes (or adds) one component of
// SC-Explorer; dT = T_SC-Explorer / T - 1, so a negative dT means the component helps. The paper
// finds the information gain matters most (-20.6 % on T_C80 without it), then SC-blocking
// (-14.1 %), and a perfect network would cover 49 % faster but measure only 5 % faster.
#include "notebook.h"

using namespace scx::notebook;
using scx::experiments::MapMetrics;

int main(int argc, char** argv) {
  return runNotebook(argc, argv, "ablation", "Ablation of SC-Explorer (Sec. VI-H)", [](const SweepResults& r, Notebook& nb) {
    auto delta = [](MetricField field) {
      return Column{"", [field](const SweepResults& res, const std::string& g) {
                      const double ref = meanMinutesTo(res, "sc_explorer/full", field, 0.8);
                      return fixed(100.0 * scx::experiments::speedUp(ref, meanMinutesTo(res, g, field, 0.8)));
                    }};
    };
    Column dc = delta(&MapMetrics::C), dm = delta(&MapMetrics::M);
    dc.title = "dT_C80 [%]";
    dm.title = "dT_M80 [%]";
    nb.section("scx against the paper's Table VII");
    compareWithPaper(nb, r, {timeToColumn("T_C80 [min]", &MapMetrics::C, 0.8), dc, timeToColumn("T_M80 [min]", &MapMetrics::M, 0.8), dm},
                     {{"SC-Explorer", "sc_explorer/full", {"8.5", "-", "8", "-"}},
                      {"w/o Information Gain", "sc_explorer/nogain", {"10.7", "-20.6", "10.4", "-23.1"}},
                      {"w/o Optimistic Planning", "sc_explorer/nooptimistic", {"9.1", "-6.6", "8.6", "-7.0"}},
                      {"w/o Confidence", "sc_explorer/noconfidence", {"8.7", "-2.3", "8.5", "-5.9"}},
                      {"w/ SC-blocking", "sc_explorer/scblocking", {"9.9", "-14.1", "9.8", "-18.4"}},
                      {"w/ Perfect Network", "sc_explorer/perfectnetwork", {"5.7", "49.1", "7.6", "5.3"}}});
  });
}
