#include "scx/maps/esdf.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace scx::maps {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// A surface voxel enters the transform as kTieBreak * tsdf / voxel (< 1): squared distances are
// integers in voxel units, so the fraction only orders surface voxels at equal distance.
constexpr double kTieBreak = 0.25;

struct VoxelBox {
  core::VoxelIndex lo, hi;  // inclusive
  bool empty() const { return (hi.array() < lo.array()).any(); }
  Eigen::Vector3i size() const { return hi - lo + Eigen::Vector3i::Ones(); }
  VoxelBox dilated(int r) const { return {lo - Eigen::Vector3i::Constant(r), hi + Eigen::Vector3i::Constant(r)}; }
  VoxelBox intersect(const VoxelBox& o) const { return {lo.cwiseMax(o.lo), hi.cwiseMin(o.hi)}; }
  bool contains(const core::VoxelIndex& g) const { return (g.array() >= lo.array()).all() && (g.array() <= hi.array()).all(); }
};

template <class Range>
VoxelBox blockBounds(const Range& blocks) {
  VoxelBox box{Eigen::Vector3i::Constant(std::numeric_limits<int>::max()),
               Eigen::Vector3i::Constant(std::numeric_limits<int>::min())};
  for (const core::BlockIndex& b : blocks) {
    box.lo = box.lo.cwiseMin(b * kBlockSize);
    box.hi = box.hi.cwiseMax(b * kBlockSize + Eigen::Vector3i::Constant(kBlockSize - 1));
  }
  return box;
}

// Felzenszwalb & Huttenlocher's 1D transform, f(p) <- min_q (p - q)^2 + f(q), along a line of n
// samples `stride` apart, at global coordinates origin + index (so that the arithmetic, and therefore
// the result, does not depend on where the box of the transform starts). The line is worked on in a
// contiguous copy: the strided passes would otherwise miss the cache on every read.
void transformLine(double* f, int n, ptrdiff_t stride, int origin, std::vector<int>& sites,
                   std::vector<double>& bounds, std::vector<double>& line) {
  double* in = line.data();
  double* out = line.data() + n;
  bool any = false;
  for (int q = 0; q < n; ++q) {
    in[q] = f[q * stride];
    any |= in[q] != kInf;
  }
  if (!any) return;
  int k = -1;
  for (int q = 0; q < n; ++q) {
    const double fq = in[q];
    if (fq == kInf) continue;
    const double gq = origin + q;
    double s = -kInf;
    while (k >= 0) {
      const double gv = origin + sites[k];
      s = ((fq + gq * gq) - (in[sites[k]] + gv * gv)) / (2.0 * (gq - gv));
      if (s > bounds[k]) break;
      --k;
      s = -kInf;
    }
    ++k;
    sites[k] = q;
    bounds[k] = s;
  }
  bounds[k + 1] = kInf;
  int j = 0;
  for (int q = 0; q < n; ++q) {
    const double gq = origin + q;
    while (bounds[j + 1] < gq) ++j;
    const double d = q - sites[j];
    out[q] = d * d + in[sites[j]];
  }
  for (int q = 0; q < n; ++q) f[q * stride] = out[q];
}

}  // namespace

void EsdfOptions::read(core::ConfigNode node) {
  node.get("max_distance", max_distance);
  node.get("sphere_radius", sphere_radius);
  node.get("unknown_blocks", unknown_blocks);
  node.finish();
  validate(node.path());
}

void EsdfOptions::validate(const std::string& path) const {
  const auto at = [&](const char* key) { return path.empty() ? std::string(key) : path + "." + key; };
  core::require(std::isfinite(max_distance) && max_distance > 0.0, at("max_distance"), "must be positive");
  core::require(std::isfinite(sphere_radius) && sphere_radius > 0.0 && sphere_radius < max_distance,
                at("sphere_radius"), "must be positive and below max_distance");
}

Esdf::Esdf(double voxel_size, const EsdfOptions& options) : options_(options), layer_(voxel_size) {
  options_.validate("esdf");
}

void Esdf::update(Layer<TsdfVoxel>& tsdf) {
  std::vector<core::BlockIndex> changed;
  for (auto& [index, block] : tsdf.blocks())
    if (block->updated) {
      changed.push_back(index);
      block->updated = false;
    }
  recompute(tsdf, changed);
}

