#include "scx/maps/esdf.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "scx/core/voxel_sphere.h"

namespace scx::maps {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Site names: a cell's coordinates in the grid box, 10 bits per axis.
constexpr int kPackBits = 10;
constexpr int kPackMask = (1 << kPackBits) - 1;
int32_t pack(int x, int y, int z) { return x | (y << kPackBits) | (z << (2 * kPackBits)); }
int unpackX(int32_t s) { return s & kPackMask; }
int unpackY(int32_t s) { return (s >> kPackBits) & kPackMask; }
int unpackZ(int32_t s) { return s >> (2 * kPackBits); }
// Bits of a cell's entry in Esdf::site_: a site; a site whose surface point moved in this update.
constexpr uint8_t kSite = 1, kMoved = 2;

// Felzenszwalb & Huttenlocher's 1D transform, out(p) = min_q (p - q)^2 + in(q), along a line of n
// samples, giving the site of each minimum, at global coordinates origin + index (so that the
// arithmetic, and therefore the result, does not depend on where the grid box starts).
void lowerEnvelope(const double* in, const int32_t* in_site, int n, int origin, int32_t* out_site, int* sites,
                   double* bounds) {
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
  if (k < 0) {
    std::fill(out_site, out_site + n, -1);
    return;
  }
  bounds[k + 1] = kInf;
  int j = 0;
  for (int q = 0; q < n; ++q) {
    const double gq = origin + q;
    while (bounds[j + 1] < gq) ++j;
    out_site[q] = in_site[sites[j]];
  }
}

// The TSDF around one block, with a margin of two voxels (unallocated voxels unobserved), so that
// deriving the sites of the block and of the voxels one beyond it reads no hash map.
constexpr int kPadding = 2;
constexpr int kPadded = kBlockSize + 2 * kPadding;

class PaddedBlock {
 public:
  PaddedBlock(const Layer<TsdfVoxel>& tsdf, const core::BlockIndex& index, std::vector<TsdfVoxel>& voxels)
      : first_(index * kBlockSize - core::VoxelIndex::Constant(kPadding)), voxels_(voxels) {
    voxels_.assign(static_cast<size_t>(kPadded) * kPadded * kPadded, TsdfVoxel());
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const Block<TsdfVoxel>* block = tsdf.block(index + core::BlockIndex(dx, dy, dz));
          if (!block) continue;
          const core::VoxelIndex lo = block->firstVoxel().cwiseMax(first_);
          const core::VoxelIndex hi = (block->firstVoxel() + core::VoxelIndex::Constant(kBlockSize - 1))
                                          .cwiseMin(first_ + core::VoxelIndex::Constant(kPadded - 1));
          for (int z = lo.z(); z <= hi.z(); ++z)
            for (int y = lo.y(); y <= hi.y(); ++y) {
              const core::VoxelIndex row(lo.x(), y, z);
              std::copy_n(&block->voxelAt(row), hi.x() - lo.x() + 1, &voxels_[linear(row)]);
            }
        }
  }
  const TsdfVoxel& at(const core::VoxelIndex& g) const { return voxels_[linear(g)]; }

 private:
  size_t linear(const core::VoxelIndex& g) const {
    const core::VoxelIndex l = g - first_;
    return static_cast<size_t>(l.x() + kPadded * (l.y() + kPadded * l.z()));
  }
  core::VoxelIndex first_;
  std::vector<TsdfVoxel>& voxels_;
};

// Central differences of the TSDF over observed 6-neighbours (one-sided where only one side is
// observed), normalized; zero where no neighbour along any axis is observed.
Eigen::Vector3f tsdfNormal(const PaddedBlock& tsdf, const core::VoxelIndex& g) {
  const float distance = tsdf.at(g).distance;
  Eigen::Vector3f n;
  for (int axis = 0; axis < 3; ++axis) {
    core::VoxelIndex lo = g, hi = g;
    --lo[axis];
    ++hi[axis];
    const TsdfVoxel& l = tsdf.at(lo);
    const TsdfVoxel& h = tsdf.at(hi);
    const bool has_l = l.weight > 0.0f, has_h = h.weight > 0.0f;
    if (has_l && has_h)
      n[axis] = 0.5f * (h.distance - l.distance);
    else if (has_h)
      n[axis] = h.distance - distance;
    else if (has_l)
      n[axis] = distance - l.distance;
    else
      n[axis] = 0.0f;
  }
  const float norm = n.norm();
  return norm > 0.0f ? Eigen::Vector3f(n / norm) : Eigen::Vector3f::Zero();
}

