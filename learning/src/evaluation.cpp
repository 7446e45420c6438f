#include "scx/learning/evaluation.h"

#include <chrono>
#include <cmath>

#include "scx/core/error.h"

namespace scx::learning {

double ScEvaluation::classIou(int c) const {
  const uint64_t denominator = class_tp[c] + class_fp[c] + class_fn[c];
  return denominator ? static_cast<double>(class_tp[c]) / static_cast<double>(denominator) : std::nan("");
}

double ScEvaluation::meanClassIou() const {
  double sum = 0.0;
  int n = 0;
  for (int c = 1; c < core::kNumClasses; ++c)
    if (!std::isnan(classIou(c))) sum += classIou(c), ++n;
  return n ? sum / n : 0.0;
}

void accumulate(ScEvaluation& e, const core::ScPrediction& p, const ScSample& s) {
  if (p.voxelCount() != s.target.size() || p.probs.size() != p.voxelCount() * core::kNumClasses)
    throw Error("evaluation: the prediction's volume does not match the sample's");
  for (size_t i = 0; i < p.voxelCount(); ++i) {
    const uint8_t truth = s.target[i];
    if (truth == core::kIgnoreLabel || !s.observable(i)) continue;
    const ViewClass view = s.view(i);
    if (view != ViewClass::Occluded && view != ViewClass::OutsideFrustum) continue;
    const int predicted = p.valid[i] ? p.argmax(i) : 0;
    const bool occluded = view == ViewClass::Occluded;
    (occluded ? e.occluded : e.outside).add(predicted != 0, truth != 0);
    if (s.inCameraRoom(i)) (occluded ? e.occluded_in_room : e.outside_in_room).add(predicted != 0, truth != 0);
    if (!occluded) continue;
    if (predicted == truth) {
      e.class_tp[truth] += 1;
    } else {
      e.class_fp[predicted] += 1;
      e.class_fn[truth] += 1;
    }
  }
  e.frames += 1;
}

ScEvaluation evaluate(ScPredictor& predictor, const ScDataset& data,
                      const std::function<void(size_t, size_t)>& progress) {
  ScEvaluation e;
  for (size_t n = 0; n < data.samples.size(); ++n) {
    const ScSample& s = data.samples[n];
    const auto start = std::chrono::steady_clock::now();
    const core::ScPrediction p = predictor.predict(s.frame);
    e.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (p.origin != data.volume.origin(s.frame) || p.dims != data.volume.dims)
      throw Error("evaluation: predictor '" + predictor.kind() + "' places its volume differently from the dataset");
    accumulate(e, p, s);
    if (progress) progress(n + 1, data.samples.size());
  }
  return e;
}

}  // namespace scx::learning
