#include "scx/maps/fusion_strategy.h"

#include <cmath>
#include <limits>

#include "scx/core/error.h"

namespace scx::maps {
namespace {

// The one table of strategy names (FusionKind order).
const std::vector<std::string> kFusionNames = {"occupancy", "probabilistic", "counting", "scfusion", "none"};

// Predicted probabilities of exactly 0 or 1 (the oracle's) would have infinite log-odds; limiting
// them this close to 0 and 1 keeps the arithmetic finite while the clamp still reaches its bounds.
constexpr float kMeasurementLimit = 1e-6f;

float measurementLogOdds(float p) {
  p = std::min(std::max(p, kMeasurementLimit), 1.0f - kMeasurementLimit);
  return std::log(p / (1.0f - p));
}

// Visits every voxel of the prediction that holds one, block by block so that each block is looked
// up (and allocated) once: visit(voxel, linear index in the prediction, global voxel index).
template <class Visit>
void forEachPredictedVoxel(const core::ScPrediction& prediction, ScLayer& layer, Visit&& visit) {
  const core::VoxelIndex lo = prediction.origin;
  const core::VoxelIndex hi = prediction.origin + prediction.dims - core::VoxelIndex::Ones();
  const core::BlockIndex block_lo = core::blockIndex(lo, kBlockSize);
  const core::BlockIndex block_hi = core::blockIndex(hi, kBlockSize);
  for (int bz = block_lo.z(); bz <= block_hi.z(); ++bz)
    for (int by = block_lo.y(); by <= block_hi.y(); ++by)
      for (int bx = block_lo.x(); bx <= block_hi.x(); ++bx) {
        const core::BlockIndex b(bx, by, bz);
        const core::VoxelIndex first = b * kBlockSize;
        const core::VoxelIndex from = first.cwiseMax(lo);
        const core::VoxelIndex to = (first + core::VoxelIndex::Constant(kBlockSize - 1)).cwiseMin(hi);
        ScLayer::BlockType* block = nullptr;  // allocated at its first predicted voxel
        for (int z = from.z(); z <= to.z(); ++z)
          for (int y = from.y(); y <= to.y(); ++y) {
            const size_t row = prediction.linear(from.x() - lo.x(), y - lo.y(), z - lo.z());
            const int block_row = ScLayer::BlockType::linear({from.x() - first.x(), y - first.y(), z - first.z()});
            for (int dx = 0; dx <= to.x() - from.x(); ++dx) {
              if (!prediction.valid[row + dx]) continue;
              if (!block) block = &layer.allocateBlock(b);
              visit(block->voxel(block_row + dx), row + dx, core::VoxelIndex(from.x() + dx, y, z));
            }
          }
        if (block) block->updated = true;
      }
}

void countPrediction(ScVoxel& voxel, bool occupied) {
  if (voxel.predictions == std::numeric_limits<uint16_t>::max()) return;  // keeps the ratio
  ++voxel.predictions;
  voxel.occupied += occupied ? 1 : 0;
}

}  // namespace

const std::vector<std::string>& fusionKinds() { return kFusionNames; }

void FusionOptions::read(core::ConfigNode node) {
  node.getChoice("kind", kind, kFusionNames);
  node.get("free_probability", free_probability);
  core::ConfigNode classes = node.child("class_confidence");
  for (int c = 1; c < core::kNumClasses; ++c) classes.get(core::className(c), class_confidence[c]);
  classes.finish();
  node.get("scfusion_probability", scfusion_probability);
  node.get("clamp", clamp);
  node.finish();
}

void FusionOptions::validate(const std::string& path) const {
  std::string names;
  bool known = false;
  for (const auto& n : kFusionNames) {
    names += (names.empty() ? "" : ", ") + n;
    known = known || n == kind;
  }
  core::require(known, path + ".kind", "unknown value '" + kind + "'; expected one of " + names);
  core::require(free_probability > 0.0 && free_probability < 1.0, path + ".free_probability",
                "must be in (0, 1)");
  for (int c = 1; c < core::kNumClasses; ++c)
    core::require(class_confidence[c] >= 0.0 && class_confidence[c] < 1.0,
                  path + ".class_confidence." + core::className(c), "must be in [0, 1)");
  core::require(scfusion_probability > 0.0 && scfusion_probability < 1.0, path + ".scfusion_probability",
                "must be in (0, 1)");
  core::require(clamp.x() > 0.0 && clamp.x() < 0.5 && clamp.y() > 0.5 && clamp.y() < 1.0, path + ".clamp",
                "must be [min, max] with 0 < min < 0.5 < max < 1");
}

FusionStrategy::FusionStrategy(const FusionOptions& options) {
  options.validate("fusion");
  size_t k = 0;
  while (kFusionNames[k] != options.kind) ++k;
  kind_ = static_cast<FusionKind>(k);
  min_log_odds_ = logOdds(options.clamp.x());
  max_log_odds_ = logOdds(options.clamp.y());
  free_increment_ = logOdds(options.free_probability);
  class_increment_[0] = free_increment_;
  for (int c = 1; c < core::kNumClasses; ++c) {
    const double p = options.class_confidence[c];
    class_increment_[c] = static_cast<float>(std::log((1.0 + p) / (1.0 - p)));
  }
  scfusion_increment_ = logOdds(options.scfusion_probability);
}

const std::string& FusionStrategy::name() const { return kFusionNames[static_cast<size_t>(kind_)]; }

void FusionStrategy::update(ScVoxel& voxel, int label, float occupancy, bool observed) const {
  const bool occupied = label != 0;
  switch (kind_) {
    case FusionKind::Occupancy:
      voxel.log_odds = clampLogOdds(voxel.log_odds + class_increment_[label]);
      break;
    case FusionKind::Probabilistic:
      voxel.log_odds = clampLogOdds(voxel.log_odds + measurementLogOdds(occupancy));
      break;
    case FusionKind::Counting:
      countPrediction(voxel, occupied);
      voxel.log_odds = clampLogOdds(measurementLogOdds(static_cast<float>(voxel.occupied) / voxel.predictions));
      return;
    case FusionKind::ScFusion:
      if (!occupied || observed || voxel.predicted()) return;
      voxel.log_odds = clampLogOdds(voxel.log_odds + scfusion_increment_);
      break;
    case FusionKind::None:
      voxel.log_odds = clampLogOdds(measurementLogOdds(occupancy));
      break;
  }
  countPrediction(voxel, occupied);
}

void FusionStrategy::fuse(const core::ScPrediction& prediction, ScLayer& layer,
                          const MeasuredLayer* measured) const {
  const bool scfusion = kind_ == FusionKind::ScFusion;
  forEachPredictedVoxel(prediction, layer, [&](ScVoxel& voxel, size_t i, const core::VoxelIndex& v) {
    const int label = prediction.argmax(i);
    // Only scfusion asks the sensor, and only where its answer can matter (a costly look-up).
    const bool observed = scfusion && label != 0 && !voxel.predicted() && measured && measured->observed(v);
    update(voxel, label, prediction.occupancy(i), observed);
  });
}

void FusionStrategy::writeAtClampBounds(const core::ScPrediction& prediction, ScLayer& layer) const {
  forEachPredictedVoxel(prediction, layer, [&](ScVoxel& voxel, size_t i, const core::VoxelIndex&) {
    const bool occupied = prediction.argmax(i) != 0;
    voxel.log_odds = occupied ? max_log_odds_ : min_log_odds_;
    countPrediction(voxel, occupied);
  });
}

}  // namespace scx::maps
