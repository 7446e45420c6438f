#include "scx/maps/measured_layer.h"

#include "scx/core/voxel_sphere.h"

namespace scx::maps {

void MeasuredLayer::observedRow(const core::VoxelIndex& first, int count, uint8_t* out) const {
  core::VoxelIndex v = first;
  for (int k = 0; k < count; ++k, ++v.x()) out[k] = observed(v);
}

void MeasuredLayer::stateRow(const core::VoxelIndex& first, int count, core::VoxelState* out) const {
  core::VoxelIndex v = first;
  for (int k = 0; k < count; ++k, ++v.x()) out[k] = state(v);
}

bool MeasuredLayer::isSphereFree(const Eigen::Vector3d& center, double radius, bool unknown_blocks) const {
  return core::everyVoxelInSphere(center, radius, voxelSize(), [&](const core::VoxelIndex& g, double) {
    const core::VoxelState s = state(g);
    return s != core::VoxelState::Occupied && !(unknown_blocks && s == core::VoxelState::Unknown);
  });
}

}  // namespace scx::maps
