#include "scx/experiments/clearance.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace scx::experiments {
namespace {

// The least distance from p to an occupied voxel's cube among the voxels that meet the box p +- r.
double nearestWithin(const core::GroundTruthGrid& truth, const Eigen::Vector3d& p, double r) {
  const double v = truth.voxelSize();
  const core::VoxelIndex lo = ((p.array() - r) / v).floor().cast<int>().matrix();
  const core::VoxelIndex hi = ((p.array() + r) / v).floor().cast<int>().matrix();
  double best2 = std::numeric_limits<double>::infinity();
  for (int z = lo.z(); z <= hi.z(); ++z)
    for (int y = lo.y(); y <= hi.y(); ++y)
      for (int x = lo.x(); x <= hi.x(); ++x) {
        const core::VoxelIndex i(x, y, z);
        if (!truth.occupied(i)) continue;
        const Eigen::Vector3d low = i.cast<double>() * v;
        const Eigen::Vector3d gap = (low - p).cwiseMax(p - (low.array() + v).matrix()).cwiseMax(0.0);
        best2 = std::min(best2, gap.squaredNorm());
      }
  return std::sqrt(best2);
}

}  // namespace

double groundTruthClearance(const core::GroundTruthGrid& truth, const Eigen::Vector3d& p, double reach) {
  // Every voxel outside the box p +- r lies farther than r: a distance within r found in it is the
  // nearest. Most states are near a surface, so the box grows from small.
  for (double r = std::min(0.5, reach);; r = std::min(2.0 * r, reach)) {
    const double d = nearestWithin(truth, p, r);
    if (d <= r) return d;
    if (r >= reach) return reach;
  }
}

void FlownClearance::add(double time, double clearance) {
  if (!values_.empty() && clearance < radius_) below_radius_s_ += time - last_time_;
  if (values_.empty() || clearance < min_) {
    min_ = clearance;
    min_time_ = time;
  }
  values_.push_back(clearance);
  last_time_ = time;
}

double FlownClearance::min() const { return min_; }

double FlownClearance::percentile01() const {
  if (values_.empty()) return kClearanceReach;
  std::vector<double> sorted = values_;
  const size_t rank = static_cast<size_t>(std::ceil(0.01 * static_cast<double>(sorted.size())));
  std::nth_element(sorted.begin(), sorted.begin() + (rank - 1), sorted.end());
  return sorted[rank - 1];
}

}  // namespace scx::experiments
