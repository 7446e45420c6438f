#include "scx/maps/esdf.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace scx::maps {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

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
// samples `stride` apart, carrying the site of the minimum along, at global coordinates origin +
// index (so that the arithmetic, and therefore the result, does not depend on where the box of the
// transform starts). The line is worked on in a contiguous copy: the strided passes would otherwise
// miss the cache on every read.
void transformLine(double* f, int32_t* site_of, int n, ptrdiff_t stride, int origin, std::vector<int>& sites,
                   std::vector<double>& bounds, std::vector<double>& line, std::vector<int32_t>& line_sites) {
  double* in = line.data();
  double* out = line.data() + n;
  int32_t* in_site = line_sites.data();
  int32_t* out_site = line_sites.data() + n;
  bool any = false;
  for (int q = 0; q < n; ++q) {
    in[q] = f[q * stride];
    in_site[q] = site_of[q * stride];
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
    out_site[q] = in_site[sites[j]];
  }
  for (int q = 0; q < n; ++q) {
    f[q * stride] = out[q];
    site_of[q * stride] = out_site[q];
  }
}

// The TSDF voxel at g of `block` or, outside it, of the layer (null where unallocated).
const TsdfVoxel* tsdfVoxel(const Layer<TsdfVoxel>& tsdf, const Block<TsdfVoxel>& block, const core::VoxelIndex& g) {
  const Eigen::Vector3i local = g - block.firstVoxel();
  const bool inside = (local.array() >= 0).all() && (local.array() < kBlockSize).all();
  return inside ? &block.voxelAt(g) : tsdf.voxel(g);
}

