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
using scx::experiments::RunResult;

namespace {

const std::string kExploration = "sc_explorer/exploration";
const std::vector<std::pair<std::string, std::string>> kOurs = {{"sc_explorer/optimistic", "Optimistic"},
                                                                {"sc_explorer/confidence", "Confidence"},
                                                                {"sc_explorer/scblocking", "SC-Blocking"}};
const std::vector<std::pair<std::string, std::string>> kScMaps = {{"sc_explorer/sclayer", "SC Layer"},
                                                                  {"sc_explorer/scfusion", "SCFusion"}};

// The groups of `maps`, then Exploration's.
std::vector<std::pair<std::string, std::string>> withExploration(
    std::vector<std::pair<std::string, std::string>> maps) {
  maps.push_back({kExploration, "Exploration"});
  return maps;
}

// The paired speed-ups of `groups` over Exploration, with `rule` applied to each.
Parts againstExploration(const SweepResults& r, const std::vector<std::pair<std::string, std::string>>& groups,
                         MetricField field, const std::function<Verdict(const scx::experiments::MeanStd&)>& rule) {
  Parts parts;
  for (const auto& [group, label] : groups) {
    const PairedSpeedUp up = pairedSpeedUp(r, kExploration, group, field, 0.8);
    parts.add(label + " " + describe(up), {rule(up.speed_up)});
  }
  return parts;
}

void claims(const SweepResults& r, Notebook& nb) {
  std::vector<std::string> groups;
  for (const auto& [group, label] : withExploration(kOurs)) groups.push_back(group);
  for (const auto& [group, label] : kScMaps) groups.push_back(group);
  if (!hasRuns(r, groups)) return;
  const std::string how = "T_X80 per run, T_Exploration / T - 1 per world and seed, " +
                          std::to_string(r.runsOf(kExploration).size()) +
                          " pairs per map; unreached targets count at the budget.";
  auto faster = [](const scx::experiments::MeanStd& m) { return directionVerdict(m, +1); };
  auto slower = [](const scx::experiments::MeanStd& m) { return directionVerdict(m, -1); };
  auto notSlower = [](const scx::experiments::MeanStd& m) { return notWorseVerdict(m, +1); };
  const Parts cover = againstExploration(r, kOurs, &MapMetrics::C, faster);
  nb.claim(
      {"multilayer_covers_faster",
       "The exploration gain covers C = 80 % sooner on scx's multi-layer map (Optimistic, Confidence, SC-Blocking) "
       "than on the measured map alone, the Exploration pipeline (Sec. VI-E, tab:map_exp, fig:map_exp)",
       "T_C80 speed-up over Exploration: " + cover.text(), cover.verdict(), how});
  const Parts measure = againstExploration(r, kOurs, &MapMetrics::M, notSlower);
  // The exploration gain counts what is not measured yet, so a map changes the planner's choices only
  // through ray blocking and collision checking: pairs that measure exactly alike show where it does not.
  std::string alike;
  for (const auto& [group, label] : kOurs)
    alike += (alike.empty() ? "" : ", ") + label + " " +
             pairsAlike(r, kExploration, group, [](const RunResult& run) { return timeTo(run, &MapMetrics::M, 0.8); });
  nb.claim(
      {"multilayer_measures_at_least_as_fast",
       "On the multi-layer map the exploration gain measures M = 80 % at least as fast as on the measured map alone "
       "(Sec. VI-E, tab:map_exp, fig:map_exp)",
       "T_M80 speed-up over Exploration: " + measure.text(), measure.verdict(),
       how +
           " The exploration gain counts the voxels not measured yet on every map, so the map changes the "
           "planner's choices only through ray blocking and collision checking; pairs with the very same T_M80 as "
           "Exploration: " +
           alike + "."});
  // How far each map let the planner fly: a planner that cannot leave its start measures nothing more.
  std::string flown;
  bool sc_layer_never_flew = false, sc_layer_measured_nothing = true;
  for (const auto& [group, label] : withExploration(kScMaps)) {
    std::vector<double> path;
    size_t still = 0;
    for (const auto* run : r.runsOf(group))
      if (run->flight) path.push_back(run->flight->path_length_m), still += run->flight->path_length_m < 0.1;
    flown += (flown.empty() ? "" : ", ") + label + " " + fixed(scx::experiments::meanStd(path).mean, 0) + " m (" +
             std::to_string(still) + " of " + std::to_string(path.size()) + " runs never left their start)";
    if (group == kScMaps.front().first) sc_layer_never_flew = !path.empty() && still == path.size();
  }
  for (const auto* run : r.runsOf(kScMaps.front().first))
    sc_layer_measured_nothing = sc_layer_measured_nothing && finalOf(*run, VoxelSet::All, &MapMetrics::M) == 0.0;
  // Runs made before scx refused conservative checking on the SC-layer view, and before M counted the
  // sensor's observations whatever the view, test something else than the paper: say what.
  std::string cause;
  if (sc_layer_never_flew)
    cause +=
        " At the runs' commit the SC Layer runs checked collisions conservatively, which admits measured free "
        "space only, and every answer of the SC-layer view is a prediction, so no motion left the start: the SC "
        "Layer part tests that, not the paper's planner on an SC-only map (which traverses the map's own free "
        "space); scx now refuses conservative checking on that view.";
  if (sc_layer_measured_nothing)
    cause +=
        " M counted the voxels whose answer in the view came from the measured layer, 0 on the SC-layer view by "
        "construction; it now counts what the sensor observed whatever the view (experiments/metrics.h).";
  const Parts hurt = againstExploration(r, kScMaps, &MapMetrics::M, slower);
  nb.claim(
      {"sc_maps_slow_planning",
       "Planning on the SC layer alone or on SCFusion's map is slower than on the measured map alone: wrong "
       "predicted occupied voxels block views and paths (Sec. VI-E, tab:map_exp: T_M80 -* and 13.2* against 10.8* min)",
       "T_M80 speed-up over Exploration: " + hurt.text(), hurt.verdict(),
       how + " Path flown per run: " + flown + "." + cause});
}

}  // namespace

