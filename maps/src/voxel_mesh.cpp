#include "scx/maps/voxel_mesh.h"

#include <unordered_map>
#include <vector>

namespace scx::maps {

Mesh occupiedVoxelMesh(const MeasuredLayer& layer, const core::VoxelIndex& first, const Eigen::Vector3i& dims) {
  // The box's occupancy with a rim of one voxel: outside the box counts as not occupied.
  const Eigen::Vector3i padded = dims + Eigen::Vector3i::Constant(2);
  const auto at = [&](const Eigen::Vector3i& p) {  // p in [-1, dims]
    return (static_cast<size_t>(p.z() + 1) * padded.y() + (p.y() + 1)) * padded.x() + (p.x() + 1);
  };
  std::vector<uint8_t> occupied(static_cast<size_t>(padded.prod()), 0);
  for (int z = 0; z < dims.z(); ++z)
    for (int y = 0; y < dims.y(); ++y)
      for (int x = 0; x < dims.x(); ++x)
        occupied[at({x, y, z})] = layer.state(first + core::VoxelIndex(x, y, z)) == core::VoxelState::Occupied;

  Mesh mesh;
  std::unordered_map<size_t, int> corner_ids;  // lattice point (in the padded box) -> vertex
  const double v = layer.voxelSize();
  const auto corner = [&](const Eigen::Vector3i& c) {
    const auto [it, added] = corner_ids.emplace(at(c), static_cast<int>(mesh.vertices.size()));
    if (added) mesh.vertices.push_back(((first + c).cast<double>() * v).cast<float>());
    return it->second;
  };
  for (int z = 0; z < dims.z(); ++z)
    for (int y = 0; y < dims.y(); ++y)
      for (int x = 0; x < dims.x(); ++x) {
        const Eigen::Vector3i p(x, y, z);
        if (!occupied[at(p)]) continue;
        for (int axis = 0; axis < 3; ++axis)
          for (int side : {-1, 1}) {
            if (occupied[at(Eigen::Vector3i(p + side * Eigen::Vector3i::Unit(axis)))]) continue;
            // The face's corners, counter-clockwise seen from the neighbour on `side`.
            const Eigen::Vector3i u = Eigen::Vector3i::Unit((axis + 1) % 3), w = Eigen::Vector3i::Unit((axis + 2) % 3);
            const Eigen::Vector3i base = side > 0 ? Eigen::Vector3i(p + Eigen::Vector3i::Unit(axis)) : p;
            const Eigen::Vector3i a = side > 0 ? u : w, b = side > 0 ? w : u;
            const int c0 = corner(base), c1 = corner(base + a), c2 = corner(base + a + b), c3 = corner(base + b);
            mesh.triangles.emplace_back(c0, c1, c2);
            mesh.triangles.emplace_back(c0, c2, c3);
          }
      }
  return mesh;
}

}  // namespace scx::maps
