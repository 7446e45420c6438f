#pragma once
// Fusion of scene-completion predictions into the SC layer (Sec. IV-B), one strategy chosen by name:
//   occupancy      eq:fusion_occupancy: a voxel predicted free adds logit(p_f); a voxel predicted as
//                  class c adds log((1 + p(c)) / (1 - p(c))) with the calibrated class confidence
//                  p(c), so occupied detections only ever add (the paper's).
//   probabilistic  eq:fusion_incremental in log-odds (eq:fusion_logodds), the measurement being the
//                  network's occupancy probability 1 - p(empty).
//   counting       occupied and total counts; probability = occupied / total.
//   scfusion       free predictions are discarded; a voxel the sensor has not observed that is
//                  predicted occupied gets logit(0.51) added once and is marked (SCFusion, as the
//                  paper's release implements it).
//   none           every prediction overwrites the voxel with its own occupancy probability.
// The predicted class of a voxel is the argmax of its class probabilities. The fused log-odds are
// clamped to the log-odds of the configured probability bounds after every update.
#include <algorithm>
#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "scx/core/options.h"
#include "scx/core/sc_prediction.h"
#include "scx/core/semantic_class.h"
#include "scx/maps/measured_layer.h"
#include "scx/maps/sc_layer.h"

namespace scx::maps {

enum class FusionKind : uint8_t { Occupancy, Probabilistic, Counting, ScFusion, None };

// The names of the strategies, in the order of FusionKind.
const std::vector<std::string>& fusionKinds();

struct FusionOptions : core::Options<FusionOptions> {
  std::string kind = "occupancy";
  double free_probability = 0.49;
  // p(c) of eq:fusion_occupancy per class (index 0, empty, is unused): the calibration table of the
  // paper's release, with the paper's own values for floor (0.41), sofa (0.56) and furniture (0.30).
  // Read from YAML as a mapping by class name, e.g. {sofa: 0.6, wall: 0.35}.
  std::array<double, core::kNumClasses> class_confidence{0.0,    0.2248, 0.41,   0.3609, 0.0,  0.3199,
                                                         0.4557, 0.56,   0.3123, 0.0,    0.30, 0.33};
  double scfusion_probability = 0.51;
  Eigen::Vector2d clamp{0.12, 0.97};

  template <class V>
  void fields(V& v) {
    using core::Range;
    v.choice("kind", kind, fusionKinds(), "how completions are fused into the SC layer");
    v.number("free_probability", free_probability, Range::open(0, 1), "", "p_f of eq:fusion_occupancy");
    v.section("class_confidence", [this](auto& classes) {
      for (int c = 1; c < core::kNumClasses; ++c)
        classes.number(core::className(c).c_str(), class_confidence[c], Range::closedOpen(0, 1), "",
                       "p(c) of eq:fusion_occupancy");
    });
    v.number("scfusion_probability", scfusion_probability, Range::open(0, 1), "",
             "added once per marked voxel by `scfusion`");
    v.value("clamp", clamp, "", "probability bounds [min, max] of the fused log-odds, 0 < min < 0.5 < max < 1");
  }
  void check(const std::string& path) const;
};

class FusionStrategy {
 public:
  // Validates the options (throws scx::Error naming the field).
  explicit FusionStrategy(const FusionOptions& options);

  FusionKind kind() const { return kind_; }
  const std::string& name() const;
  float minLogOdds() const { return min_log_odds_; }
  float maxLogOdds() const { return max_log_odds_; }

  // Fuses every voxel of the prediction that holds one, allocating blocks as needed. `measured` is
  // consulted by `scfusion` only (nullptr: the sensor has observed nothing).
  void fuse(const core::ScPrediction& prediction, ScLayer& layer, const MeasuredLayer* measured = nullptr) const;
  // One voxel's update by a prediction of class `label` with occupancy probability `occupancy`;
  // `observed`: the sensor has observed the voxel (read by `scfusion` only).
  void update(ScVoxel& voxel, int label, float occupancy, bool observed) const;

  // Ground truth as the SC layer (Sec. VI-F): sets every voxel of the prediction that holds one to
  // the clamp bound of its argmax class (occupied -> max, empty -> min), bypassing fusion. This is
  // how oracle predictions are written, since strategies like `occupancy` ignore the input
  // probability.
  void writeAtClampBounds(const core::ScPrediction& prediction, ScLayer& layer) const;

 private:
  struct VoxelRow;
  // The strategy resolved at compile time, so that the per-voxel loop has no dispatch in it.
  template <FusionKind kKind>
  void updateRow(VoxelRow& row) const;
  float clampLogOdds(float l) const { return std::min(std::max(l, min_log_odds_), max_log_odds_); }

  FusionKind kind_;
  float min_log_odds_;
  float max_log_odds_;
  std::array<float, core::kNumClasses> class_increment_;  // eq:fusion_occupancy; [0] is logit(p_f)
  float scfusion_increment_;
};

}  // namespace scx::maps