int main(int argc, char** argv) {
  return runNotebook(
      argc, argv, "planning_on_maps", "Exploration on scene-completed maps (Sec. VI-E)",
      [](const SweepResults& r, Notebook& nb) {
        claims(r, nb);
        nb.section("scx against the paper's Table IV");
        compareWithPaper(
            nb, r,
            {timeToColumn("T_C80 [min]", &MapMetrics::C, 0.8), timeToColumn("T_C50 [min]", &MapMetrics::C, 0.5),
             timeToColumn("T_M80 [min]", &MapMetrics::M, 0.8), timeToColumn("T_M50 [min]", &MapMetrics::M, 0.5),
             expectedColumn("E_C [%]", &MapMetrics::C), expectedColumn("E_M [%]", &MapMetrics::M)},
            {{"Optimistic", "sc_explorer/optimistic", {"9.5", "3.7", "10.0", "6.8", "65.5", "60.8"}},
             {"Confidence", "sc_explorer/confidence", {"10.1", "3.6", "10.4", "7.0", "63.9", "58.7"}},
             {"SC-Blocking", "sc_explorer/scblocking", {"10.9", "3.2", "10.8", "6.9", "64.4", "59.0"}},
             {"SC Layer", "sc_explorer/sclayer", {"-*", "3.4", "-*", "9.2*", "55.7", "44.8"}},
             {"SCFusion", "sc_explorer/scfusion", {"-*", "8.6", "13.2*", "8.2*", "49.6", "53.2"}},
             {"Exploration", kExploration, {"-*", "8.2", "10.8*", "7.6", "50.3", "56.4"}}});
        nb.paragraph(
            "`*`: not every run reached the target (counted at the budget). The report below adds the "
            "speed-ups against Exploration and the collision rate of each map: optimistic planning on "
            "completed maps trades safety for speed (the paper saw one collision of Confidence).");
      });
}
