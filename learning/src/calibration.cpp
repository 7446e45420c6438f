#include "scx/learning/calibration.h"

#include "scx/core/error.h"

namespace scx::learning {

std::array<double, core::kNumClasses> Calibration::confidence() const {
  std::array<double, core::kNumClasses> p{};
  for (int c = 0; c < core::kNumClasses; ++c)
    p[c] = predicted[c] ? static_cast<double>(occupied[c]) / static_cast<double>(predicted[c]) : 0.0;
  return p;
}

void accumulateCalibration(Calibration& calibration, const core::ScPrediction& prediction, const ScSample& sample) {
  if (prediction.voxelCount() != sample.target.size())
    throw Error("calibration: the prediction's volume does not match the sample's");
  for (size_t i = 0; i < prediction.voxelCount(); ++i) {
    const uint8_t truth = sample.target[i];
    if (truth == core::kIgnoreLabel || !sample.observable(i) || sample.view(i) == ViewClass::ObservedFree ||
        !prediction.valid[i])
      continue;
    const int c = prediction.argmax(i);
    calibration.predicted[c] += 1;
    calibration.occupied[c] += truth != 0;
  }
}

Calibration calibrate(ScPredictor& predictor, const ScDataset& data) {
  Calibration calibration;
  for (const auto& s : data.samples) accumulateCalibration(calibration, predictor.predict(s.frame), s);
  return calibration;
}

}  // namespace scx::learning
