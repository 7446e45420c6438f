#pragma once
// The perfect network: the ground truth inside the prediction volume with probability 1. Voxels
// outside the ground-truth grid's bounds carry no prediction (masked invalid).
#include <string>

#include "scx/core/ground_truth_grid.h"
#include "scx/core/options.h"
#include "scx/core/sc_prediction.h"
#include "scx/learning/sc_predictor.h"

namespace scx::learning {

struct OracleOptions : core::Options<OracleOptions> {
  bool bypass_fusion = true;

  template <class V>
  void fields(V& v) {
    v.flag("bypass_fusion", bypass_fusion,
           "write the predictions into the SC layer at the clamp bounds instead of fusing them (Sec. VI-F)");
  }
};

class OraclePredictor : public ScPredictor {
 public:
  // The grid must outlive the predictor and share the volume's voxel size (throws scx::Error).
  OraclePredictor(const core::GroundTruthGrid& ground_truth, const core::ScVolumeOptions& volume,
                  const OracleOptions& options = {});

  std::string kind() const override { return "oracle"; }
  core::ScPrediction predict(const core::DepthFrame& frame) override;
  bool bypassesFusion() const override { return options_.bypass_fusion; }

 private:
  const core::GroundTruthGrid& ground_truth_;
  core::ScVolumeOptions volume_;
  OracleOptions options_;
};

}  // namespace scx::learning
