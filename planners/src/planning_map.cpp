#include "scx/planners/planning_map.h"

#include <algorithm>
#include <cmath>

#include "scx/core/error.h"

namespace scx::planners {

void PlanningBounds::check(const std::string& path) const {
  core::require(min.allFinite() && max.allFinite(), path, "bounds must be finite");
  core::require((max.array() > min.array()).all(), path + ".max", "must exceed min on every axis");
}

PlanningMap::PlanningMap(const PlanningBounds& bounds, double voxel_size) : bounds_(bounds), voxel_size_(voxel_size) {
  bounds.validate("planner.bounds");
  core::require(voxel_size > 0.0, "planning map", "voxel size must be positive");
  origin_ = core::voxelIndex(bounds.min, voxel_size);
  const Eigen::Vector3d upper = (bounds.max / voxel_size).array().ceil();
  dims_ = upper.cast<int>() - origin_;
  stride_y_ = static_cast<size_t>(dims_.x());
  stride_z_ = stride_y_ * static_cast<size_t>(dims_.y());
  const size_t n = stride_z_ * static_cast<size_t>(dims_.z());
  codes_.assign(n, voxelCode(core::VoxelState::Unknown, core::Source::None));
  probability_.assign(n, 0.5f);
  distance_.assign(n, kNoDistance);
  first_block_ = core::blockIndex(origin_, maps::kBlockSize);
  block_dims_ = core::blockIndex(origin_ + dims_ - core::VoxelIndex::Ones(), maps::kBlockSize) - first_block_ +
                Eigen::Vector3i::Ones();
  refreshed_.assign(static_cast<size_t>(block_dims_.prod()), Revisions{});
  changes_ = MapChanges(first_block_, block_dims_);
}

PlanningMap::Revisions& PlanningMap::refreshed(const core::BlockIndex& b) {
  const core::BlockIndex l = b - first_block_;
  return refreshed_[static_cast<size_t>(l.x() + block_dims_.x() * (l.y() + block_dims_.y() * l.z()))];
}

void PlanningMap::write(const core::VoxelIndex& first, int count, const VoxelCode* codes, const float* probabilities,
                        const float* distances) {
  const size_t i = linear(first);
  changes_.compare(first, count, &codes_[i], &probability_[i], &distance_[i], codes, probabilities, distances);
  std::copy(codes, codes + count, &codes_[i]);
  std::copy(probabilities, probabilities + count, &probability_[i]);
  std::copy(distances, distances + count, &distance_[i]);
}

core::VoxelIndex PlanningMap::voxelAt(size_t i) const {
  const int x = static_cast<int>(i % stride_y_);
  const int y = static_cast<int>((i / stride_y_) % static_cast<size_t>(dims_.y()));
  const int z = static_cast<int>(i / stride_z_);
  return origin_ + core::VoxelIndex(x, y, z);
}

void PlanningMap::set(const core::VoxelIndex& v, core::VoxelState state, core::Source source, float probability,
                      float distance) {
  refreshed(core::blockIndex(v, maps::kBlockSize)) = Revisions{};
  const VoxelCode code = voxelCode(state, source);
  write(v, 1, &code, &probability, &distance);
  changes_.commit();
}

template <class RevisionsOf, class AnswerRow>
void PlanningMap::update(const Eigen::Vector3d& center, double radius, RevisionsOf&& revisions_of,
                         AnswerRow&& answer_row) {
  const core::VoxelIndex grid_hi = origin_ + dims_ - core::VoxelIndex::Ones();
  core::VoxelIndex lo = origin_, hi = grid_hi;
  const bool everywhere = !std::isfinite(radius);
  if (!everywhere) {
    lo = lo.cwiseMax(core::voxelIndex(center - Eigen::Vector3d::Constant(radius), voxel_size_));
    hi = hi.cwiseMin(core::voxelIndex(center + Eigen::Vector3d::Constant(radius), voxel_size_));
  }
  if ((lo.array() > hi.array()).any()) return;
  const double r2 = radius * radius;
  const auto offset = [&](const core::VoxelIndex& v) -> Eigen::Vector3d {
    return core::voxelCenter(v, voxel_size_) - center;
  };
  const auto inside = [&](int x, int y, int z) {
    return everywhere || offset(core::VoxelIndex(x, y, z)).squaredNorm() <= r2;
  };
  const core::BlockIndex block_lo = core::blockIndex(lo, maps::kBlockSize),
                         block_hi = core::blockIndex(hi, maps::kBlockSize);
  // Rows are answered into scratch, to be compared with what the snapshot holds (write).
  VoxelCode row_codes[maps::kBlockSize];
  float row_probabilities[maps::kBlockSize], row_distances[maps::kBlockSize];
  for (int bz = block_lo.z(); bz <= block_hi.z(); ++bz)
    for (int by = block_lo.y(); by <= block_hi.y(); ++by)
      for (int bx = block_lo.x(); bx <= block_hi.x(); ++bx) {
        const core::BlockIndex b(bx, by, bz);
        const Revisions now = revisions_of(b);
        Revisions& seen = refreshed(b);
        if (now.tracked() && now == seen) continue;
        // The block's voxels in the grid; refreshed whole when the one farthest from the centre is
        // inside (otherwise those outside keep older answers).
        const core::VoxelIndex first = (b * maps::kBlockSize).cwiseMax(origin_);
        const core::VoxelIndex last =
            (b * maps::kBlockSize + core::VoxelIndex::Constant(maps::kBlockSize - 1)).cwiseMin(grid_hi);
        const bool whole = everywhere || offset(first).cwiseAbs().cwiseMax(offset(last).cwiseAbs()).squaredNorm() <= r2;
        seen = whole ? now : Revisions{};
        // Per row, the voxels inside the sphere are one stretch, answered in one call.
        const core::VoxelIndex from = first.cwiseMax(lo), to = last.cwiseMin(hi);
        for (int z = from.z(); z <= to.z(); ++z)
          for (int y = from.y(); y <= to.y(); ++y) {
            int x0 = from.x(), x1 = to.x();
            while (x0 <= x1 && !inside(x0, y, z)) ++x0;
            while (x1 >= x0 && !inside(x1, y, z)) --x1;
            if (x0 > x1) continue;
            const core::VoxelIndex row(x0, y, z);
            const int count = x1 - x0 + 1;
            answer_row(row, count, row_codes, row_probabilities, row_distances);
            write(row, count, row_codes, row_probabilities, row_distances);
          }
      }
  changes_.commit();
}

void PlanningMap::updateFromMap(const maps::HierarchicalMap& map, const maps::Esdf* esdf, const Eigen::Vector3d& center,
                                double radius) {
  std::vector<maps::MapAnswer> answers;
  const auto revisions_of = [&](const core::BlockIndex& b) {
    return Revisions{map.blockRevisions(b), esdf ? esdf->blockRevision(b) : 0};
  };
  update(center, radius, revisions_of,
         [&](const core::VoxelIndex& first, int count, VoxelCode* code, float* p, float* d) {
           answers.resize(static_cast<size_t>(count));
           map.queryRow(first, count, answers.data());
           for (int k = 0; k < count; ++k) {
             const maps::MapAnswer& a = answers[static_cast<size_t>(k)];
             code[k] = voxelCode(a.state, a.source);
             p[k] = a.probability;
           }
           if (esdf)
             esdf->distanceRow(first, count, kNoDistance, d);
           else
             std::fill(d, d + count, kNoDistance);
         });
}

void PlanningMap::updateFromGroundTruth(const core::GroundTruthGrid& truth, const maps::HierarchicalMap& map,
                                        const Eigen::Vector3d& center, double radius) {
  // The ground truth keeps no revisions: every block is refreshed.
  const auto untracked = [](const core::BlockIndex&) { return Revisions{}; };
  update(center, radius, untracked, [&](const core::VoxelIndex& first, int count, VoxelCode* code, float* p, float* d) {
    for (int k = 0; k < count; ++k) {
      const core::VoxelIndex v = first + core::VoxelIndex(k, 0, 0);
      const bool occupied = truth.occupied(v);
      const core::VoxelState state = occupied ? core::VoxelState::Occupied : core::VoxelState::Free;
      // The gain counts the observable voxels not measured yet (source Predicted); rays and collisions
      // follow the true occupancy everywhere (an unobservable occupied voxel keeps source None).
      if (map.query(v).source == core::Source::Measured)
        code[k] = voxelCode(state, core::Source::Measured);
      else if (truth.observable(v))
        code[k] = voxelCode(state, core::Source::Predicted);
      else
        code[k] = voxelCode(occupied ? state : core::VoxelState::Unknown, core::Source::None);
      p[k] = occupied ? 1.0f : 0.0f;
      d[k] = kNoDistance;
    }
  });
}

}  // namespace scx::planners