void Esdf::rebuild(const Layer<TsdfVoxel>& tsdf) {
  layer_.clear();
  recompute(tsdf, tsdf.sortedBlockIndices());
}

void Esdf::recompute(const Layer<TsdfVoxel>& tsdf, const std::vector<core::BlockIndex>& changed) {
  if (changed.empty()) return;
  const double v = layer_.voxelSize();
  const int reach = static_cast<int>(std::ceil(options_.max_distance / v - 1e-9));
  std::vector<core::BlockIndex> all;
  all.reserve(tsdf.blockCount());
  for (const auto& kv : tsdf.blocks()) all.push_back(kv.first);
  const VoxelBox allocated = blockBounds(all);
  // A change can make surface voxels of the voxels next to it (the zero-crossing rule), and a surface
  // voxel reaches max_distance: those voxels may change. Their surface voxels lie within reach again.
  const VoxelBox out = blockBounds(changed).dilated(reach + 1).intersect(allocated);
  const VoxelBox box = out.dilated(reach).intersect(allocated);
  const Eigen::Vector3i n = box.size();
  const ptrdiff_t sx = 1, sy = n.x(), sz = static_cast<ptrdiff_t>(n.x()) * n.y();
  grid_.assign(static_cast<size_t>(sz) * n.z(), kInf);
  const auto cell = [&](const core::VoxelIndex& g) {
    const Eigen::Vector3i l = g - box.lo;
    return l.x() * sx + l.y() * sy + l.z() * sz;
  };
  // Surface voxels (see esdf.h) enter the transform with their offset: their own distance below one
  // voxel, or the zero crossing towards a neighbour behind the surface, whichever is smaller. The
  // crossings are found from the (few) voxels behind surfaces, also just outside the box.
  const float surface = static_cast<float>(v);
  const auto enter = [&](const core::VoxelIndex& g, double offset) {
    double& key = grid_[cell(g)];
    key = std::min(key, kTieBreak * offset / v);
  };
  const VoxelBox around = box.dilated(1);
  for (const auto& [index, block] : tsdf.blocks()) {
    const VoxelBox b = VoxelBox{index * kBlockSize, index * kBlockSize + Eigen::Vector3i::Constant(kBlockSize - 1)}
                           .intersect(around);
    if (b.empty()) continue;
    const core::VoxelIndex first = block->firstVoxel();
    for (int z = b.lo.z(); z <= b.hi.z(); ++z)
      for (int y = b.lo.y(); y <= b.hi.y(); ++y)
        for (int x = b.lo.x(); x <= b.hi.x(); ++x) {
          const core::VoxelIndex g(x, y, z);
          const TsdfVoxel& t = block->voxelAt(g);
          if (t.weight <= 0.0f) continue;
          if (t.distance >= 0.0f) {
            if (t.distance < surface && box.contains(g)) enter(g, t.distance);
            continue;
          }
          // Within one voxel behind a surface: a site at no offset (over-estimating by less than a
          // voxel), for surfaces whose voxels in front were never observed (seen only at grazing angles).
          if (t.distance > -surface && box.contains(g)) enter(g, 0.0);
          for (int axis = 0; axis < 3; ++axis)
            for (int step = -1; step <= 1; step += 2) {
              core::VoxelIndex nb = g;
              nb[axis] += step;
              if (!box.contains(nb)) continue;
              const int local = nb[axis] - first[axis];
              const TsdfVoxel* front = (local >= 0 && local < kBlockSize) ? &block->voxelAt(nb) : tsdf.voxel(nb);
              if (front && front->weight > 0.0f && front->distance >= 0.0f)
                enter(nb, v * front->distance / (front->distance - t.distance));
            }
        }
  }
  const int longest = n.maxCoeff();
  sites_.resize(longest + 1);
  bounds_.resize(longest + 2);
  line_.resize(2 * static_cast<size_t>(longest));
  for (int z = 0; z < n.z(); ++z)
    for (int y = 0; y < n.y(); ++y)
      transformLine(&grid_[y * sy + z * sz], n.x(), sx, box.lo.x(), sites_, bounds_, line_);
  for (int z = 0; z < n.z(); ++z)
    for (int x = 0; x < n.x(); ++x)
      transformLine(&grid_[x * sx + z * sz], n.y(), sy, box.lo.y(), sites_, bounds_, line_);
  for (int y = 0; y < n.y(); ++y)
    for (int x = 0; x < n.x(); ++x)
      transformLine(&grid_[x * sx + y * sy], n.z(), sz, box.lo.z(), sites_, bounds_, line_);

  const float max_distance = static_cast<float>(options_.max_distance);
  for (const auto& [index, block] : tsdf.blocks()) {
    const VoxelBox b = VoxelBox{index * kBlockSize, index * kBlockSize + Eigen::Vector3i::Constant(kBlockSize - 1)}
                           .intersect(out);
    if (b.empty()) continue;
    Block<EsdfVoxel>& esdf = layer_.allocateBlock(index);
    for (int z = b.lo.z(); z <= b.hi.z(); ++z)
      for (int y = b.lo.y(); y <= b.hi.y(); ++y)
        for (int x = b.lo.x(); x <= b.hi.x(); ++x) {
          const core::VoxelIndex g(x, y, z);
          const TsdfVoxel& t = block->voxelAt(g);
          EsdfVoxel& e = esdf.voxelAt(g);
          e.observed = t.weight > 0.0f;
          if (!e.observed) {
            e.distance = 0.0f;
          } else if (t.distance < 0.0f) {
            e.distance = t.distance;
          } else {
            const double key = grid_[cell(g)];
            if (key == kInf) {
              e.distance = max_distance;
            } else {
              const double squared = std::floor(key);  // the integer part, see kTieBreak
              const double d = std::sqrt(squared) * v + (key - squared) / kTieBreak * v;
              e.distance = std::min(max_distance, static_cast<float>(d));
            }
          }
        }
  }
}

