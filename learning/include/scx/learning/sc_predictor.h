#pragma once
// A source of scene completions (Sec. IV-A): one ScPrediction per depth frame. Implementations are
// chosen by name from learning/predictor_registry.h (oracle, replay; the network plugs in there).
#include <string>

#include "scx/core/depth_frame.h"
#include "scx/core/sc_prediction.h"

namespace scx::maps {
struct FusionOptions;
}

namespace scx::learning {

class ScPredictor {
 public:
  virtual ~ScPredictor() = default;

  virtual std::string kind() const = 0;
  // Not const: predictors may keep state between frames (a replay cursor, a network's buffers).
  virtual core::ScPrediction predict(const core::DepthFrame& frame) = 0;
  // True when the predictions are ground truth, to be written into the SC layer at the clamp bounds
  // (maps::FusionStrategy::writeAtClampBounds) instead of fused: the paper's "ground truth as the SC
  // layer" (Sec. VI-F), since strategies like `occupancy` ignore the input probability.
  virtual bool bypassesFusion() const { return false; }
  // Sets what fusing its completions takes from the predictor's calibration (a trained network's
  // class confidences p(c) of eq:fusion_occupancy); nothing for predictors without one.
  virtual void calibrateFusion(maps::FusionOptions&) const {}
};

}  // namespace scx::learning
