#pragma once
// The voxels of a sphere: those whose centres lie within `radius` of `center` (the collision
// sphere of Sec. IV-E, an Esdf's or a layer's isSphereFree, a frontier viewpoint's clearance).
#include "scx/core/voxel_index.h"

namespace scx::core {

// Whether `keep(voxel, squared distance of its centre from center)` holds for every voxel of the
// sphere, visited z, y, x ascending; stops at the first that does not.
template <class Keep>
bool everyVoxelInSphere(const Eigen::Vector3d& center, double radius, double voxel_size, Keep&& keep) {
  const VoxelIndex lo = voxelIndex(center - Eigen::Vector3d::Constant(radius), voxel_size);
  const VoxelIndex hi = voxelIndex(center + Eigen::Vector3d::Constant(radius), voxel_size);
  const double r2 = radius * radius;
  for (int z = lo.z(); z <= hi.z(); ++z)
    for (int y = lo.y(); y <= hi.y(); ++y)
      for (int x = lo.x(); x <= hi.x(); ++x) {
        const VoxelIndex v(x, y, z);
        const double offset2 = (voxelCenter(v, voxel_size) - center).squaredNorm();
        if (offset2 <= r2 && !keep(v, offset2)) return false;
      }
  return true;
}

}  // namespace scx::core
