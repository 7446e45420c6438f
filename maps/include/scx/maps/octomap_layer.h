#pragma once
// The measured layer as a probabilistic occupancy octree (octomap::OcTree), as the SCFusion baseline
// keeps it: rays of a frame are inserted exactly (insertPointCloud, not discretized), with OctoMap's
// usual hit/miss probabilities and clamping.
#include <memory>
#include <string>

#include "scx/core/options.h"
#include "scx/core/shared_defaults.h"
#include "scx/maps/hierarchical_map.h"
#include "scx/maps/measured_layer.h"

namespace octomap {
class OcTree;
class OcTreeNode;
}  // namespace octomap

namespace scx::maps {

struct OctomapLayerOptions : core::Options<OctomapLayerOptions> {
  double prob_hit = 0.7;
  double prob_miss = 0.4;
  double clamping_min = 0.1192;
  double clamping_max = 0.971;
  double occupancy_threshold = 0.5;
  double max_range = core::kSensorRange;

  template <class V>
  void fields(V& v) {
    using core::Range;
    v.number("prob_hit", prob_hit, Range::open(0.5, 1), "", "occupancy probability of a hit");
    v.number("prob_miss", prob_miss, Range::open(0, 0.5), "", "occupancy probability of a pass");
    v.number("clamping_min", clamping_min, Range::open(0, 0.5), "", "lowest occupancy probability");
    v.number("clamping_max", clamping_max, Range::open(0.5, 1), "", "highest occupancy probability");
    v.number("occupancy_threshold", occupancy_threshold, Range::open(0, 1), "",
             "occupied above it (between clamping_min and clamping_max)");
    v.number("max_range", max_range, Range::positive(), "m",
             "along the ray; longer rays and rays without return only free space");
  }
  void check(const std::string& path) const;
};

class OctomapLayer final : public MeasuredLayer, public MeasuredOccupancy {
 public:
  static constexpr const char* kVoxelType = "octomap";

  OctomapLayer(double voxel_size, const OctomapLayerOptions& options);
  ~OctomapLayer() override;
  static std::unique_ptr<OctomapLayer> load(const std::string& path, double voxel_size,
                                            const OctomapLayerOptions& options);

  std::string kind() const override { return "octomap"; }
  double voxelSize() const override { return voxel_size_; }
  void integrate(const core::DepthFrame& frame) override;
  // Unknown where the tree has no node; Occupied at or above the occupancy threshold; else Free.
  core::VoxelState state(const core::VoxelIndex& v) const override;
  // The tree searched directly per voxel, without a virtual call or a state per voxel.
  void observedRow(const core::VoxelIndex& first, int count, uint8_t* out) const override;
  void save(const std::string& path) const override;

  // Occupancy probability at voxel v; false where unknown.
  bool probability(const core::VoxelIndex& v, double& p) const override;
  const MeasuredOccupancy* occupancy() const override { return this; }
  const octomap::OcTree& tree() const { return *tree_; }

 private:
  const octomap::OcTreeNode* find(const core::VoxelIndex& v) const;

  double voxel_size_;
  OctomapLayerOptions options_;
  std::unique_ptr<octomap::OcTree> tree_;
};

}  // namespace scx::maps
