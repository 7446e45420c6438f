#include "scx/sim/ground_truth.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "scx/core/error.h"

namespace scx::sim {
namespace {

// Geometry is closed and a voxel is the half-open cube [i v, (i+1) v): the voxel owning coordinate x
// is floor(x / v). The tolerance keeps coordinates that sit on a voxel face (in exact decimal metres)
// from falling into the voxel below through rounding.
constexpr double kFaceTolerance = 1e-9;

int cellOf(double x, double v) { return static_cast<int>(std::floor(x / v + kFaceTolerance)); }

core::VoxelIndex cellOf(const Eigen::Vector3d& p, double v) {
  return {cellOf(p.x(), v), cellOf(p.y(), v), cellOf(p.z(), v)};
}

// The last voxel that meets [.., p) (p on a face: the voxel below the face).
core::VoxelIndex lastCellBelow(const Eigen::Vector3d& p, double v) {
  const auto last = [v](double x) { return static_cast<int>(std::ceil(x / v - kFaceTolerance)) - 1; };
  return {last(p.x()), last(p.y()), last(p.z())};
}

// Upper faces of a voxel belong to its neighbour: test against a cube shrunk there by this much.
double upperFace(int i, double v) { return (i + 1) * v - kFaceTolerance * v; }

template <class F>
void forEachVoxel(const core::GroundTruthGrid& grid, const core::VoxelIndex& lo, const core::VoxelIndex& hi, F&& f) {
  const core::VoxelIndex a = lo.cwiseMax(grid.origin());
  const core::VoxelIndex b = hi.cwiseMin(grid.origin() + grid.dims() - core::VoxelIndex::Ones());
  for (int z = a.z(); z <= b.z(); ++z)
    for (int y = a.y(); y <= b.y(); ++y)
      for (int x = a.x(); x <= b.x(); ++x) f(core::VoxelIndex(x, y, z));
}

// Separating-axis test of a triangle against an axis-aligned box (Akenine-Moller).
bool triangleIntersectsBox(const Eigen::Vector3d& center, const Eigen::Vector3d& half, const Eigen::Vector3d& a,
                           const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d v0 = a - center, v1 = b - center, v2 = c - center;
  const Eigen::Vector3d edges[3] = {v1 - v0, v2 - v1, v0 - v2};
  auto separated = [&](const Eigen::Vector3d& axis) {
    const double p0 = axis.dot(v0), p1 = axis.dot(v1), p2 = axis.dot(v2);
    const double r = half.x() * std::abs(axis.x()) + half.y() * std::abs(axis.y()) + half.z() * std::abs(axis.z());
    return std::min({p0, p1, p2}) > r || std::max({p0, p1, p2}) < -r;
  };
  for (int i = 0; i < 3; ++i)
    for (const auto& e : edges) {
      const Eigen::Vector3d axis = Eigen::Vector3d::Unit(i).cross(e);
      if (axis.squaredNorm() > 1e-20 && separated(axis)) return false;
    }
  for (int i = 0; i < 3; ++i)
    if (separated(Eigen::Vector3d::Unit(i))) return false;
  const Eigen::Vector3d normal = edges[0].cross(edges[1]);
  return normal.squaredNorm() <= 1e-20 || !separated(normal);
}

// Distance from p to the voxel's cube.
double distanceToCube(const Eigen::Vector3d& p, const core::VoxelIndex& v, double s) {
  const Eigen::Vector3d lo = v.cast<double>() * s;
  const Eigen::Vector3d hi = lo + Eigen::Vector3d::Constant(s);
  return (lo - p).cwiseMax(p - hi).cwiseMax(0.0).norm();
}

}  // namespace

core::GroundTruthGrid buildGroundTruth(const World& world, double voxel_size) {
  if (!(voxel_size > 0.0) || !std::isfinite(voxel_size))
    throw Error("ground truth: voxel size must be positive, got " + std::to_string(voxel_size));
  if (world.empty()) throw Error("ground truth: world '" + world.name + "' has no geometry");
  const double v = voxel_size;
  // Open worlds (meshes, point clouds) may start outside their geometry's box: the grid covers both,
  // with a rim of one voxel. A world clipped by world.bounds has exactly the voxels that meet its box.
  Eigen::AlignedBox3d bounds = world.bounds();
  if (!world.clip) bounds.extend(world.start);
  if (world.clip && !bounds.contains(world.start))
    throw Error("ground truth of world '" + world.name + "': the start lies outside world.bounds");
  // The extent is checked in doubles first: a far-away coordinate must not overflow the voxel index.
  const Eigen::Array3d extent = ((bounds.max() - bounds.min()) / v).array().floor() + 4.0;
  const double voxels = extent.prod();
  if (!(voxels <= static_cast<double>(world.limits.max_grid_voxels)) ||
      !((bounds.min().cwiseAbs().array().max(bounds.max().cwiseAbs().array()) / v) < 1e9).all())
    throw Error("ground truth of world '" + world.name + "': " + fmt::format("{:.3g}", voxels) + " voxels at " +
                std::to_string(v) + " m exceed " + limitKey("max_grid_voxels") + " = " +
                std::to_string(world.limits.max_grid_voxels));
  const core::VoxelIndex rim = world.clip ? core::VoxelIndex::Zero() : core::VoxelIndex::Ones();
  const core::VoxelIndex lo = cellOf(bounds.min(), v) - rim;
  const core::VoxelIndex hi = world.clip ? lastCellBelow(bounds.max(), v) : cellOf(bounds.max(), v) + rim;
  const Eigen::Vector3i dims = hi - lo + core::VoxelIndex::Ones();
  core::GroundTruthGrid grid(v, lo, dims);

  for (const auto& box : world.boxes)
    forEachVoxel(grid, cellOf(box.min, v), cellOf(box.max, v),
                 [&](const core::VoxelIndex& i) { grid.setLabel(i, box.label); });

  for (const auto& c : world.cylinders) {
    const core::VoxelIndex a(cellOf(c.center.x() - c.radius, v), cellOf(c.center.y() - c.radius, v),
                             cellOf(c.z_min, v));
    const core::VoxelIndex b(cellOf(c.center.x() + c.radius, v), cellOf(c.center.y() + c.radius, v),
                             cellOf(c.z_max, v));
    forEachVoxel(grid, a, b, [&](const core::VoxelIndex& i) {
      const double dx = std::max({i.x() * v - c.center.x(), 0.0, c.center.x() - upperFace(i.x(), v)});
      const double dy = std::max({i.y() * v - c.center.y(), 0.0, c.center.y() - upperFace(i.y(), v)});
      if (dx * dx + dy * dy <= c.radius * c.radius) grid.setLabel(i, c.label);
    });
  }

  // The voxel's cube shifted down by the face tolerance: geometry on a lower face is inside, geometry
  // on an upper face is outside (it belongs to the neighbour), as cellOf decides for points.
  const Eigen::Vector3d half = Eigen::Vector3d::Constant(0.5 * v);
  for (const auto& mesh : world.meshes)
    for (const auto& t : mesh.triangles) {
      const Eigen::Vector3d& a = mesh.vertices[t[0]];
      const Eigen::Vector3d& b = mesh.vertices[t[1]];
      const Eigen::Vector3d& c = mesh.vertices[t[2]];
      const Eigen::Vector3d tmin = a.cwiseMin(b).cwiseMin(c), tmax = a.cwiseMax(b).cwiseMax(c);
      forEachVoxel(grid, cellOf(tmin, v), cellOf(tmax, v), [&](const core::VoxelIndex& i) {
        const Eigen::Vector3d centre = (i.cast<double>() - Eigen::Vector3d::Constant(kFaceTolerance)) * v + half;
        if (triangleIntersectsBox(centre, half, a, b, c)) grid.setLabel(i, mesh.label);
      });
    }

  for (const auto& cloud : world.clouds)
    for (const auto& p : cloud.points) {
      const Eigen::Vector3d r = Eigen::Vector3d::Constant(cloud.inflation);
      forEachVoxel(grid, cellOf(p - r, v), cellOf(p + r, v), [&](const core::VoxelIndex& i) {
        if (distanceToCube(p, i, v) <= cloud.inflation) grid.setLabel(i, cloud.label);
      });
    }

  grid.computeObservable(world.start);
  return grid;
}

}  // namespace scx::sim
