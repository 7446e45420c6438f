#include "scx/maps/measured_layer.h"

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
  const double v = voxelSize();
  const core::VoxelIndex lo = core::voxelIndex(center - Eigen::Vector3d::Constant(radius), v);
  const core::VoxelIndex hi = core::voxelIndex(center + Eigen::Vector3d::Constant(radius), v);
  for (int z = lo.z(); z <= hi.z(); ++z)
    for (int y = lo.y(); y <= hi.y(); ++y)
      for (int x = lo.x(); x <= hi.x(); ++x) {
        const core::VoxelIndex g(x, y, z);
        if ((core::voxelCenter(g, v) - center).squaredNorm() > radius * radius) continue;
        const core::VoxelState s = state(g);
        if (s == core::VoxelState::Occupied || (unknown_blocks && s == core::VoxelState::Unknown))
          return false;
      }
  return true;
}

}  // namespace scx::maps
