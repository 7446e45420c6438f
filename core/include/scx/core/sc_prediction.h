#pragma once
// One scene completion: a world-axis-aligned, floor-anchored box of voxels on the map grid holding 12
// class probabilities each (../shared/DESIGN.md). Memory order x fastest, then y, then z; the class
// index is innermost: probs[linear * kNumClasses + c].
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "scx/core/depth_frame.h"
#include "scx/core/semantic_class.h"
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
// Both snap the minimum corner to the map grid.
struct ScVolumeOptions {
  Eigen::Vector3i dims{60, 60, 36};
  double voxel_size = 0.08;
  std::string placement = "ahead";  // one of placements()
  double ahead = 2.4;     // [m] (ahead) horizontal distance of the volume's centre ahead of the camera
  double z_min = -0.05;   // [m] nominal bottom, snapped to the grid (floor at z = 0)

  static const std::vector<std::string>& placements();
  // Origin (minimum voxel index) of the volume for a frame.
  VoxelIndex origin(const DepthFrame& frame) const;
  // The same from the camera pose alone: placement `ahead` only (scx::Error naming
  // predictor.volume.placement otherwise).
  VoxelIndex origin(const Eigen::Isometry3d& T_W_C) const;
  size_t voxelCount() const { return static_cast<size_t>(dims.x()) * dims.y() * dims.z(); }
  void validate(const std::string& path) const;
};

struct ScPrediction {
  double time = 0.0;
  Eigen::Isometry3d T_W_C = Eigen::Isometry3d::Identity();
  double voxel_size = 0.08;
  VoxelIndex origin = VoxelIndex::Zero();
  Eigen::Vector3i dims{60, 60, 36};
  std::vector<float> probs;     // voxelCount() x kNumClasses
  std::vector<uint8_t> valid;   // 0 = no prediction (outside the world's bounds)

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
