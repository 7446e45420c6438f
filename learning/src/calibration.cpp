#include "scx/learning/calibration.h"

#include <algorithm>
#include <cmath>

#include "scx/core/error.h"

namespace scx::learning {

std::array<double, core::kNumClasses> Calibration::confidence() const {
  std::array<double, core::kNumClasses> p{};
  for (int c = 0; c < core::kNumClasses; ++c)
    p[c] = predicted[c] ? static_cast<double>(occupied[c]) / static_cast<double>(predicted[c]) : 0.0;
  return p;
}

std::vector<double> biasGrid() {
  std::vector<double> grid;
  for (int k = 0; k <= 16; ++k) grid.push_back(0.25 * k);
  return grid;
}

double BiasSearch::best() const {
  size_t best = 0;
  for (size_t k = 1; k < biases.size(); ++k)
    if (counts[k].iou() > counts[best].iou()) best = k;
  return biases[best];
}

void accumulateBiasSearch(BiasSearch& search, const std::vector<float>& planes, const ScSample& sample) {
  const size_t n = sample.target.size();
  if (planes.size() != n * core::kNumClasses) throw Error("calibration: the class planes do not match the sample");
  for (size_t i = 0; i < n; ++i) {
    const uint8_t truth = sample.target[i];
    const ViewClass view = sample.view(i);
    if (truth == core::kIgnoreLabel || !sample.observable(i) ||
        (view != ViewClass::Occluded && view != ViewClass::OutsideFrustum))
      continue;
    float best_occupied = 0.0f;
    for (int c = 1; c < core::kNumClasses; ++c) best_occupied = std::max(best_occupied, planes[c * n + i]);
    // Predicted occupied under bias b iff p(empty) e^b < max_c p(c).
    const double margin = std::log(std::max(planes[i], 1e-30f)) - std::log(std::max(best_occupied, 1e-30f));
    for (size_t k = 0; k < search.biases.size(); ++k) {
      const bool occupied = margin + search.biases[k] < 0.0;
      search.counts[k].add(occupied, truth != 0);
      if (sample.inCameraRoom(i)) search.counts_in_room[k].add(occupied, truth != 0);
    }
  }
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