// Central differences of the TSDF over observed 6-neighbours (one-sided where only one side is
// observed), normalized; zero where no neighbour along any axis is observed.
Eigen::Vector3f tsdfNormal(const Layer<TsdfVoxel>& tsdf, const Block<TsdfVoxel>& block, const core::VoxelIndex& g) {
  const float distance = block.voxelAt(g).distance;
  Eigen::Vector3f n;
  for (int axis = 0; axis < 3; ++axis) {
    core::VoxelIndex lo = g, hi = g;
    --lo[axis];
    ++hi[axis];
    const TsdfVoxel* l = tsdfVoxel(tsdf, block, lo);
    const TsdfVoxel* h = tsdfVoxel(tsdf, block, hi);
    const bool has_l = l && l->weight > 0.0f, has_h = h && h->weight > 0.0f;
    if (has_l && has_h) n[axis] = 0.5f * (h->distance - l->distance);
    else if (has_h) n[axis] = h->distance - distance;
    else if (has_l) n[axis] = distance - l->distance;
    else n[axis] = 0.0f;
  }
  const float norm = n.norm();
  return norm > 0.0f ? Eigen::Vector3f(n / norm) : Eigen::Vector3f::Zero();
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
  // The margins of esdf.h: sites change within one voxel of a changed block, a distance can change
  // within reach + 5 of a changed site, and a voxel's neighbours find their nearest site within
  // reach + 3 of them.
  const VoxelBox out = blockBounds(changed).dilated(reach + 6).intersect(allocated);
  const VoxelBox box = out.dilated(reach + 4).intersect(allocated);
  const Eigen::Vector3i n = box.size();
  const ptrdiff_t sx = 1, sy = n.x(), sz = static_cast<ptrdiff_t>(n.x()) * n.y();
  const size_t cells = static_cast<size_t>(sz) * n.z();
  // Keys are squared centre distances (integers) plus a fraction below one that tells the sites
  // within 2^bits voxels apart: every minimum is unique, whatever the box, so that an update finds
  // the sites a rebuild finds. The sums stay exact below 2^52.
  int bits = 1;
  while ((1 << bits) < 2 * (reach + 3)) ++bits;
  const double longest_line = n.maxCoeff();
  core::require(3.0 * longest_line * longest_line < std::ldexp(1.0, 52 - 3 * bits), "esdf",
                "region too large for exact distance keys");
  const int mask = (1 << bits) - 1;
  const double fraction = std::ldexp(1.0, -3 * bits);
  grid_.assign(cells, kInf);
  nearest_.assign(cells, -1);
  sites_.clear();
  const auto cell = [&](const core::VoxelIndex& g) {
    const Eigen::Vector3i l = g - box.lo;
    return l.x() * sx + l.y() * sy + l.z() * sz;
  };
  // Surface voxels (see esdf.h) and their distance to the surface: their own below one voxel, or the
  // zero crossing towards a neighbour behind the surface, whichever is smaller; held in the grid
  // until the sites are made. The crossings are found from the (few) voxels behind surfaces, also
  // just outside the box.
  const float surface = static_cast<float>(v);
  // Each cell is listed once, when it is first entered, so that the sites are made from the list
  // rather than from a scan of the region.
  candidates_.clear();
  const auto enter = [&](const core::VoxelIndex& g, double offset) {
    const ptrdiff_t c = cell(g);
    double& key = grid_[c];
    if (key == kInf) candidates_.push_back({g, c});
    key = std::min(key, offset);
  };
  const VoxelBox around = box.dilated(1);
  for (const auto& [index, block] : tsdf.blocks()) {
    const VoxelBox b = VoxelBox{index * kBlockSize, index * kBlockSize + Eigen::Vector3i::Constant(kBlockSize - 1)}
                           .intersect(around);
    if (b.empty()) continue;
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
          // Within one voxel behind a surface: a site whose surface point lies in front of it, for
          // surfaces whose voxels in front were never observed (seen only at grazing angles).
          if (t.distance > -surface && box.contains(g)) enter(g, t.distance);
          for (int axis = 0; axis < 3; ++axis)
            for (int step = -1; step <= 1; step += 2) {
              core::VoxelIndex nb = g;
              nb[axis] += step;
              if (!box.contains(nb)) continue;
              const TsdfVoxel* front = tsdfVoxel(tsdf, *block, nb);
              if (front && front->weight > 0.0f && front->distance >= 0.0f)
                enter(nb, v * front->distance / (front->distance - t.distance));
            }
        }
  }
  // Each site's surface point: its distance to the surface along the TSDF's normal. (Site ids follow
  // the candidates' order; no result depends on them.)
  const Block<TsdfVoxel>* site_block = nullptr;
  for (const Candidate& candidate : candidates_) {
    const core::VoxelIndex& g = candidate.voxel;
    const core::BlockIndex b = core::blockIndex(g, kBlockSize);
    if (!site_block || site_block->index() != b) site_block = tsdf.block(b);
    const ptrdiff_t c = candidate.cell;
    const float offset = static_cast<float>(grid_[c]);
    nearest_[c] = static_cast<int32_t>(sites_.size());
    sites_.push_back({g, -offset * tsdfNormal(tsdf, *site_block, g)});
    grid_[c] = fraction * (((g.x() & mask) << (2 * bits)) | ((g.y() & mask) << bits) | (g.z() & mask));
  }
  const int longest = n.maxCoeff();
  parabolas_.resize(longest + 1);
  bounds_.resize(longest + 2);
  line_.resize(2 * static_cast<size_t>(longest));
  line_sites_.resize(2 * static_cast<size_t>(longest));
  const auto pass = [&](int n_line, ptrdiff_t stride, int origin, int n_a, ptrdiff_t sa, int n_b, ptrdiff_t sb) {
    for (int b = 0; b < n_b; ++b)
      for (int a = 0; a < n_a; ++a)
        transformLine(&grid_[a * sa + b * sb], &nearest_[a * sa + b * sb], n_line, stride, origin, parabolas_,
                      bounds_, line_, line_sites_);
  };
  pass(n.x(), sx, box.lo.x(), n.y(), sy, n.z(), sz);
  pass(n.y(), sy, box.lo.y(), n.x(), sx, n.z(), sz);
  pass(n.z(), sz, box.lo.z(), n.x(), sx, n.y(), sy);

  // The distance of a free voxel: to the nearest surface point among the nearest sites of it and its
  // 26 neighbours.
  const float max_distance = static_cast<float>(options_.max_distance);
  const float voxel = static_cast<float>(v);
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
            continue;
          }
          if (t.distance < 0.0f) {
            e.distance = t.distance;
            continue;
          }
          const Eigen::Vector3i l = g - box.lo;
          const Eigen::Vector3i lo = (l.array() > 0).select(Eigen::Vector3i::Constant(-1), 0);
          const Eigen::Vector3i hi = (l.array() < n.array() - 1).select(Eigen::Vector3i::Constant(1), 0);
          // Neighbours along x mostly share their nearest site: a repeated one is measured once.
          float best2 = max_distance * max_distance;
          for (int dz = lo.z(); dz <= hi.z(); ++dz)
            for (int dy = lo.y(); dy <= hi.y(); ++dy)
              for (int dx = lo.x(), last = -1; dx <= hi.x(); ++dx) {
                const int32_t id = nearest_[(l.x() + dx) * sx + (l.y() + dy) * sy + (l.z() + dz) * sz];
                if (id < 0 || id == last) continue;
                last = id;
                const Site& s = sites_[id];
                best2 = std::min(best2, ((g - s.voxel).cast<float>() * voxel - s.to_surface).squaredNorm());
              }
          e.distance = std::sqrt(best2);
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