// Whether g is a site (see esdf.h) and its distance to the surface: its own TSDF below one voxel, or
// the zero crossing towards a 6-neighbour behind the surface, whichever is smaller.
bool siteOffset(const PaddedBlock& tsdf, const core::VoxelIndex& g, double v, double& offset) {
  const TsdfVoxel& t = tsdf.at(g);
  if (t.weight <= 0.0f) return false;
  const float surface = static_cast<float>(v);
  // Within one voxel behind a surface: a site whose surface point lies in front of it, for surfaces
  // whose voxels in front were never observed (seen only at grazing angles).
  if (t.distance < 0.0f) {
    offset = t.distance;
    return t.distance > -surface;
  }
  offset = t.distance < surface ? t.distance : kInf;
  for (int axis = 0; axis < 3; ++axis)
    for (int step = -1; step <= 1; step += 2) {
      core::VoxelIndex nb = g;
      nb[axis] += step;
      const TsdfVoxel& behind = tsdf.at(nb);
      if (behind.weight > 0.0f && behind.distance < 0.0f)
        offset = std::min(offset, v * t.distance / (t.distance - behind.distance));
    }
  return offset != kInf;
}

// out = in | in shifted by -1 and +1 along the axis of `stride` (n cells), over all cells.
void dilateAlong(const std::vector<uint8_t>& in, std::vector<uint8_t>& out, ptrdiff_t stride, int n, ptrdiff_t period) {
  const ptrdiff_t cells = static_cast<ptrdiff_t>(in.size());
  if (stride == 1) {  // along rows
    for (ptrdiff_t row = 0; row < cells; row += n) {
      const uint8_t* i = &in[static_cast<size_t>(row)];
      uint8_t* o = &out[static_cast<size_t>(row)];
      o[0] = static_cast<uint8_t>(i[0] | (n > 1 ? i[1] : 0));
      for (int x = 1; x < n - 1; ++x) o[x] = i[x - 1] | i[x] | i[x + 1];
      if (n > 1) o[n - 1] = i[n - 2] | i[n - 1];
    }
    return;
  }
  // Across rows: each slab of `period` cells holds n rows of `stride` cells.
  for (ptrdiff_t slab = 0; slab < cells; slab += period)
    for (int i = 0; i < n; ++i) {
      const uint8_t* cur = &in[static_cast<size_t>(slab + i * stride)];
      const uint8_t* lo = i > 0 ? cur - stride : cur;
      const uint8_t* hi = i < n - 1 ? cur + stride : cur;
      uint8_t* o = &out[static_cast<size_t>(slab + i * stride)];
      for (ptrdiff_t k = 0; k < stride; ++k) o[k] = cur[k] | lo[k] | hi[k];
    }
}

}  // namespace

void EsdfOptions::check(const std::string& path) const {
  core::require(sphere_radius < max_distance, path + ".sphere_radius", "must be positive and below max_distance");
}

Esdf::Esdf(double voxel_size, const EsdfOptions& options) : options_(options), layer_(voxel_size) {
  options_.validate("esdf");
  reach_ = static_cast<int>(std::ceil(options_.max_distance / voxel_size - 1e-9));
  // Keys are squared centre distances (integers) plus a fraction below one that tells the sites
  // within 2^bits voxels apart: every minimum within R is unique, whatever the line, so that an
  // update finds the sites a rebuild finds.
  key_bits_ = 1;
  while ((1 << key_bits_) < 2 * (reach_ + 3)) ++key_bits_;
  key_fraction_ = std::ldexp(1.0, -3 * key_bits_);
}

size_t Esdf::siteCell(int32_t s) const {
  return static_cast<size_t>(unpackX(s) + unpackY(s) * stride_y_ + unpackZ(s) * stride_z_);
}

ptrdiff_t Esdf::cellOf(const core::VoxelIndex& g) const {
  const core::VoxelIndex l = g - grid_lo_;
  return l.x() + l.y() * stride_y_ + l.z() * stride_z_;
}

