#pragma once
// One scene completion: a world-axis-aligned, floor-anchored box of voxels on the map grid holding 12
// class probabilities each (README, Architecture). Memory order x fastest, then y, then z; the class
// index is innermost: probs[linear * kNumClasses + c].
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "scx/core/depth_frame.h"
#include "scx/core/options.h"
#include "scx/core/semantic_class.h"
#include "scx/core/shared_defaults.h"
#include "scx/core/voxel_index.h"

namespace scx::core {

// Where the prediction volume sits for a depth frame. Its bottom is at z_min; horizontally
// (`placement`):
//   ahead       scx's: centred `ahead` metres ahead of the camera along its heading; the shipped
//               network is trained for it, so it stays the default until a network is trained for
//               another placement
//   points_min  the release's: its minimum corner at the minimum corner of the frame's back-projected
//               returns (ssc_network's get_origin_from_depth_image), so that the volume extends from
//               the seen points away from the world's minimum corner
// Both snap the minimum corner to the map grid. The volume lies on the map's grid: its voxel size is
// the measured layer's (a scenario sets it from map.measured.voxel_size), not an option of its own.
struct ScVolumeOptions : Options<ScVolumeOptions> {
  Eigen::Vector3i dims{60, 60, 36};
  double voxel_size = kVoxelSize;
  std::string placement = "ahead";
  double ahead = 2.4;
  double z_min = -0.05;

  static const std::vector<std::string>& placements();
  template <class V>
  void fields(V& v) {
    v.value("dims", dims, "voxels", "[x, y, z], each in 1..512");
    v.removed("voxel_size", "is map.measured.voxel_size now (the SC volume lies on the map's grid)");
    v.choice("placement", placement, placements(), "where the volume sits for a frame");
    v.number("ahead", ahead, Range::any(), "m", "(ahead) horizontal distance of its centre ahead of the camera");
    v.number("z_min", z_min, Range::any(), "m", "nominal bottom, snapped to the grid (floor at z = 0)");
  }
  void check(const std::string& path) const;
  // Origin (minimum voxel index) of the volume for a frame.
  VoxelIndex origin(const DepthFrame& frame) const;
  // The same from the camera pose alone: placement `ahead` only (scx::Error naming
  // predictor.volume.placement otherwise).
  VoxelIndex origin(const Eigen::Isometry3d& T_W_C) const;
  size_t voxelCount() const { return static_cast<size_t>(dims.x()) * dims.y() * dims.z(); }
};

struct ScPrediction {
  double time = 0.0;
  Eigen::Isometry3d T_W_C = Eigen::Isometry3d::Identity();
  double voxel_size = kVoxelSize;
  VoxelIndex origin = VoxelIndex::Zero();
  Eigen::Vector3i dims{60, 60, 36};
  std::vector<float> probs;    // voxelCount() x kNumClasses
  std::vector<uint8_t> valid;  // 0 = no prediction (outside the world's bounds)

  // No prediction yet, placed for the frame (its pose and time).
  static ScPrediction empty(const ScVolumeOptions& options, const DepthFrame& frame);

  size_t voxelCount() const { return static_cast<size_t>(dims.x()) * dims.y() * dims.z(); }
  size_t linear(int x, int y, int z) const {
    return static_cast<size_t>(x) + static_cast<size_t>(dims.x()) * (y + static_cast<size_t>(dims.y()) * z);
  }
  VoxelIndex voxelAt(size_t linear) const;
  const float* classProbs(size_t linear) const { return &probs[linear * kNumClasses]; }
  float* classProbs(size_t linear) { return &probs[linear * kNumClasses]; }
  // Most probable class and the occupancy probability 1 - p(empty).
  int argmax(size_t linear) const;
  float occupancy(size_t linear) const { return 1.0f - probs[linear * kNumClasses]; }
};

}  // namespace scx::core