bool Esdf::distanceAt(const core::VoxelIndex& v, double& d) const {
  const EsdfVoxel* e = layer_.voxel(v);
  if (!e || !e->observed) return false;
  d = e->distance;
  return true;
}

bool Esdf::distance(const Eigen::Vector3d& p, double& d) const {
  return distanceAt(core::voxelIndex(p, layer_.voxelSize()), d);
}

bool Esdf::gradient(const Eigen::Vector3d& p, Eigen::Vector3d& g) const {
  const core::VoxelIndex c = core::voxelIndex(p, layer_.voxelSize());
  double dc;
  if (!distanceAt(c, dc)) return false;
  for (int axis = 0; axis < 3; ++axis) {
    core::VoxelIndex lo = c, hi = c;
    --lo[axis];
    ++hi[axis];
    double dl = 0.0, dh = 0.0;
    const bool has_lo = distanceAt(lo, dl), has_hi = distanceAt(hi, dh);
    if (has_lo && has_hi) g[axis] = (dh - dl) / (2.0 * layer_.voxelSize());
    else if (has_hi) g[axis] = (dh - dc) / layer_.voxelSize();
    else if (has_lo) g[axis] = (dc - dl) / layer_.voxelSize();
    else g[axis] = 0.0;
  }
  return true;
}

bool Esdf::isSphereFree(const Eigen::Vector3d& center, double radius, bool unknown_blocks) const {
  const double v = layer_.voxelSize();
  const core::VoxelIndex lo = core::voxelIndex(center - Eigen::Vector3d::Constant(radius), v);
  const core::VoxelIndex hi = core::voxelIndex(center + Eigen::Vector3d::Constant(radius), v);
  const double r2 = radius * radius;
  const Block<EsdfVoxel>* block = nullptr;
  bool cached = false;
  core::BlockIndex block_index = core::BlockIndex::Zero();
  for (int z = lo.z(); z <= hi.z(); ++z)
    for (int y = lo.y(); y <= hi.y(); ++y)
      for (int x = lo.x(); x <= hi.x(); ++x) {
        const core::VoxelIndex g(x, y, z);
        const double offset2 = (core::voxelCenter(g, v) - center).squaredNorm();
        if (offset2 > r2) continue;
        const core::BlockIndex b = core::blockIndex(g, kBlockSize);
        if (!cached || b != block_index) {
          block = layer_.block(b);
          block_index = b;
          cached = true;
        }
        const EsdfVoxel* e = block ? &block->voxelAt(g) : nullptr;
        if (!e || !e->observed) {
          if (unknown_blocks) return false;
          continue;
        }
        if (e->distance + std::sqrt(offset2) < radius) return false;
      }
  return true;
}

}  // namespace scx::maps
