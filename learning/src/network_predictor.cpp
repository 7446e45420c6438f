#include "scx/learning/network_predictor.h"

#include <cmath>

#include "scx/core/data_files.h"
#include "scx/core/error.h"

namespace scx::learning {

void NetworkOptions::check(const std::string& path) const {
  core::require(!model.empty(), path + ".model", "is required");
}

NetworkPredictor::NetworkPredictor(std::shared_ptr<ScNetwork> network) : network_(std::move(network)) {
  if (!network_) throw Error("network predictor: no network");
}

std::unique_ptr<NetworkPredictor> NetworkPredictor::fromOptions(const NetworkOptions& options,
                                                                const core::ScVolumeOptions& volume) {
  options.validate("predictor.network");
  auto network = std::make_shared<ScNetwork>(ScNetwork::load(core::findDataFile(options.model)));
  const core::ScVolumeOptions& trained = network->conventions().volume;
  if (trained.placement != volume.placement)
    throw Error(options.model + ": trained for predictor.volume.placement '" + trained.placement + "', not '" +
                volume.placement + "' (model files record no other placement yet)");
  if (trained.dims != volume.dims || std::abs(trained.voxel_size - volume.voxel_size) > 1e-9 ||
      std::abs(trained.ahead - volume.ahead) > 1e-9 || std::abs(trained.z_min - volume.z_min) > 1e-9)
    throw Error(options.model + ": incompatible model: trained for another prediction volume than predictor.volume");
  setTorchThreads(options.threads);
  return std::make_unique<NetworkPredictor>(std::move(network));
}

core::ScPrediction NetworkPredictor::predict(const core::DepthFrame& frame) { return network_->predict(frame); }

void applyCalibration(const ScNetwork& network, maps::FusionOptions& options) {
  if (!network.calibrated()) throw Error("network: the model carries no calibration (run scx calibrate)");
  // A class whose every validation prediction was occupied has p(c) = 1, an infinite update in
  // eq:fusion_occupancy; an update spanning the whole clamp range saturates the voxel the same way.
  const double range = maps::logOdds(options.clamp.y()) - maps::logOdds(options.clamp.x());
  const double saturating = std::tanh(0.5 * range);  // log((1 + p) / (1 - p)) = 2 atanh(p)
  for (int c = 1; c < core::kNumClasses; ++c)
    options.class_confidence[c] = std::min(network.classConfidence()[c], saturating);
}

}  // namespace scx::learning
