#pragma once
// What the planner knows of the world, as a dense snapshot over the planning bounds: per voxel the
// hierarchical map's answer (state, source, probability) and the ESDF distance of the measured
// layer. Gains, ray casting and collision checks read this grid by index instead of hashing into the
// layers for every voxel of every ray; the mission refreshes it after each map update (only around
// the robot, where the sensor and the predictions can have changed anything). A refresh from the map
// skips the blocks (of the layers' 16^3 grid) that it refreshed whole last time and whose layer
// blocks kept their revisions since (layer.h): they hold the answers it would write.
//
// Readers that cache what they computed from the snapshot ask changes() what changed since
// (map_changes.h): each refresh compares the answers it writes with those the snapshot held.
//
// Two sources fill it:
//   fromMap       the hierarchical map (every planner of the paper) and, optionally, the ESDF
//   fromGroundTruth  the oracle (Sec. VI-G): occupancy from the GroundTruthGrid, source Measured
//                 where the hierarchical map has measured the voxel, Predicted for the observable
//                 voxels not yet measured, None (state Unknown) for free space that is not observable
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "scx/core/ground_truth_grid.h"
#include "scx/core/options.h"
#include "scx/core/voxel_index.h"
#include "scx/core/voxel_state.h"
#include "scx/maps/esdf.h"
#include "scx/maps/hierarchical_map.h"
#include "scx/planners/map_changes.h"

namespace scx::planners {

// The axis-aligned box the planner samples in and sees in; everything outside is blocked and counts
// no gain.
struct PlanningBounds : core::Options<PlanningBounds> {
  Eigen::Vector3d min{-1.0, -1.0, 0.0};
  Eigen::Vector3d max{13.0, 11.0, 3.0};

  template <class V>
  void fields(V& v) {
    v.value("min", min, "m", "lowest corner of the planned volume (absent: the world's bounds)");
    v.value("max", max, "m", "highest corner, above min on every axis");
  }
  void check(const std::string& path) const;
  Eigen::AlignedBox3d box() const { return {min, max}; }
};

// A voxel's answer as a VoxelCode (map_changes.h).
inline VoxelCode voxelCode(core::VoxelState state, core::Source source) {
  return static_cast<VoxelCode>(static_cast<uint8_t>(state) | (static_cast<uint8_t>(source) << 2));
}
inline core::VoxelState codeState(VoxelCode c) { return static_cast<core::VoxelState>(c & 3); }
inline core::Source codeSource(VoxelCode c) { return static_cast<core::Source>((c >> 2) & 3); }

// Where the mission's map lives; the planner reads it through PlanningMap only.
struct MapView {
  const maps::HierarchicalMap* map = nullptr;           // required
  const maps::Esdf* esdf = nullptr;                     // optional: the measured layer's ESDF
  const core::GroundTruthGrid* ground_truth = nullptr;  // the oracle planner's knowledge
  // Changes whenever the map changed (e.g. the number of integrated frames); the planner refreshes
  // its snapshot when it differs from the last one it saw.
  uint64_t revision = 0;
};

class PlanningMap {
 public:
  static constexpr float kNoDistance = std::numeric_limits<float>::infinity();

  PlanningMap(const PlanningBounds& bounds, double voxel_size);

  // Refreshes the voxels whose centres lie within `radius` of `center` (all voxels for an infinite
  // radius) from the hierarchical map and the ESDF.
  void updateFromMap(const maps::HierarchicalMap& map, const maps::Esdf* esdf, const Eigen::Vector3d& center,
                     double radius = std::numeric_limits<double>::infinity());
  // The same for the oracle (see above); `map` tells which voxels are measured already.
  void updateFromGroundTruth(const core::GroundTruthGrid& truth, const maps::HierarchicalMap& map,
                             const Eigen::Vector3d& center, double radius = std::numeric_limits<double>::infinity());

  double voxelSize() const { return voxel_size_; }
  const PlanningBounds& bounds() const { return bounds_; }
  // The grid covers the voxels whose index lies in [origin, origin + dims).
  const core::VoxelIndex& origin() const { return origin_; }
  const Eigen::Vector3i& dims() const { return dims_; }
  size_t size() const { return codes_.size(); }

  bool contains(const core::VoxelIndex& v) const {
    const core::VoxelIndex l = v - origin_;
    return l.x() >= 0 && l.y() >= 0 && l.z() >= 0 && l.x() < dims_.x() && l.y() < dims_.y() && l.z() < dims_.z();
  }
  bool containsPoint(const Eigen::Vector3d& p) const { return bounds_.box().contains(p) && contains(index(p)); }
  core::VoxelIndex index(const Eigen::Vector3d& p) const { return core::voxelIndex(p, voxel_size_); }
  size_t linear(const core::VoxelIndex& v) const {
    const core::VoxelIndex l = v - origin_;
    return static_cast<size_t>(l.x()) + stride_y_ * static_cast<size_t>(l.y()) + stride_z_ * static_cast<size_t>(l.z());
  }
  core::VoxelIndex voxelAt(size_t linear) const;
  size_t strideY() const { return stride_y_; }
  size_t strideZ() const { return stride_z_; }

  VoxelCode code(size_t i) const { return codes_[i]; }
  float probability(size_t i) const { return probability_[i]; }
  // ESDF distance [m]; kNoDistance where the ESDF holds none (unobserved, or no ESDF given).
  float distance(size_t i) const { return distance_[i]; }
  const VoxelCode* codes() const { return codes_.data(); }
  const float* probabilities() const { return probability_.data(); }

  // Sets one voxel by hand (tests build maps this way).
  void set(const core::VoxelIndex& v, core::VoxelState state, core::Source source, float probability,
           float distance = kNoDistance);

  // Where and when answers changed; its revision grows at each refresh or set() that changes one.
  const MapChanges& changes() const { return changes_; }
  uint64_t revision() const { return changes_.revision(); }

 private:
  // The revisions a block of the snapshot was refreshed from (untracked: it must be refreshed).
  struct Revisions {
    maps::BlockRevisions map;
    uint64_t esdf = maps::kUntrackedRevision;
    bool tracked() const { return map.tracked() && esdf != maps::kUntrackedRevision; }
    bool operator==(const Revisions& o) const { return map == o.map && esdf == o.esdf; }
  };
  // Calls answer_row(first voxel, count, codes, probabilities, distances) for each stretch of a
  // block's row of voxels whose centres lie within `radius` of `center`, but not in the blocks last
  // refreshed whole (every voxel within the sphere then) from the revisions_of(block) they have now.
  template <class RevisionsOf, class AnswerRow>
  void update(const Eigen::Vector3d& center, double radius, RevisionsOf&& revisions_of, AnswerRow&& answer_row);
  Revisions& refreshed(const core::BlockIndex& b);
  // Writes the new answers of the `count` voxels of a row from `first` (within one block), with
  // their changes.
  void write(const core::VoxelIndex& first, int count, const VoxelCode* codes, const float* probabilities,
             const float* distances);

  PlanningBounds bounds_;
  double voxel_size_;
  core::VoxelIndex origin_;
  Eigen::Vector3i dims_;
  size_t stride_y_ = 0, stride_z_ = 0;
  std::vector<VoxelCode> codes_;
  std::vector<float> probability_;
  std::vector<float> distance_;
  core::BlockIndex first_block_;  // the blocks the grid overlaps, [first_block_, + block_dims_)
  Eigen::Vector3i block_dims_;
  std::vector<Revisions> refreshed_;
  MapChanges changes_;
};

}  // namespace scx::planners
