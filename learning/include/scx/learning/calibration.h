#pragma once
// Class-wise confidences p(c) of eq:fusion_occupancy (issue 5): over the validation voxels the
// network is asked about (target not 255, observable, not seen free by the frame), p(c) is the
// fraction of the voxels predicted as class c that are truly occupied. A class never predicted gets 0.
#include <array>
#include <cstdint>

#include "scx/core/semantic_class.h"
#include "scx/learning/dataset.h"
#include "scx/learning/sc_predictor.h"

namespace scx::learning {

struct Calibration {
  std::array<uint64_t, core::kNumClasses> predicted{};  // voxels predicted as class c
  std::array<uint64_t, core::kNumClasses> occupied{};   // ... of which truly occupied
  std::array<double, core::kNumClasses> confidence() const;
};

void accumulateCalibration(Calibration& calibration, const core::ScPrediction& prediction, const ScSample& sample);
Calibration calibrate(ScPredictor& predictor, const ScDataset& data);

}  // namespace scx::learning