void Esdf::update(Layer<TsdfVoxel>& tsdf) {
  std::vector<core::BlockIndex> changed;
  core::VoxelIndex lo = core::VoxelIndex::Constant(std::numeric_limits<int>::max());
  core::VoxelIndex hi = core::VoxelIndex::Constant(std::numeric_limits<int>::min());
  for (auto& [index, block] : tsdf.blocks()) {
    lo = lo.cwiseMin(block->firstVoxel());
    hi = hi.cwiseMax(block->firstVoxel() + core::VoxelIndex::Constant(kBlockSize));
    if (block->updated) {
      changed.push_back(index);
      block->updated = false;
    }
  }
  if (changed.empty()) return;
  if (lo != grid_lo_ || hi - lo != grid_dims_) {
    recomputeAll(tsdf, lo, hi - lo);
    return;
  }
  const Eigen::Vector3i& n = grid_dims_;
  const int R = reach_ + 3;
  changed_sites_.clear();
  moved_sites_.clear();
  for (const core::BlockIndex& b : changed) deriveSites(tsdf, b, true);

  // The lines to redo (esdf.h), then the passes over them; the last marks the cells whose nearest
  // site changed.
  for (int pass = 0; pass < 3; ++pass) std::fill(lines_[pass].begin(), lines_[pass].end(), uint8_t{0});
  for (const int32_t s : changed_sites_) {
    const int x = unpackX(s), y = unpackY(s), z = unpackZ(s);
    const int x0 = std::max(0, x - R), x1 = std::min(n.x() - 1, x + R);
    lines_[0][static_cast<size_t>(y + n.y() * z)] = 1;
    std::fill(&lines_[1][static_cast<size_t>(x0 + n.x() * z)], &lines_[1][static_cast<size_t>(x1 + n.x() * z)] + 1,
              uint8_t{1});
    for (int yy = std::max(0, y - R); yy <= std::min(n.y() - 1, y + R); ++yy)
      std::fill(&lines_[2][static_cast<size_t>(x0 + n.x() * yy)], &lines_[2][static_cast<size_t>(x1 + n.x() * yy)] + 1,
                uint8_t{1});
  }
  std::fill(flags_.begin(), flags_.end(), uint8_t{0});
  for (int z = 0; z < n.z(); ++z)
    for (int y = 0; y < n.y(); ++y)
      if (lines_[0][static_cast<size_t>(y + n.y() * z)]) transformLine(0, y * stride_y_ + z * stride_z_, false);
  for (int z = 0; z < n.z(); ++z)
    for (int x = 0; x < n.x(); ++x)
      if (lines_[1][static_cast<size_t>(x + n.x() * z)]) transformLine(1, x + z * stride_z_, false);
  for (int y = 0; y < n.y(); ++y)
    for (int x = 0; x < n.x(); ++x)
      if (lines_[2][static_cast<size_t>(x + n.x() * y)]) transformLine(2, x + y * stride_y_, true);

  // The cells whose nearest site moved its surface point: those that matter lie within R of it, in
  // the block columns (x, y) within R + 1 of a changed block.
  if (!moved_sites_.empty()) {
    for (const int32_t s : moved_sites_) site_[siteCell(s)] |= kMoved;
    const int columns_x = n.x() / kBlockSize, columns_y = n.y() / kBlockSize;
    std::vector<uint8_t>& columns = lines_[0];  // reused: the x lines are done
    std::fill(columns.begin(), columns.end(), uint8_t{0});
    // Moved sites lie within one voxel of a changed block.
    const int reach_blocks = (R + 1 + kBlockSize - 1) / kBlockSize;
    for (const core::BlockIndex& b : changed) {
      const core::BlockIndex c = b - grid_lo_ / kBlockSize;
      for (int by = std::max(0, c.y() - reach_blocks); by <= std::min(columns_y - 1, c.y() + reach_blocks); ++by)
        for (int bx = std::max(0, c.x() - reach_blocks); bx <= std::min(columns_x - 1, c.x() + reach_blocks); ++bx)
          columns[static_cast<size_t>(bx + columns_x * by)] = 1;
    }
    // Row by row in memory order; neighbours mostly share their nearest site, looked up once.
    for (int z = 0; z < n.z(); ++z)
      for (int y = 0; y < n.y(); ++y) {
        const uint8_t* column = &columns[static_cast<size_t>(columns_x * (y / kBlockSize))];
        const size_t row = static_cast<size_t>(y * stride_y_ + z * stride_z_);
        const int32_t* nearest = &nearest_[2][row];
        uint8_t* flags = &flags_[row];
        int32_t last = -1;
        bool moved = false;
        for (int bx = 0; bx < columns_x; ++bx) {
          if (!column[bx]) continue;
          for (int x = bx * kBlockSize; x < (bx + 1) * kBlockSize; ++x) {
            const int32_t s = nearest[x];
            if (s != last) {
              last = s;
              moved = s >= 0 && (site_[siteCell(s)] & kMoved);
            }
            if (moved) flags[x] = 1;
          }
        }
      }
    for (const int32_t s : moved_sites_) site_[siteCell(s)] &= kSite;
  }

  // A voxel's distance reads the nearest sites of its 26 neighbours: the flags, dilated by one.
  dilateAlong(flags_, dilated_, 1, n.x(), n.x());
  dilateAlong(dilated_, flags_, stride_y_, n.y(), stride_z_);
  dilateAlong(flags_, dilated_, stride_z_, n.z(), static_cast<ptrdiff_t>(flags_.size()));
  const uint64_t revision = nextBlockRevision();
  for (auto& [index, block] : tsdf.blocks()) {
    Block<EsdfVoxel>& out = layer_.allocateBlock(index);
    const core::VoxelIndex first = block->firstVoxel();
    for (int z = 0; z < kBlockSize; ++z)
      for (int y = 0; y < kBlockSize; ++y) {
        const core::VoxelIndex row = first + core::VoxelIndex(0, y, z);
        const uint8_t* dirty = &dilated_[static_cast<size_t>(cellOf(row))];
        for (int x = 0; x < kBlockSize; ++x)
          if (dirty[x]) {
            computeVoxel(*block, row + core::VoxelIndex(x, 0, 0), out);
            out.revision = revision;
          }
      }
  }
  // The voxels whose own observation changed (behind a surface, their TSDF distance).
  for (const core::BlockIndex& b : changed) {
    const Block<TsdfVoxel>& block = *tsdf.block(b);
    Block<EsdfVoxel>& out = layer_.allocateBlock(b);
    for (int i = 0; i < kBlockVoxels; ++i) {
      const TsdfVoxel& t = block.voxel(i);
      const EsdfVoxel& e = out.voxel(i);
      const bool observed = t.weight > 0.0f;
      const bool same =
          observed ? e.observed && (t.distance < 0.0f ? e.distance == t.distance : e.distance >= 0.0f) : !e.observed;
      if (!same) {
        computeVoxel(block, block.firstVoxel() + Block<TsdfVoxel>::local(i), out);
        out.revision = revision;
      }
    }
  }
}

