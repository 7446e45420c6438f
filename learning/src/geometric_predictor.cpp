#include "scx/learning/geometric_predictor.h"

#include <algorithm>
#include <cmath>

#include "scx/core/config.h"
#include "scx/learning/network_input.h"

namespace scx::learning {

void GeometricOptions::check(const std::string& path) const {
  core::require(min_ceiling_height > max_floor_height, path + ".min_ceiling_height", "must exceed max_floor_height");
}

GeometricPredictor::GeometricPredictor(const core::ScVolumeOptions& volume, const GeometricOptions& options)
    : volume_(volume), options_(options) {
  volume_.validate("predictor.volume");
  options_.validate("geometric");
}

core::ScPrediction GeometricPredictor::predict(const core::DepthFrame& frame) {
  const NetworkInput in = makeNetworkInput(frame, volume_, 1.0);
  const Eigen::Vector3i d = volume_.dims;
  const double v = volume_.voxel_size;
  const int z0 = volume_.origin(frame).z();
  auto index = [&](int x, int y, int z) {
    return static_cast<size_t>(x) + static_cast<size_t>(d.x()) * (y + static_cast<size_t>(d.y()) * z);
  };
  auto surface = [&](int x, int y, int z) { return in.view[index(x, y, z)] == ViewClass::ObservedSurface; };
  auto layerBottom = [&](int z) { return (z0 + z) * v; };

  // Floor and ceiling: the fullest horizontal layers in their height bands.
  std::vector<int> layer_count(d.z(), 0);
  for (int z = 0; z < d.z(); ++z)
    for (int y = 0; y < d.y(); ++y)
      for (int x = 0; x < d.x(); ++x) layer_count[z] += surface(x, y, z);
  int floor_z = -1, ceiling_z = d.z();
  for (int z = 0; z < d.z(); ++z) {
    if (layer_count[z] < options_.min_plane_voxels) continue;
    if (layerBottom(z) + v <= options_.max_floor_height && (floor_z < 0 || layer_count[z] > layer_count[floor_z]))
      floor_z = z;
    if (layerBottom(z) >= options_.min_ceiling_height &&
        (ceiling_z == d.z() || layer_count[z] > layer_count[ceiling_z]))
      ceiling_z = z;
  }

  // Walls: vertical slabs along x (axis 0) and y (axis 1) between floor and ceiling.
  std::vector<uint8_t> wall(volume_.voxelCount(), 0);
  for (int axis = 0; axis < 2; ++axis) {
    const int slabs = d[axis], across = d[1 - axis];
    std::vector<int> count(slabs, 0), low(slabs, d.z()), high(slabs, -1);
    for (int s = 0; s < slabs; ++s)
      for (int a = 0; a < across; ++a)
        for (int z = floor_z + 1; z < ceiling_z; ++z) {
          const bool hit = axis == 0 ? surface(s, a, z) : surface(a, s, z);
          if (!hit) continue;
          ++count[s];
          low[s] = std::min(low[s], z);
          high[s] = std::max(high[s], z);
        }
    for (int s = 0; s < slabs; ++s) {
      const bool local_max = (s == 0 || count[s] >= count[s - 1]) && (s + 1 == slabs || count[s] > count[s + 1]);
      if (count[s] < options_.min_plane_voxels || !local_max || (high[s] - low[s] + 1) * v < options_.min_wall_height)
        continue;
      for (int a = 0; a < across; ++a)
        for (int z = floor_z + 1; z < ceiling_z; ++z) wall[axis == 0 ? index(s, a, z) : index(a, s, z)] = 1;
    }
  }

  core::ScPrediction p = core::ScPrediction::empty(volume_, frame);
  std::fill(p.valid.begin(), p.valid.end(), 1);
  for (int z = 0; z < d.z(); ++z)
    for (int y = 0; y < d.y(); ++y)
      for (int x = 0; x < d.x(); ++x) {
        const size_t i = index(x, y, z);
        int label = static_cast<int>(core::SemanticClass::Empty);
        if (in.view[i] == ViewClass::ObservedFree) {
          label = static_cast<int>(core::SemanticClass::Empty);
        } else if (floor_z >= 0 && z <= floor_z) {
          label = static_cast<int>(core::SemanticClass::Floor);
        } else if (z >= ceiling_z) {
          label = static_cast<int>(core::SemanticClass::Ceiling);
        } else if (wall[i]) {
          label = static_cast<int>(core::SemanticClass::Wall);
        } else if (in.view[i] == ViewClass::ObservedSurface) {
          label = static_cast<int>(core::SemanticClass::Objects);
        }
        p.classProbs(i)[label] = 1.0f;
      }
  return p;
}

}  // namespace scx::learning
