#include "scx/maps/octomap_export.h"

#include <sstream>

#include <octomap/OcTree.h>

#include "scx/core/error.h"
#include "scx/core/files.h"

namespace scx::maps {

void writeOctomapBinary(const MeasuredLayer& layer, const core::VoxelIndex& first, const Eigen::Vector3i& dims,
                        const std::string& path) {
  const double voxel = layer.voxelSize();
  octomap::OcTree tree(voxel);
  for (int z = 0; z < dims.z(); ++z)
    for (int y = 0; y < dims.y(); ++y)
      for (int x = 0; x < dims.x(); ++x) {
        const core::VoxelIndex v = first + core::VoxelIndex(x, y, z);
        const core::VoxelState state = layer.state(v);
        if (state == core::VoxelState::Unknown) continue;
        const Eigen::Vector3d c = core::voxelCenter(v, voxel);
        tree.updateNode(
            octomap::point3d(static_cast<float>(c.x()), static_cast<float>(c.y()), static_cast<float>(c.z())),
            state == core::VoxelState::Occupied, true);
      }
  tree.updateInnerOccupancy();
  std::ostringstream out;
  if (!tree.writeBinary(out)) throw scx::Error(path + ": the OctoMap tree could not be serialised");
  core::writeTextAtomic(path, out.str());
}

}  // namespace scx::maps
