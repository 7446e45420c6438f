#include "scx/learning/replay_predictor.h"

#include "scx/core/error.h"

namespace scx::learning {

void ReplayOptions::check(const std::string& path) const {
  core::require(!file.empty(), path + ".file", "must name a recording");
}

ReplayPredictor::ReplayPredictor(std::shared_ptr<const Recording> recording) : recording_(std::move(recording)) {
  if (!recording_) throw Error("replay predictor: no recording");
}

core::ScPrediction ReplayPredictor::predict(const core::DepthFrame& frame) {
  const auto index = recording_->predictionAt(frame.time);
  if (!index) throw Error("replay: the recording holds no prediction at t = " + std::to_string(frame.time) + " s");
  core::ScPrediction prediction = recording_->prediction(*index);
  if (!prediction.T_W_C.matrix().isApprox(frame.T_W_C.matrix(), 1e-9))
    throw Error("replay: the prediction at t = " + std::to_string(frame.time) +
                " s was made from another camera pose; the frame is not from the recorded run");
  return prediction;
}

}  // namespace scx::learning
