// # Ablation of SC-Explorer (Sec. VI-H, tab:ablation)
//
// Question: what does each component contribute? Each row removes (or adds) one component of
// SC-Explorer; dT = T_SC-Explorer / T - 1, so a negative dT means the component helps. The paper
// finds the information gain matters most (-20.6 % on T_C80 without it), then SC-blocking
// (-14.1 %), and a perfect network would cover 49 % faster but measure only 5 % faster.
#include "notebook.h"

using namespace scx::notebook;
using scx::experiments::MapMetrics;

namespace {

const std::string kFull = "sc_explorer/full";
const std::vector<std::pair<std::string, std::string>> kRemoved = {
    {"sc_explorer/nogain", "w/o information gain"},
    {"sc_explorer/nooptimistic", "w/o optimistic planning"},
    {"sc_explorer/noconfidence", "w/o confidence"},
    {"sc_explorer/scblocking", "w/ SC-blocking"}};

void claims(const SweepResults& r, Notebook& nb) {
  std::vector<std::string> groups = {kFull, "sc_explorer/perfectnetwork"};
  for (const auto& [group, label] : kRemoved) groups.push_back(group);
  if (!hasRuns(r, groups)) return;
  const std::string how = "dT = T_SC-Explorer / T - 1 per world and seed (" + std::to_string(r.runsOf(kFull).size()) +
                          " pairs); negative: the component helps.";
  Parts every;
  std::string hinders;
  const FlightUntilM80 full = flightUntilM80(r, kFull);
  for (const auto& [group, label] : kRemoved) {
    const PairedSpeedUp c = pairedSpeedUp(r, kFull, group, &MapMetrics::C, 0.8);
    const PairedSpeedUp m = pairedSpeedUp(r, kFull, group, &MapMetrics::M, 0.8);
    every.add(label + ": dT_C80 " + describe(c) + ", dT_M80 " + describe(m),
              {directionVerdict(c.speed_up, -1), directionVerdict(m.speed_up, -1)});
    // A change that makes SC-Explorer faster: how it flies then, against SC-Explorer.
    if (directionVerdict(m.speed_up, +1) == Verdict::Holds) {
      const FlightUntilM80 changed = flightUntilM80(r, group);
      hinders += " " + label + " SC-Explorer measures M = 80 % sooner: until then it flies " + changed.text() +
                 " against " + full.text() + ", " + pathOrSpeed(changed, full) + ".";
    }
  }
  nb.claim({"every_component_helps",
            "Every component helps: without the SC gain, optimistic planning or the confidence threshold, or with "
            "SC-blocking, SC-Explorer takes longer to C = 80 % and M = 80 % (Sec. VI-H, tab:ablation)",
            every.text(), every.verdict(), how + hinders});
  // The ordering: the gain matters most (its removal is slower than each other change), SC-blocking second.
  Parts order;
  auto slowerThan = [&](const std::string& slow, const std::string& other, const std::string& label) {
    const PairedSpeedUp up = pairedSpeedUp(r, other, slow, &MapMetrics::C, 0.8);
    order.add(label + " " + describe(up), {directionVerdict(up.speed_up, -1)});
  };
  slowerThan("sc_explorer/nogain", "sc_explorer/nooptimistic", "w/o gain against w/o optimistic");
  slowerThan("sc_explorer/nogain", "sc_explorer/noconfidence", "w/o gain against w/o confidence");
  slowerThan("sc_explorer/nogain", "sc_explorer/scblocking", "w/o gain against w/ SC-blocking");
  slowerThan("sc_explorer/scblocking", "sc_explorer/nooptimistic", "w/ SC-blocking against w/o optimistic");
  slowerThan("sc_explorer/scblocking", "sc_explorer/noconfidence", "w/ SC-blocking against w/o confidence");
  nb.claim({"gain_matters_most",
            "The information gain has the strongest effect on the time to C = 80 %, SC-blocking the second (Sec. VI-H, "
            "tab:ablation: dT_C80 -20.6 and -14.1 against -6.6 and -2.3 %)",
            "paired T_C80 speed-ups: " + order.text(), order.verdict(),
            "T_other / T - 1 per world and seed; negative: slower."});
  const PairedSpeedUp c = pairedSpeedUp(r, kFull, "sc_explorer/perfectnetwork", &MapMetrics::C, 0.8);
  const PairedSpeedUp m = pairedSpeedUp(r, kFull, "sc_explorer/perfectnetwork", &MapMetrics::M, 0.8);
  const auto more_on_c =
      scx::experiments::meanStd(perPair(r, kFull, "sc_explorer/perfectnetwork", [](const auto& full, const auto& run) {
        return scx::experiments::speedUp(timeTo(full, &MapMetrics::C, 0.8), timeTo(run, &MapMetrics::C, 0.8)) -
               scx::experiments::speedUp(timeTo(full, &MapMetrics::M, 0.8), timeTo(run, &MapMetrics::M, 0.8));
      }));
  nb.claim({"perfect_network_covers_not_measures",
            "A perfect network would let SC-Explorer cover C = 80 % much sooner (+49 %) but measure M = 80 % only a "
            "little sooner (+5 %) (Sec. VI-H, tab:ablation)",
            "dT_C80 " + describe(c) + ", dT_M80 " + describe(m) + "; dT_C80 - dT_M80 " + plusMinus(more_on_c, 100, 0) +
                " points",
            allOf({directionVerdict(c.speed_up, +1), directionVerdict(more_on_c, +1)}), how});
}

}  // namespace

int main(int argc, char** argv) {
  return runNotebook(
      argc, argv, "ablation", "Ablation of SC-Explorer (Sec. VI-H)", [](const SweepResults& r, Notebook& nb) {
        claims(r, nb);
        auto delta = [](MetricField field) {
          return Column{"", [field](const SweepResults& res, const std::string& g) {
                          const double ref = meanMinutesTo(res, kFull, field, 0.8);
                          return fixed(100.0 * scx::experiments::speedUp(ref, meanMinutesTo(res, g, field, 0.8)));
                        }};
        };
        Column dc = delta(&MapMetrics::C), dm = delta(&MapMetrics::M);
        dc.title = "dT_C80 [%]";
        dm.title = "dT_M80 [%]";
        nb.section("scx against the paper's Table VII");
        compareWithPaper(nb, r,
                         {timeToColumn("T_C80 [min]", &MapMetrics::C, 0.8), dc,
                          timeToColumn("T_M80 [min]", &MapMetrics::M, 0.8), dm},
                         {{"SC-Explorer", kFull, {"8.5", "-", "8", "-"}},
                          {"w/o Information Gain", "sc_explorer/nogain", {"10.7", "-20.6", "10.4", "-23.1"}},
                          {"w/o Optimistic Planning", "sc_explorer/nooptimistic", {"9.1", "-6.6", "8.6", "-7.0"}},
                          {"w/o Confidence", "sc_explorer/noconfidence", {"8.7", "-2.3", "8.5", "-5.9"}},
                          {"w/ SC-blocking", "sc_explorer/scblocking", {"9.9", "-14.1", "9.8", "-18.4"}},
                          {"w/ Perfect Network", "sc_explorer/perfectnetwork", {"5.7", "49.1", "7.6", "5.3"}}});
      });
}
