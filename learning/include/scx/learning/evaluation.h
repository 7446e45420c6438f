#pragma once
// Scene-completion metrics (Table II, SSCNet protocol): binary occupancy precision P_o, recall R_o and
// IoU on the occluded voxels within the frustum, the same on the voxels outside the frustum (the
// extrapolation exploration relies on), and per-class IoU on the occluded in-frustum voxels. Only
// voxels whose target is not 255 and that the ground truth marks observable count (README, Architecture: every
// metric counts observable voxels only). A voxel is predicted occupied when it holds a prediction and
// its argmax class is not empty. The *_in_room counts repeat the binary figures on the voxels of the
// camera's room only (learning/camera_room.h): SSCNet's protocol on NYU, whose labels are 255 outside
// the room; the unrestricted counts also hold the neighbouring rooms behind the walls.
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
  void add(bool predicted_occupied, bool truly_occupied) {
    tp += predicted_occupied && truly_occupied;
    fp += predicted_occupied && !truly_occupied;
    fn += !predicted_occupied && truly_occupied;
    tn += !predicted_occupied && !truly_occupied;
  }
};

struct ScEvaluation {
  BinaryCounts occluded;                           // in the frustum, not observed
  BinaryCounts outside;                            // outside the frustum
  BinaryCounts occluded_in_room, outside_in_room;  // the same two, in the camera's room only
  std::array<uint64_t, core::kNumClasses> class_tp{}, class_fp{}, class_fn{};  // occluded in frustum
  size_t frames = 0;
  double seconds = 0.0;  // spent in predict()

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
