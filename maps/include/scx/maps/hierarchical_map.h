#pragma once
// The hierarchical multi-layer map (Sec. IV-C): a read-only view over the measured layer, the SC
// layer and the confidence threshold tau_c. A voxel the sensor observed answers from the measured
// layer, so no prediction can overrule a measurement; any other voxel answers from the SC layer
// with the cut-offs of eq:confidence (occupied if l >= log((1 + tau_c) / (1 - tau_c)), free if
// l <= its negative, unknown between). A voxel no prediction ever reached answers None.
//
// The map variants of Table III, chosen by name:
//   measured      the measured layer alone
//   sc_layer      the SC layer alone (tau_c = 0)
//   hierarchical  measured first, then the SC layer at tau_c = 0
//   confidence    measured first, then the SC layer at the configured tau_c (0.1, SC-Explorer's)
//   scfusion      one occupancy grid merging the OctoMap measurements and the occupied predictions,
//                 as SCFusion does: a voxel's log-odds are the measured ones plus the SC layer's, the
//                 state splits at p = 0.5. Meant for an SC layer fused by the `scfusion` strategy.
#include <string>
#include <vector>

#include <Eigen/Core>

#include "scx/core/options.h"
#include "scx/core/voxel_index.h"
#include "scx/core/voxel_state.h"
#include "scx/maps/measured_layer.h"
#include "scx/maps/sc_layer.h"

namespace scx::maps {

enum class MapVariant : uint8_t { Measured, ScLayerOnly, Hierarchical, Confidence, ScFusion };

// The names of the variants, in the order of MapVariant.
const std::vector<std::string>& mapVariants();
// Whether the variant reads MeasuredLayer::occupancy() (the `scfusion` merge).
bool mapVariantNeedsOccupancy(const std::string& name);
// Whether the variant answers the voxels the sensor observed as measured (all but sc_layer).
bool mapVariantAnswersMeasured(const std::string& name);

// Occupancy probabilities of a measured layer that keeps them (the OctoMap layer, whose
// OctomapLayer::probability has this signature), which the `scfusion` variant merges with the SC
// layer's log-odds. Returns false where the voxel holds no measurement.
class MeasuredOccupancy {
 public:
  virtual ~MeasuredOccupancy() = default;
  virtual bool probability(const core::VoxelIndex& v, double& p) const = 0;
};

struct MapOptions : core::Options<MapOptions> {
  std::string kind = "confidence";
  double tau_c = 0.1;

  template <class V>
  void fields(V& v) {
    v.choice("kind", kind, mapVariants(), "the map view the planner reads");
    v.number("tau_c", tau_c, core::Range::closed(0, 1), "", "the `confidence` view's threshold (eq:confidence)");
  }
};

struct MapAnswer {
  core::VoxelState state = core::VoxelState::Unknown;
  // Measured: the sensor observed the voxel. Predicted: a prediction reached it (its state may still
  // be Unknown below the confidence cut-offs). None: neither.
  core::Source source = core::Source::None;
  // Occupancy probability: the fused SC probability, the measured one where the layer keeps it,
  // else 1 for measured occupied, 0 for measured free, 0.5 without information.
  float probability = 0.5f;
};

// The revisions (layer.h) of the measured and SC blocks a block's answers are made of: equal
// revisions, equal answers for every voxel of the block.
struct BlockRevisions {
  uint64_t measured = kUntrackedRevision, sc = kUntrackedRevision;
  bool tracked() const { return measured != kUntrackedRevision && sc != kUntrackedRevision; }
  bool operator==(const BlockRevisions& o) const { return measured == o.measured && sc == o.sc; }
};

class HierarchicalMap {
 public:
  // The variant's layers must be given: measured for all but sc_layer, sc for all but measured,
  // measured_occupancy for scfusion; throws scx::Error otherwise. The layers must outlive the view.
  HierarchicalMap(MapVariant variant, double tau_c, const MeasuredLayer* measured, const ScLayer* sc,
                  const MeasuredOccupancy* measured_occupancy = nullptr);
  // The variant named by options.kind.
  HierarchicalMap(const MapOptions& options, const MeasuredLayer* measured, const ScLayer* sc,
                  const MeasuredOccupancy* measured_occupancy = nullptr);

  MapVariant variant() const { return variant_; }
  const std::string& name() const;
  double tauC() const { return tau_c_; }
  // The cut-offs l_o and l_f of eq:confidence (+-infinity at tau_c = 1).
  float occupiedLogOdds() const { return occupied_log_odds_; }
  float freeLogOdds() const { return free_log_odds_; }
  double voxelSize() const;

  MapAnswer query(const core::VoxelIndex& v) const;
  MapAnswer queryAt(const Eigen::Vector3d& p) const { return query(core::voxelIndex(p, voxelSize())); }
  // query() of the `count` voxels first, first + x, ... into out, reading each layer once per block.
  void queryRow(const core::VoxelIndex& first, int count, MapAnswer* out) const;
  core::VoxelState state(const core::VoxelIndex& v) const { return query(v).state; }
  // Untracked where a layer the variant reads keeps no revisions (OctoMap, a measured occupancy).
  BlockRevisions blockRevisions(const core::BlockIndex& b) const;

 private:
  MapAnswer measuredAnswer(const core::VoxelIndex& v, core::VoxelState measured_state) const;
  MapAnswer predictedAnswer(const core::VoxelIndex& v) const { return predictedAnswer(sc_->voxel(v)); }
  MapAnswer predictedAnswer(const ScVoxel* voxel) const;
  MapAnswer scfusionAnswer(const core::VoxelIndex& v, core::VoxelState measured_state) const;

  MapVariant variant_;
  double tau_c_;
  float occupied_log_odds_;
  float free_log_odds_;
  const MeasuredLayer* measured_;
  const ScLayer* sc_;
  const MeasuredOccupancy* measured_occupancy_;
};

}  // namespace scx::maps
