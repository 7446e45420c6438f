#include "scx/learning/oracle_predictor.h"

#include <cmath>

namespace scx::learning {

OraclePredictor::OraclePredictor(const core::GroundTruthGrid& ground_truth, const core::ScVolumeOptions& volume,
                                 const OracleOptions& options)
    : ground_truth_(ground_truth), volume_(volume), options_(options) {
  volume_.validate("predictor.volume");
  core::require(std::abs(ground_truth.voxelSize() - volume.voxel_size) < 1e-9 * volume.voxel_size, "predictor.volume",
                "the voxel size must equal the ground truth's voxel size " + std::to_string(ground_truth.voxelSize()));
}

core::ScPrediction OraclePredictor::predict(const core::DepthFrame& frame) {
  core::ScPrediction p = core::ScPrediction::empty(volume_, frame);
  for (int z = 0; z < p.dims.z(); ++z)
    for (int y = 0; y < p.dims.y(); ++y)
      for (int x = 0; x < p.dims.x(); ++x) {
        const core::VoxelIndex v = p.origin + core::VoxelIndex(x, y, z);
        if (!ground_truth_.contains(v)) continue;
        const uint8_t label = ground_truth_.label(v);
        if (label >= core::kNumClasses) continue;  // an ignore label holds no prediction either
        const size_t i = p.linear(x, y, z);
        p.valid[i] = 1;
        p.classProbs(i)[label] = 1.0f;
      }
  return p;
}

}  // namespace scx::learning
