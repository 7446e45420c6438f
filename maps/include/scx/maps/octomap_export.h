#pragma once
// The measured layer as a plain OctoMap binary tree (`.bt`, octomap::OcTree::writeBinary), for
// OctoMap's own tools (octovis, the library's readBinary): every voxel of the box [first,
// first + dims) that the layer classifies Occupied or Free becomes a leaf of that state at the
// layer's voxel size; Unknown voxels stay absent. Any measured layer kind: the TSDF exports its
// occupancy classification (state()), the OctoMap layer its own. scx's voxel grid and OctoMap's keys
// coincide (both put voxel v at [v, v + 1) * voxel_size).
#include <string>

#include <Eigen/Core>

#include "scx/core/voxel_index.h"
#include "scx/maps/measured_layer.h"

namespace scx::maps {

// Written to a temporary name and renamed; scx::Error naming the path on failure.
void writeOctomapBinary(const MeasuredLayer& layer, const core::VoxelIndex& first, const Eigen::Vector3i& dims,
                        const std::string& path);

}  // namespace scx::maps
