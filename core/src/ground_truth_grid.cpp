#include "scx/core/ground_truth_grid.h"

#include <array>
#include <cmath>

#include "scx/core/binary_io.h"
#include "scx/core/error.h"

namespace scx::core {
namespace {
constexpr const char* kMagic = "SCXGTGRD";
constexpr uint32_t kVersion = 1;
}  // namespace

GroundTruthGrid::GroundTruthGrid(double voxel_size, const VoxelIndex& origin, const Eigen::Vector3i& dims)
    : voxel_size_(voxel_size), origin_(origin), dims_(dims) {
  if (!(voxel_size > 0) || (dims.array() <= 0).any())
    throw Error("ground-truth grid: voxel size and dimensions must be positive");
  const size_t n = static_cast<size_t>(dims.x()) * dims.y() * dims.z();
  labels_.assign(n, 0);
  observable_.assign(n, 0);
}

VoxelIndex GroundTruthGrid::voxelAt(size_t linear) const {
  const int x = static_cast<int>(linear % dims_.x());
  const int y = static_cast<int>((linear / dims_.x()) % dims_.y());
  const int z = static_cast<int>(linear / (static_cast<size_t>(dims_.x()) * dims_.y()));
  return origin_ + VoxelIndex(x, y, z);
}

void GroundTruthGrid::computeObservable(const Eigen::Vector3d& start) {
  start_ = start;
  const VoxelIndex s = voxelIndex(start, voxel_size_);
  if (!contains(s))
    throw Error("ground truth: start (" + std::to_string(start.x()) + ", " + std::to_string(start.y()) + ", " +
                std::to_string(start.z()) + ") is outside the world");
  if (occupied(s))
    throw Error("ground truth: start (" + std::to_string(start.x()) + ", " + std::to_string(start.y()) + ", " +
                std::to_string(start.z()) + ") is inside geometry (class " + std::to_string(label(s)) + ")");
  std::fill(observable_.begin(), observable_.end(), 0);

  // Free space: 6-connected flood fill from the start.
  std::vector<size_t> stack{linear(s)};
  observable_[linear(s)] = 1;
  const std::array<VoxelIndex, 6> faces = {VoxelIndex(1, 0, 0),  VoxelIndex(-1, 0, 0), VoxelIndex(0, 1, 0),
                                           VoxelIndex(0, -1, 0), VoxelIndex(0, 0, 1),  VoxelIndex(0, 0, -1)};
  std::vector<size_t> free_voxels;
  while (!stack.empty()) {
    const size_t i = stack.back();
    stack.pop_back();
    free_voxels.push_back(i);
    const VoxelIndex v = voxelAt(i);
    for (const auto& d : faces) {
      const VoxelIndex n = v + d;
      if (!contains(n)) continue;
      const size_t j = linear(n);
      if (observable_[j] || labels_[j] != 0) continue;
      observable_[j] = 1;
      stack.push_back(j);
    }
  }
  // Occupied voxels 26-adjacent to observable free space.
  for (const size_t i : free_voxels) {
    const VoxelIndex v = voxelAt(i);
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const VoxelIndex n = v + VoxelIndex(dx, dy, dz);
          if (contains(n) && labels_[linear(n)] != 0) observable_[linear(n)] = 1;
        }
  }
}

size_t GroundTruthGrid::observableCount() const {
  size_t n = 0;
  for (const uint8_t o : observable_) n += o;
  return n;
}

void GroundTruthGrid::save(const std::string& path) const {
  BinaryWriter w(kMagic, kVersion);
  w.write(voxel_size_);
  for (int a = 0; a < 3; ++a) w.write<int32_t>(origin_[a]);
  for (int a = 0; a < 3; ++a) w.write<int32_t>(dims_[a]);
  for (int a = 0; a < 3; ++a) w.write(start_[a]);
  w.writeVector(labels_);
  w.writeVector(observable_);
  w.save(path);
}

GroundTruthGrid GroundTruthGrid::load(const std::string& path) {
  BinaryReader r(path, kMagic, kVersion);
  const auto voxel_size = r.read<double>();
  VoxelIndex origin;
  Eigen::Vector3i dims;
  for (int a = 0; a < 3; ++a) origin[a] = r.read<int32_t>();
  for (int a = 0; a < 3; ++a) dims[a] = r.read<int32_t>();
  if (!(voxel_size > 0) || (dims.array() <= 0).any()) r.fail("invalid voxel size or dimensions");
  GroundTruthGrid g(voxel_size, origin, dims);
  for (int a = 0; a < 3; ++a) g.start_[a] = r.read<double>();
  g.labels_ = r.readVector<uint8_t>();
  g.observable_ = r.readVector<uint8_t>();
  if (g.labels_.size() != g.size() || g.observable_.size() != g.size())
    r.fail("voxel count does not match the dimensions");
  r.expectEnd();
  return g;
}

bool GroundTruthGrid::operator==(const GroundTruthGrid& o) const {
  return voxel_size_ == o.voxel_size_ && origin_ == o.origin_ && dims_ == o.dims_ && start_ == o.start_ &&
         labels_ == o.labels_ && observable_ == o.observable_;
}

}  // namespace scx::core
