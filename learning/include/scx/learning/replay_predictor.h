#pragma once
// Predictions recorded along an earlier run (learning/recording.h), returned for the frames of that
// run, so that every fusion method and map variant is fed identical input (Sec. VI-B).
#include <memory>
#include <string>

#include "scx/core/options.h"
#include "scx/learning/recording.h"
#include "scx/learning/sc_predictor.h"

namespace scx::learning {

struct ReplayOptions : core::Options<ReplayOptions> {
  std::string file;

  template <class V>
  void fields(V& v) {
    v.text("file", file, "the recording (scx explore --record)");
  }
  void check(const std::string& path) const;
};

class ReplayPredictor : public ScPredictor {
 public:
  explicit ReplayPredictor(std::shared_ptr<const Recording> recording);

  std::string kind() const override { return "replay"; }
  // The prediction recorded at the frame's time; throws scx::Error when there is none, or when it was
  // made from another camera pose (the frame is not from the recorded run).
  core::ScPrediction predict(const core::DepthFrame& frame) override;
  // As the recorded predictor did (an oracle's ground truth is written, not fused, again).
  bool bypassesFusion() const override { return recording_->header().bypass_fusion; }

  const Recording& recording() const { return *recording_; }

 private:
  std::shared_ptr<const Recording> recording_;
};

}  // namespace scx::learning
