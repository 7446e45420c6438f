#pragma once
// The paper's metrics (Sec. V-C) against the observable ground truth. V is the set of observable
// voxels of the GroundTruthGrid; M(v) the map's state, M*(v) the true one (occupied iff labelled).
//   E   exploration, eq:problem_exploration: |{M != unknown}| / |V|
//   C   coverage, eq:problem_coverage:       |{M = M*}| / |V|
//   M   measured volume (Sec. V-C): the exploration counting only voxels the sensor observed, asked
//       of the measured layer whatever the view (the SC-layer view answers no voxel as measured)
//   P   overall precision, eq:problem_accuracy: |{M = M*}| / |{M != unknown}|
//   P_f, P_o  precisions of free / occupied space, eq:metric_precision_fo
//   R_f, R_o  recalls of free / occupied space, eq:metric_recall_fo (denominator: true state and
//             known in the map)
// Every figure is a fraction in [0, 1]; a ratio with an empty denominator is NaN. The same figures
// are computed on the voxels the sensor has not observed (what the fusion studies score).
// On every view layered on the measured layer a voxel the sensor observed answers from it, so there
// `sensed` agrees with the answer's Source::Measured.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "scx/core/ground_truth_grid.h"
#include "scx/experiments/metric_series.h"
#include "scx/experiments/metrics_file.h"
#include "scx/maps/hierarchical_map.h"

namespace scx::experiments {

using MapQuery = std::function<maps::MapAnswer(const core::VoxelIndex&)>;
using SensedQuery = std::function<bool(const core::VoxelIndex&)>;  // the sensor observed the voxel

MetricsSample evaluateMap(const core::GroundTruthGrid& truth, const MapQuery& query, const SensedQuery& sensed,
                          double time);

}  // namespace scx::experiments
