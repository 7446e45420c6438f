#pragma once
// The ground truth every metric is computed against (Sec. V-B of the paper): a class per voxel
// (0 = free) over a dense box of voxels, and the observable mask (free voxels 6-connected to the
// start, plus the occupied voxels 26-adjacent to those). Voxels outside the box are free and not
// observable.
//
// File format (core/binary_io.h framing, magic "SCXGTGRD", version 1):
//   voxel_size (double) | origin voxel index (3 x int32) | dims (3 x int32) | start (3 x double)
//   | labels (uint64 count, count x uint8, x fastest then y then z)
//   | observable (uint64 count, count x uint8 0/1, same order) | crc32
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "scx/core/shared_defaults.h"
#include "scx/core/voxel_index.h"

namespace scx::core {

class GroundTruthGrid {
 public:
  GroundTruthGrid() = default;
  GroundTruthGrid(double voxel_size, const VoxelIndex& origin, const Eigen::Vector3i& dims);

  double voxelSize() const { return voxel_size_; }
  const VoxelIndex& origin() const { return origin_; }
  const Eigen::Vector3i& dims() const { return dims_; }
  size_t size() const { return labels_.size(); }

  bool contains(const VoxelIndex& v) const {
    const VoxelIndex l = v - origin_;
    return l.x() >= 0 && l.y() >= 0 && l.z() >= 0 && l.x() < dims_.x() && l.y() < dims_.y() && l.z() < dims_.z();
  }
  size_t linear(const VoxelIndex& v) const {
    const VoxelIndex l = v - origin_;
    return static_cast<size_t>(l.x()) +
           static_cast<size_t>(dims_.x()) * (static_cast<size_t>(l.y()) + static_cast<size_t>(dims_.y()) * l.z());
  }
  VoxelIndex voxelAt(size_t linear) const;

  uint8_t label(const VoxelIndex& v) const { return contains(v) ? labels_[linear(v)] : 0; }
  bool occupied(const VoxelIndex& v) const { return label(v) != 0; }
  bool observable(const VoxelIndex& v) const { return contains(v) && observable_[linear(v)] != 0; }

  void setLabel(const VoxelIndex& v, uint8_t label) { labels_[linear(v)] = label; }
  std::vector<uint8_t>& labels() { return labels_; }
  const std::vector<uint8_t>& labels() const { return labels_; }
  const std::vector<uint8_t>& observableMask() const { return observable_; }

  // Flood fill from the start (must be a free voxel inside the grid; throws scx::Error otherwise).
  void computeObservable(const Eigen::Vector3d& start);
  const Eigen::Vector3d& start() const { return start_; }
  size_t observableCount() const;

  void save(const std::string& path) const;
  static GroundTruthGrid load(const std::string& path);

  bool operator==(const GroundTruthGrid& o) const;

 private:
  double voxel_size_ = kVoxelSize;
  VoxelIndex origin_ = VoxelIndex::Zero();
  Eigen::Vector3i dims_ = Eigen::Vector3i::Zero();
  Eigen::Vector3d start_ = Eigen::Vector3d::Zero();
  std::vector<uint8_t> labels_;
  std::vector<uint8_t> observable_;
};

}  // namespace scx::core
