#pragma once
// Scene-completion metrics (Table II, SSCNet protocol): binary occupancy precision P_o, recall R_o and
// IoU on the occluded voxels within the frustum, the same on the voxels outside the frustum (the
// extrapolation exploration relies on), and per-class IoU on the occluded in-frustum voxels. Only
// voxels whose target is not 255 and that the ground truth marks observable count (DESIGN.md: every
// metric counts observable voxels only). A voxel is predicted occupied when it holds a prediction and
// its argmax class is not empty.
#include <array>
#include <cstdint>
#include <functional>
#include <string>

#include "scx/core/sc_prediction.h"
#include "scx/core/semantic_class.h"
#include "scx/learning/dataset.h"
#include "scx/learning/sc_predictor.h"

namespace scx::learning {

struct BinaryCounts {
  uint64_t tp = 0, fp = 0, fn = 0, tn = 0;
  double precision() const { return tp + fp ? static_cast<double>(tp) / static_cast<double>(tp + fp) : 0.0; }
  double recall() const { return tp + fn ? static_cast<double>(tp) / static_cast<double>(tp + fn) : 0.0; }
  double iou() const { return tp + fp + fn ? static_cast<double>(tp) / static_cast<double>(tp + fp + fn) : 0.0; }
};

struct ScEvaluation {
  BinaryCounts occluded;   // in the frustum, not observed
  BinaryCounts outside;    // outside the frustum
  std::array<uint64_t, core::kNumClasses> class_tp{}, class_fp{}, class_fn{};  // occluded in frustum
  size_t frames = 0;
  double seconds = 0.0;    // spent in predict()

  // IoU of class c (1..11) on the occluded in-frustum voxels; NaN when the class occurs in neither.
  double classIou(int c) const;
  // Mean over the classes that occur.
  double meanClassIou() const;
  double fps() const { return seconds > 0 ? static_cast<double>(frames) / seconds : 0.0; }
};

// Adds one prediction against its sample (the prediction's volume must be the sample's: throws
// scx::Error otherwise).
void accumulate(ScEvaluation& evaluation, const core::ScPrediction& prediction, const ScSample& sample);

// Runs the predictor on every sample, timing predict() only.
ScEvaluation evaluate(ScPredictor& predictor, const ScDataset& data,
                      const std::function<void(size_t done, size_t total)>& progress = {});

}  // namespace scx::learning