void Esdf::rebuild(const Layer<TsdfVoxel>& tsdf) {
  layer_.clear();
  grid_dims_.setZero();
  if (tsdf.blockCount() == 0) return;
  core::VoxelIndex lo = core::VoxelIndex::Constant(std::numeric_limits<int>::max());
  core::VoxelIndex hi = core::VoxelIndex::Constant(std::numeric_limits<int>::min());
  for (const auto& kv : tsdf.blocks()) {
    lo = lo.cwiseMin(kv.second->firstVoxel());
    hi = hi.cwiseMax(kv.second->firstVoxel() + core::VoxelIndex::Constant(kBlockSize));
  }
  recomputeAll(tsdf, lo, hi - lo);
}

void Esdf::recomputeAll(const Layer<TsdfVoxel>& tsdf, const core::VoxelIndex& lo, const Eigen::Vector3i& dims) {
  core::require((dims.array() <= kPackMask + 1).all(), "esdf", "map too large (more than 1024 voxels along an axis)");
  const double longest = dims.maxCoeff();
  core::require(3.0 * longest * longest < std::ldexp(1.0, 52 - 3 * key_bits_), "esdf",
                "region too large for exact distance keys");
  grid_lo_ = lo;
  grid_dims_ = dims;
  stride_y_ = dims.x();
  stride_z_ = static_cast<ptrdiff_t>(dims.x()) * dims.y();
  const size_t cells = static_cast<size_t>(stride_z_) * static_cast<size_t>(dims.z());
  for (auto& pass : nearest_) pass.assign(cells, -1);
  site_.assign(cells, 0);
  to_surface_.assign(cells, Eigen::Vector3f::Zero());
  flags_.assign(cells, 0);
  dilated_.assign(cells, 0);
  lines_[0].assign(static_cast<size_t>(dims.y()) * dims.z(), 0);
  lines_[1].assign(static_cast<size_t>(dims.x()) * dims.z(), 0);
  lines_[2].assign(static_cast<size_t>(dims.x()) * dims.y(), 0);
  const int n = dims.maxCoeff();
  parabolas_.resize(static_cast<size_t>(n) + 1);
  bounds_.resize(static_cast<size_t>(n) + 2);
  line_.resize(static_cast<size_t>(n));
  line_sites_.resize(2 * static_cast<size_t>(n));

  for (const auto& kv : tsdf.blocks()) deriveSites(tsdf, kv.first, false);
  for (int z = 0; z < dims.z(); ++z)
    for (int y = 0; y < dims.y(); ++y) transformLine(0, y * stride_y_ + z * stride_z_, false);
  for (int z = 0; z < dims.z(); ++z)
    for (int x = 0; x < dims.x(); ++x) transformLine(1, x + z * stride_z_, false);
  for (int y = 0; y < dims.y(); ++y)
    for (int x = 0; x < dims.x(); ++x) transformLine(2, x + y * stride_y_, false);
  for (const auto& [index, block] : tsdf.blocks()) {
    Block<EsdfVoxel>& out = layer_.allocateBlock(index);
    for (int i = 0; i < kBlockVoxels; ++i) computeVoxel(*block, block->firstVoxel() + Block<TsdfVoxel>::local(i), out);
    Layer<EsdfVoxel>::touch(out);
  }
}

