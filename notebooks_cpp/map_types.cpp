// # Scene-completed mapping performance (Sec. VI-D, tab:map_type, fig:map_type)
//
// Question: given identical sensor data and completions, which map type holds the most true
// information (coverage C), at what precision P? The paper: Hierarchical has the highest E and C,
// early and at the end; Measured the highest P (about 90 %, limited by integration and
// discretisation); SC Layer alone a steady P of about 75 %; Confidence and SCFusion in between.
#include "notebook.h"

using namespace scx::notebook;
using scx::experiments::MapMetrics;
using scx::experiments::RunResult;

namespace {

const std::vector<std::pair<std::string, std::string>> kMaps = {{"hierarchical", "Hierarchical"},
                                                                {"confidence", "Confidence"},
                                                                {"sclayer", "SC Layer"},
                                                                {"measured", "Measured"},
                                                                {"scfusion", "SCFusion"}};

// `best`'s expected value of `field` against every other map.
Parts highest(const SweepResults& r, const std::string& best, MetricField field) {
  Parts parts(", ");
  for (const auto& [name, label] : kMaps) {
    if (name == best) continue;
    const auto d = pairedDifference(r, "sc_explorer/" + name, "sc_explorer/" + best,
                                    [&](const RunResult& run) { return expectedOf(run, VoxelSet::All, field); });
    parts.add(plusMinus(d, 100, 1) + " over " + label, {directionVerdict(d, +1)});
  }
  return parts;
}

void claims(const SweepResults& r, Notebook& nb) {
  std::vector<std::string> groups;
  for (const auto& [name, label] : kMaps) groups.push_back("sc_explorer/" + name);
  if (!hasRuns(r, groups)) return;
  const std::string paired =
      "Expected values (eq:metric_expected over the mission) on the whole observable volume, "
      "paired by recording (identical frames and completions); " +
      std::to_string(r.runsOf("sc_explorer/hierarchical").size()) + " recordings.";
  // SCFusion's measured layer is an OctoMap, the others' a TSDF: how each classifies the observed surfaces.
  auto final = [&](const std::string& name, MetricField field) {
    return fixed(100.0 * scx::experiments::finalValue(r.runsOf("sc_explorer/" + name), VoxelSet::All, field).mean) +
           " %";
  };
  const std::string octomap =
      " SCFusion measures with an OctoMap, the other maps with the TSDF, which (as the paper's release) classifies an "
      "observed voxel within a voxel of a surface as occupied: final occupied precision P_o " +
      final("scfusion", &MapMetrics::P_o) + " on SCFusion's map against " + final("measured", &MapMetrics::P_o) +
      " on Measured, free recall R_f " + final("scfusion", &MapMetrics::R_f) + " against " +
      final("measured", &MapMetrics::R_f) + ".";
  const Parts coverage = highest(r, "hierarchical", &MapMetrics::C);
  nb.claim({"hierarchical_most_true_information",
            "Of five maps fed identical data, the hierarchical map holds the most true information: the highest "
            "expected coverage E_C (Sec. VI-D, tab:map_type, fig:map_type)",
            "E_C of Hierarchical " + coverage.text() + " points", coverage.verdict(), paired + octomap});
  const Parts data = highest(r, "hierarchical", &MapMetrics::E);
  nb.claim({"hierarchical_most_data",
            "The hierarchical map holds the most data: the highest expected exploration E_E, as it adds completions "
            "where nothing was measured (Sec. VI-D, tab:map_type)",
            "E_E of Hierarchical " + data.text() + " points", data.verdict(), paired});
  const Parts precision = highest(r, "measured", &MapMetrics::P);
  nb.claim(
      {"measured_most_precise",
       "The measured map alone is the most precise: the highest expected precision E_P, about 90 % (Sec. VI-D, "
       "tab:map_type)",
       "E_P of Measured " + precision.text() + " points (Measured: " +
           fixed(
               100.0 *
               scx::experiments::expectedValue(r.runsOf("sc_explorer/measured"), VoxelSet::All, &MapMetrics::P).mean) +
           " %)",
       precision.verdict(), paired + octomap});
}

}  // namespace

int main(int argc, char** argv) {
  return runNotebook(
      argc, argv, "map_types", "Scene-completed mapping performance (Sec. VI-D)",
      [](const SweepResults& r, Notebook& nb) {
        claims(r, nb);
        nb.section("scx against the paper's Table III (final F and expected E, whole map) [%]");
        compareWithPaper(
            nb, r,
            {finalColumn("F_E", &MapMetrics::E), expectedColumn("E_E", &MapMetrics::E),
             finalColumn("F_P", &MapMetrics::P), expectedColumn("E_P", &MapMetrics::P),
             finalColumn("F_C", &MapMetrics::C), expectedColumn("E_C", &MapMetrics::C)},
            {{"Hierarchical", "sc_explorer/hierarchical", {"95.9", "76.8", "85.5", "84.5", "81.9", "65.0"}},
             {"Confidence", "sc_explorer/confidence", {"95.0", "73.7", "86.1", "85.4", "81.8", "63.0"}},
             {"SC Layer", "sc_explorer/sclayer", {"91.9", "73.9", "72.2", "73.2", "66.3", "54.0"}},
             {"Measured", "sc_explorer/measured", {"82.5", "55.6", "88.9", "89.4", "73.3", "49.6"}},
             {"SCFusion", "sc_explorer/scfusion", {"92.8", "65.1", "88.1", "87.3", "81.8", "57.1"}}});
        nb.paragraph("E averages over budgets up to this sweep's, not the paper's 15 min.");
      });
}
