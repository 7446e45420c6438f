#pragma once
// Class-wise confidences p(c) of eq:fusion_occupancy: over the validation voxels the
// network is asked about (target not 255, observable, not seen free by the frame), p(c) is the
// fraction of the voxels predicted as class c that are truly occupied. A class never predicted gets 0.
// Before that, the network's empty-logit bias (learning/sc_network.h) is chosen on the same data: the
// bias of `kBiasGrid` that maximises the occupancy IoU over the voxels the network completes
// (occluded in the frustum and outside it), the decision threshold the class weights of the loss
// leave open. The search also counts the camera's room alone (SSCNet's protocol, learning/evaluation.h)
// for the record; the choice stays on all voxels, since missions fuse the predictions everywhere.
#include <array>
#include <cstdint>
#include <vector>

#include "scx/core/semantic_class.h"
#include "scx/learning/dataset.h"
#include "scx/learning/evaluation.h"
#include "scx/learning/sc_predictor.h"

namespace scx::learning {

struct Calibration {
  std::array<uint64_t, core::kNumClasses> predicted{};  // voxels predicted as class c
  std::array<uint64_t, core::kNumClasses> occupied{};   // ... of which truly occupied
  std::array<double, core::kNumClasses> confidence() const;
};

// Biases searched: 0 to 4 in steps of 0.25 (log(1 / kEmptyClassWeight) = 3.0 undoes the class weight).
std::vector<double> biasGrid();

struct BiasSearch {
  std::vector<double> biases = biasGrid();
  std::vector<BinaryCounts> counts = std::vector<BinaryCounts>(biases.size());
  std::vector<BinaryCounts> counts_in_room = std::vector<BinaryCounts>(biases.size());
  // The bias of the largest IoU (the smallest such bias on ties).
  double best() const;
};

// Adds one frame's class probabilities (kNumClasses x voxelCount(), computed with bias 0).
void accumulateBiasSearch(BiasSearch& search, const std::vector<float>& planes, const ScSample& sample);

void accumulateCalibration(Calibration& calibration, const core::ScPrediction& prediction, const ScSample& sample);
Calibration calibrate(ScPredictor& predictor, const ScDataset& data);

}  // namespace scx::learning