void Esdf::deriveSites(const Layer<TsdfVoxel>& tsdf, const core::BlockIndex& index, bool ring) {
  const PaddedBlock padded(tsdf, index, padded_);
  const double v = layer_.voxelSize();
  const int margin = ring ? 1 : 0;
  const core::VoxelIndex first = index * kBlockSize;
  const core::VoxelIndex lo = (first - core::VoxelIndex::Constant(margin)).cwiseMax(grid_lo_);
  const core::VoxelIndex hi = (first + core::VoxelIndex::Constant(kBlockSize - 1 + margin))
                                  .cwiseMin(grid_lo_ + grid_dims_ - core::VoxelIndex::Ones());
  for (int z = lo.z(); z <= hi.z(); ++z)
    for (int y = lo.y(); y <= hi.y(); ++y)
      for (int x = lo.x(); x <= hi.x(); ++x) {
        const core::VoxelIndex g(x, y, z);
        double offset = 0.0;
        const bool site = siteOffset(padded, g, v, offset);
        const size_t c = static_cast<size_t>(cellOf(g));
        const Eigen::Vector3i l = g - grid_lo_;
        if (site != ((site_[c] & kSite) != 0)) {
          site_[c] = site ? kSite : 0;
          changed_sites_.push_back(pack(l.x(), l.y(), l.z()));
        }
        if (!site) continue;
        const Eigen::Vector3f to_surface = -static_cast<float>(offset) * tsdfNormal(padded, g);
        if (to_surface != to_surface_[c]) {
          to_surface_[c] = to_surface;
          moved_sites_.push_back(pack(l.x(), l.y(), l.z()));
        }
      }
}

void Esdf::transformLine(int pass, ptrdiff_t first, bool flag) {
  const Eigen::Vector3i& n = grid_dims_;
  const ptrdiff_t strides[3] = {1, stride_y_, stride_z_};
  const ptrdiff_t stride = strides[pass];
  const int length = n[pass];
  const Eigen::Vector3i l0(static_cast<int>(first % stride_y_), static_cast<int>((first / stride_y_) % n.y()),
                           static_cast<int>(first / stride_z_));
  const int mask = (1 << key_bits_) - 1;
  int32_t* in_site = line_sites_.data();
  int32_t* out_site = line_sites_.data() + length;
  // The keys entering this pass: from the sites (pass 0) or from the previous pass' nearest sites,
  // the squared distance over the axes done so far plus the site's fraction.
  for (int q = 0; q < length; ++q) {
    const size_t c = static_cast<size_t>(first + q * stride);
    Eigen::Vector3i l = l0;
    l[pass] += q;
    int32_t s;
    if (pass == 0)
      s = site_[c] & kSite ? pack(l.x(), l.y(), l.z()) : -1;
    else
      s = nearest_[pass - 1][c];
    in_site[q] = s;
    if (s < 0) {
      line_[static_cast<size_t>(q)] = kInf;
      continue;
    }
    const int sx = unpackX(s), sy = unpackY(s), sz = unpackZ(s);
    const Eigen::Vector3i g = grid_lo_ + Eigen::Vector3i(sx, sy, sz);
    double key = key_fraction_ * (((g.x() & mask) << (2 * key_bits_)) | ((g.y() & mask) << key_bits_) | (g.z() & mask));
    if (pass >= 1) key += static_cast<double>((l.x() - sx) * (l.x() - sx));
    if (pass >= 2) key += static_cast<double>((l.y() - sy) * (l.y() - sy));
    line_[static_cast<size_t>(q)] = key;
  }
  lowerEnvelope(line_.data(), in_site, length, grid_lo_[pass] + l0[pass], out_site, parabolas_.data(), bounds_.data());
  std::vector<int32_t>& nearest = nearest_[pass];
  for (int q = 0; q < length; ++q) {
    const size_t c = static_cast<size_t>(first + q * stride);
    if (flag && nearest[c] != out_site[q]) flags_[c] = 1;
    nearest[c] = out_site[q];
  }
}

