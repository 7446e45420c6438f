#pragma once
// Voxel and block indexing shared by every layer: voxel = floor(p / voxel_size),
// block = floor(voxel / block_size), so that all layers of one voxel size share one grid.
#include <cmath>
#include <cstddef>
#include <cstdint>

#include <Eigen/Core>

namespace scx::core {

using VoxelIndex = Eigen::Vector3i;
using BlockIndex = Eigen::Vector3i;

inline VoxelIndex voxelIndex(const Eigen::Vector3d& p, double voxel_size) {
  return {static_cast<int>(std::floor(p.x() / voxel_size)), static_cast<int>(std::floor(p.y() / voxel_size)),
          static_cast<int>(std::floor(p.z() / voxel_size))};
}

inline Eigen::Vector3d voxelCenter(const VoxelIndex& v, double voxel_size) {
  return (v.cast<double>() + Eigen::Vector3d::Constant(0.5)) * voxel_size;
}

// Floor division for negative indices.
inline int floorDiv(int a, int b) { return (a >= 0) ? a / b : -((-a + b - 1) / b); }

inline BlockIndex blockIndex(const VoxelIndex& v, int block_size) {
  return {floorDiv(v.x(), block_size), floorDiv(v.y(), block_size), floorDiv(v.z(), block_size)};
}

// Hash of an integer 3-vector for unordered containers (large primes, as voxblox does).
struct IndexHash {
  size_t operator()(const Eigen::Vector3i& i) const {
    return static_cast<size_t>(static_cast<uint64_t>(i.x()) * 73856093u ^ static_cast<uint64_t>(i.y()) * 19349669u ^
                               static_cast<uint64_t>(i.z()) * 83492791u);
  }
};

}  // namespace scx::core
