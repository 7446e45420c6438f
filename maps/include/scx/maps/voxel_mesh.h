#pragma once
// The measured surface of a layer without a TSDF (OctoMap): the faces of its occupied voxels that
// border a voxel not occupied (free or unknown), within a box, each square as two triangles wound
// counter-clockwise seen from that neighbour. Corners are shared between faces (one vertex per
// lattice point), so the mesh of a solid is closed.
#include <Eigen/Core>

#include "scx/core/voxel_index.h"
#include "scx/maps/measured_layer.h"
#include "scx/maps/mesh.h"

namespace scx::maps {

Mesh occupiedVoxelMesh(const MeasuredLayer& layer, const core::VoxelIndex& first, const Eigen::Vector3i& dims);

}  // namespace scx::maps