void Esdf::computeVoxel(const Block<TsdfVoxel>& block, const core::VoxelIndex& g, Block<EsdfVoxel>& out) const {
  const TsdfVoxel& t = block.voxelAt(g);
  EsdfVoxel& e = out.voxelAt(g);
  e.observed = t.weight > 0.0f;
  if (!e.observed) {
    e.distance = 0.0f;
    return;
  }
  if (t.distance < 0.0f) {
    e.distance = t.distance;
    return;
  }
  // The distance of a free voxel: to the nearest surface point among the nearest sites of it and its
  // 26 neighbours (a site removed since, stale beyond R, counts nothing).
  const float max_distance = static_cast<float>(options_.max_distance);
  const float voxel = static_cast<float>(layer_.voxelSize());
  const Eigen::Vector3i l = g - grid_lo_;
  const Eigen::Vector3i lo = (l.array() > 0).select(Eigen::Vector3i::Constant(-1), 0);
  const Eigen::Vector3i hi = (l.array() < grid_dims_.array() - 1).select(Eigen::Vector3i::Constant(1), 0);
  const int32_t* centre = &nearest_[2][static_cast<size_t>(cellOf(g))];
  // Neighbours mostly share their nearest site: one repeating the last is measured once.
  float best2 = max_distance * max_distance;
  int32_t last = -1;
  for (int dz = lo.z(); dz <= hi.z(); ++dz)
    for (int dy = lo.y(); dy <= hi.y(); ++dy) {
      const int32_t* row = centre + dz * stride_z_ + dy * stride_y_;
      for (int dx = lo.x(); dx <= hi.x(); ++dx) {
        const int32_t s = row[dx];
        if (s < 0 || s == last) continue;
        last = s;
        const size_t c = siteCell(s);
        if (!(site_[c] & kSite)) continue;
        const Eigen::Vector3i site(unpackX(s), unpackY(s), unpackZ(s));
        best2 = std::min(best2, ((l - site).cast<float>() * voxel - to_surface_[c]).squaredNorm());
      }
    }
  e.distance = std::sqrt(best2);
}

bool Esdf::distanceAt(const core::VoxelIndex& v, double& d) const {
  const EsdfVoxel* e = layer_.voxel(v);
  if (!e || !e->observed) return false;
  d = e->distance;
  return true;
}

void Esdf::distanceRow(const core::VoxelIndex& first, int count, float none, float* out) const {
  layer_.visitRow(first, count, [&](const EsdfVoxel* voxels, int k, int n) {
    for (int i = 0; i < n; ++i) out[k + i] = voxels && voxels[i].observed ? voxels[i].distance : none;
  });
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
    if (has_lo && has_hi)
      g[axis] = (dh - dl) / (2.0 * layer_.voxelSize());
    else if (has_hi)
      g[axis] = (dh - dc) / layer_.voxelSize();
    else if (has_lo)
      g[axis] = (dc - dl) / layer_.voxelSize();
    else
      g[axis] = 0.0;
  }
  return true;
}

bool Esdf::isSphereFree(const Eigen::Vector3d& center, double radius, bool unknown_blocks) const {
  const Block<EsdfVoxel>* block = nullptr;
  bool cached = false;
  core::BlockIndex block_index = core::BlockIndex::Zero();
  return core::everyVoxelInSphere(center, radius, layer_.voxelSize(), [&](const core::VoxelIndex& g, double offset2) {
    const core::BlockIndex b = core::blockIndex(g, kBlockSize);
    if (!cached || b != block_index) {
      block = layer_.block(b);
      block_index = b;
      cached = true;
    }
    const EsdfVoxel* e = block ? &block->voxelAt(g) : nullptr;
    if (!e || !e->observed) return !unknown_blocks;
    return !(e->distance + std::sqrt(offset2) < radius);
  });
}

}  // namespace scx::maps
