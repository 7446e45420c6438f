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
#include "scx/maps/hierarchical_map.h"

namespace scx::experiments {

struct MapMetrics {
  double E = 0, C = 0, M = 0, P = 0, P_f = 0, P_o = 0, R_f = 0, R_o = 0;
};

struct MetricsSample {
  double time = 0.0;
  MapMetrics all;         // over V
  MapMetrics unobserved;  // over the voxels of V the sensor has not observed
};

using MapQuery = std::function<maps::MapAnswer(const core::VoxelIndex&)>;
using SensedQuery = std::function<bool(const core::VoxelIndex&)>;  // the sensor observed the voxel

MetricsSample evaluateMap(const core::GroundTruthGrid& truth, const MapQuery& query, const SensedQuery& sensed,
                          double time);

// eq:metric_time: the first evaluation time at which the metric reaches `target` (the time spent
// below it), or nothing when it never does.
std::optional<double> timeToReach(const std::vector<double>& times, const std::vector<double>& values, double target);

// A stall: a window of kStallWindowS seconds, before `until`, over which the metric grows by less
// than kStallGrowth. The count of disjoint stalls, scanning the evaluations in order (a stall's
// window runs from an evaluation to the first evaluation kStallWindowS later; the scan goes on there).
inline constexpr double kStallWindowS = 30.0;
inline constexpr double kStallGrowth = 0.001;  // 0.1 point of a share
int stallCount(const std::vector<double>& times, const std::vector<double>& values, double until);

// eq:metric_expected: the mean of the final performance F_f(T_max) over budgets T_max uniform in
// [times.front(), times.back()], with F_f interpolated linearly between evaluations (trapezoids).
double expectedPerformance(const std::vector<double>& times, const std::vector<double>& values);

}  // namespace scx::experiments
