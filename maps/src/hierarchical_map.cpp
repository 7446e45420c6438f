#include "scx/maps/hierarchical_map.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "scx/core/error.h"

namespace scx::maps {
namespace {

const std::vector<std::string> kVariantNames = {"measured", "sc_layer", "hierarchical", "confidence", "scfusion"};

MapVariant variantNamed(const std::string& name, const std::string& path) {
  core::requireChoice(name, kVariantNames, path);
  return static_cast<MapVariant>(std::find(kVariantNames.begin(), kVariantNames.end(), name) - kVariantNames.begin());
}

// eq:confidence; at tau_c = 1 only p = 1 (resp. 0) would qualify, which no clamped voxel reaches.
float confidenceCutoff(double tau_c) {
  if (tau_c >= 1.0) return std::numeric_limits<float>::infinity();
  return static_cast<float>(std::log((1.0 + tau_c) / (1.0 - tau_c)));
}

}  // namespace

const std::vector<std::string>& mapVariants() { return kVariantNames; }

bool mapVariantNeedsOccupancy(const std::string& name) {
  return variantNamed(name, "map.view.kind") == MapVariant::ScFusion;
}

bool mapVariantAnswersMeasured(const std::string& name) {
  return variantNamed(name, "map.view.kind") != MapVariant::ScLayerOnly;
}

HierarchicalMap::HierarchicalMap(MapVariant variant, double tau_c, const MeasuredLayer* measured, const ScLayer* sc,
                                 const MeasuredOccupancy* measured_occupancy)
    : variant_(variant),
      tau_c_(tau_c),
      occupied_log_odds_(confidenceCutoff(tau_c)),
      free_log_odds_(-confidenceCutoff(tau_c)),
      measured_(measured),
      sc_(sc),
      measured_occupancy_(measured_occupancy) {
  const std::string context = "map variant '" + name() + "'";
  core::require(tau_c >= 0.0 && tau_c <= 1.0, context, "tau_c must be in [0, 1]");
  core::require(measured || variant == MapVariant::ScLayerOnly, context, "needs a measured layer");
  core::require(sc || variant == MapVariant::Measured, context, "needs an SC layer");
  core::require(measured_occupancy || variant != MapVariant::ScFusion, context,
                "needs the measured layer's occupancy probabilities (OctoMap)");
  core::require(!measured || !sc || measured->voxelSize() == sc->voxelSize(), context,
                "the measured and SC layers must share one voxel size");
}

HierarchicalMap::HierarchicalMap(const MapOptions& options, const MeasuredLayer* measured, const ScLayer* sc,
                                 const MeasuredOccupancy* measured_occupancy)
    : HierarchicalMap(variantNamed(options.kind, "map.view.kind"),
                      variantNamed(options.kind, "map.view.kind") == MapVariant::Confidence ? options.tau_c : 0.0,
                      measured, sc, measured_occupancy) {}

const std::string& HierarchicalMap::name() const { return kVariantNames[static_cast<size_t>(variant_)]; }

double HierarchicalMap::voxelSize() const { return measured_ ? measured_->voxelSize() : sc_->voxelSize(); }

MapAnswer HierarchicalMap::query(const core::VoxelIndex& v) const {
  if (variant_ == MapVariant::ScLayerOnly) return predictedAnswer(v);
  const core::VoxelState measured_state = measured_->state(v);
  switch (variant_) {
    case MapVariant::Measured:
      return measuredAnswer(v, measured_state);
    case MapVariant::ScFusion:
      return scfusionAnswer(v, measured_state);
    default:
      return measured_state != core::VoxelState::Unknown ? measuredAnswer(v, measured_state) : predictedAnswer(v);
  }
}

MapAnswer HierarchicalMap::measuredAnswer(const core::VoxelIndex& v, core::VoxelState measured_state) const {
  if (measured_state == core::VoxelState::Unknown) return {};
  double p;
  const float probability = measured_occupancy_ && measured_occupancy_->probability(v, p)
                                ? static_cast<float>(p)
                                : (measured_state == core::VoxelState::Occupied ? 1.0f : 0.0f);
  return {measured_state, core::Source::Measured, probability};
}

BlockRevisions HierarchicalMap::blockRevisions(const core::BlockIndex& b) const {
  BlockRevisions r;
  r.sc = variant_ == MapVariant::Measured ? 0 : sc_->blockRevision(b);
  r.measured = variant_ == MapVariant::ScLayerOnly ? 0
               : measured_occupancy_               ? kUntrackedRevision
                                                   : measured_->blockRevision(b);
  return r;
}

void HierarchicalMap::queryRow(const core::VoxelIndex& first, int count, MapAnswer* out) const {
  const bool layered =
      variant_ == MapVariant::ScLayerOnly || variant_ == MapVariant::Hierarchical || variant_ == MapVariant::Confidence;
  if (!layered) {
    core::VoxelIndex v = first;
    for (int k = 0; k < count; ++k, ++v.x()) out[k] = query(v);
    return;
  }
  // Measured first, then the SC layer, a stretch of a block's row (at most kBlockSize) at a time.
  core::VoxelState states[kBlockSize];
  sc_->visitRow(first, count, [&](const ScVoxel* voxels, int k, int n) {
    const core::VoxelIndex v = first + core::VoxelIndex(k, 0, 0);
    if (variant_ == MapVariant::ScLayerOnly)
      std::fill(states, states + n, core::VoxelState::Unknown);
    else
      measured_->stateRow(v, n, states);
    for (int i = 0; i < n; ++i)
      out[k + i] = states[i] != core::VoxelState::Unknown ? measuredAnswer(v + core::VoxelIndex(i, 0, 0), states[i])
                                                          : predictedAnswer(voxels ? voxels + i : nullptr);
  });
}

MapAnswer HierarchicalMap::predictedAnswer(const ScVoxel* voxel) const {
  if (!voxel || !voxel->predicted()) return {};
  const float l = voxel->log_odds;
  const core::VoxelState state = l >= occupied_log_odds_ ? core::VoxelState::Occupied
                                 : l <= free_log_odds_   ? core::VoxelState::Free
                                                         : core::VoxelState::Unknown;
  return {state, core::Source::Predicted, probabilityOf(l)};
}

MapAnswer HierarchicalMap::scfusionAnswer(const core::VoxelIndex& v, core::VoxelState measured_state) const {
  if (measured_state == core::VoxelState::Unknown) return predictedAnswer(v);
  const ScVoxel* voxel = sc_->voxel(v);
  double p;
  if (!voxel || !voxel->predicted() || !measured_occupancy_->probability(v, p))
    return measuredAnswer(v, measured_state);
  // One grid: the measurements add to the log-odds the prediction left there.
  const float l = logOdds(p) + voxel->log_odds;
  return {l >= 0.0f ? core::VoxelState::Occupied : core::VoxelState::Free, core::Source::Measured, probabilityOf(l)};
}

}  // namespace scx::maps
