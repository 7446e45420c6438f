#pragma once
// What the scene-completion network sees of one depth frame, computed without LibTorch so that it is
// testable alone (Sec. IV-A; PALNet's pixel-to-voxel projection and SSCNet's view masks):
//   pixel_voxel  for every pixel, the linear index (ScPrediction order) of the volume voxel holding its
//                back-projected point, or the spare index voxelCount() for pixels without a return or
//                whose point falls outside the volume (so they never pollute voxel 0);
//   view         the SSCNet class of every voxel: outside the frustum, observed free, observed surface,
//                occluded (in the frustum, behind the measured surface or beyond the range);
//   channels     two input planes at output resolution: the flipped TSDF within the truncation band
//                (1 on the surface, falling to 0 at the band's edge, signed: + in front, - behind) and
//                the visibility (+1 observed free, -1 occluded, 0 outside the frustum or on the surface).
#include <cstdint>
#include <vector>

#include "scx/core/depth_frame.h"
#include "scx/core/sc_prediction.h"

namespace scx::learning {

enum class ViewClass : uint8_t { OutsideFrustum = 0, ObservedFree = 1, ObservedSurface = 2, Occluded = 3 };

struct NetworkInput {
  static constexpr int kVolumeChannels = 2;

  std::vector<float> depth;          // width x height, metres / depth_scale (0 = no return)
  std::vector<int64_t> pixel_voxel;  // width x height
  std::vector<ViewClass> view;       // voxelCount()
  std::vector<float> channels;       // kVolumeChannels x voxelCount(), plane after plane
};

// Truncation of the flipped TSDF, in voxels.
constexpr double kTsdfTruncationVoxels = 3.0;

// The volume sits where volume.origin(frame) puts it. depth_scale divides the depth input.
NetworkInput makeNetworkInput(const core::DepthFrame& frame, const core::ScVolumeOptions& volume, double depth_scale);

// Only the pixel-to-voxel map (what makeNetworkInput computes first).
std::vector<int64_t> pixelToVoxel(const core::DepthFrame& frame, const core::ScVolumeOptions& volume);

// PALNet's position-aware weight of every voxel of a target volume (labels in ScPrediction order,
// 255 = ignore): 1 + 0.5 * (number of 26-neighbours inside the volume whose label differs) / 26.
std::vector<float> positionAwareWeights(const std::vector<uint8_t>& labels, const Eigen::Vector3i& dims);

// The prediction of class probabilities given plane after plane (kNumClasses x voxelCount(), as the
// network's output layout holds them) for a frame; `valid` (voxelCount(), may be empty = all valid)
// marks the voxels that hold a prediction.
core::ScPrediction predictionFromClassPlanes(const std::vector<float>& planes, const core::ScVolumeOptions& volume,
                                             const core::DepthFrame& frame, const std::vector<uint8_t>& valid);

}  // namespace scx::learning
