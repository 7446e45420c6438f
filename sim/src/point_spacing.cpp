#include "point_spacing.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include <Eigen/Geometry>

namespace scx::sim::detail {
namespace {

constexpr size_t kSamples = 4096;

// The nearest-neighbour distances of the sampled points that have a neighbour within `cell`, found
// in the 27 cells of that size around each.
std::vector<double> nearestWithin(const std::vector<Eigen::Vector3d>& points, const Eigen::AlignedBox3d& box,
                                  double cell, size_t stride) {
  const Eigen::Array3d cells = (box.sizes() / cell).array().floor() + 1.0;
  using Cell = Eigen::Matrix<int64_t, 3, 1>;
  auto cellOf = [&](const Eigen::Vector3d& p) -> Cell {
    return ((p - box.min()) / cell).array().floor().cast<int64_t>().matrix();
  };
  auto key = [&](const Cell& c) {
    return (c.z() * static_cast<int64_t>(cells.y()) + c.y()) * static_cast<int64_t>(cells.x()) + c.x();
  };
  std::vector<std::pair<int64_t, uint32_t>> sorted(points.size());
  for (size_t i = 0; i < points.size(); ++i) sorted[i] = {key(cellOf(points[i])), static_cast<uint32_t>(i)};
  std::sort(sorted.begin(), sorted.end());
  std::vector<double> nearest;
  for (size_t s = 0; s < points.size(); s += stride) {
    const Eigen::Vector3d& p = points[s];
    const Cell c = cellOf(p);
    double best = std::numeric_limits<double>::infinity();
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const Cell n = c + Cell(dx, dy, dz);
          if ((n.array() < 0).any() || (n.cast<double>().array() >= cells).any()) continue;
          const int64_t k = key(n);
          for (auto it = std::lower_bound(sorted.begin(), sorted.end(), std::make_pair(k, uint32_t{0}));
               it != sorted.end() && it->first == k; ++it) {
            const double d = (points[it->second] - p).norm();
            if (d > 0.0) best = std::min(best, d);  // duplicates of p are no neighbours
          }
        }
    if (best <= cell) nearest.push_back(best);
  }
  return nearest;
}

}  // namespace

double medianPointSpacing(const std::vector<Eigen::Vector3d>& points) {
  if (points.size() < 2) return 0.0;
  Eigen::AlignedBox3d box;
  for (const auto& p : points) box.extend(p);
  Eigen::Vector3d extent = box.sizes();
  if (!extent.allFinite() || extent.maxCoeff() <= 0.0) return 0.0;
  // Start from the spacing the points would have spread over the box's largest face, and widen the
  // cells until most samples find their neighbour in them.
  std::sort(extent.data(), extent.data() + 3);
  double cell = 2.0 * std::sqrt(std::max(extent[1] * extent[2], extent[2] * extent[2] * 1e-6) /
                                static_cast<double>(points.size()));
  // A cloud a few hundred orders of magnitude below a metre squares to zero: no cells to search.
  if (!(cell >= std::numeric_limits<double>::min())) return 0.0;
  const size_t stride = std::max<size_t>(1, points.size() / kSamples);
  const size_t sampled = (points.size() + stride - 1) / stride;
  for (int attempt = 0; attempt < 12; ++attempt, cell *= 2.0) {
    std::vector<double> nearest = nearestWithin(points, box, cell, stride);
    if (2 * nearest.size() < sampled) continue;
    std::nth_element(nearest.begin(), nearest.begin() + nearest.size() / 2, nearest.end());
    return nearest[nearest.size() / 2];
  }
  return 0.0;
}

double gapClosingInflation(double spacing) { return spacing / std::sqrt(2.0); }

}  // namespace scx::sim::detail
