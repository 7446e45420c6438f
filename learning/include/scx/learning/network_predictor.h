#pragma once
// The `network` predictor: the trained scene-completion network (learning/sc_network.h) on every
// depth frame. Its model file carries the calibrated class confidences p(c) of eq:fusion_occupancy;
// applyCalibration hands them to the `occupancy` fusion strategy.
#include <array>
#include <memory>
#include <string>

#include "scx/core/options.h"
#include "scx/core/sc_prediction.h"
#include "scx/learning/sc_network.h"
#include "scx/learning/sc_predictor.h"
#include "scx/maps/fusion_strategy.h"

namespace scx::learning {

// The `predictor.network` section of a scenario file.
struct NetworkOptions : core::Options<NetworkOptions> {
  std::string model = "learning/models/scx_sc_net.scxnet";  // the shipped network
  int threads = 1;                                          // 2 is slower on a shared 2-core machine

  template <class V>
  void fields(V& v) {
    v.text("model", model, "the network's file (found as scx finds its data files)");
    v.number("threads", threads, core::Range::closed(1, 256), "", "LibTorch intra-op threads");
  }
  void check(const std::string& path) const;
};

class NetworkPredictor : public ScPredictor {
 public:
  explicit NetworkPredictor(std::shared_ptr<ScNetwork> network);
  // Loads options.model (scx::Error naming the file when missing, truncated or incompatible), sets the
  // thread count and checks that the model's volume is `volume`.
  static std::unique_ptr<NetworkPredictor> fromOptions(const NetworkOptions& options,
                                                       const core::ScVolumeOptions& volume);

  std::string kind() const override { return "network"; }
  core::ScPrediction predict(const core::DepthFrame& frame) override;

  const ScNetwork& network() const { return *network_; }
  void calibrateFusion(maps::FusionOptions& options) const override;

 private:
  std::shared_ptr<ScNetwork> network_;
};

// Sets options.class_confidence to the model's calibrated p(c) (classes 1..11; index 0 is unused by
// fusion). Throws scx::Error when the model was never calibrated.
void applyCalibration(const ScNetwork& network, maps::FusionOptions& options);

inline void NetworkPredictor::calibrateFusion(maps::FusionOptions& options) const {
  applyCalibration(*network_, options);
}

}  // namespace scx::learning
