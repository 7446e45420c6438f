#include "scx/planners/ray_caster.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <sstream>

#include "scx/core/error.h"

namespace scx::planners {

using core::Source;
using core::VoxelState;

namespace {

// The coarsest rays are at most this far apart (radians): the grid of level 0.
constexpr double kCoarsestSpacing = 0.25 * M_PI;

}  // namespace

RayCaster::RayCaster(const PlanningMap& map, const RayCastingOptions& options, int sections)
    : map_(map), options_(options), sections_(sections) {
  options.validate("planner.gain.ray_casting");
  core::require(sections >= 1, "planner.gain.yaw_sections", "must be at least 1");
  const bool predicted_blocks = rayCastingModeEntry(options.mode, "planner.gain.ray_casting.mode").predicted_blocks;
  for (int c = 0; c < kVoxelCodes; ++c) {
    const VoxelCode code = static_cast<VoxelCode>(c);
    blocks_[c] = codeState(code) == VoxelState::Occupied && (codeSource(code) != Source::Predicted || predicted_blocks);
  }
  const double half_vfov = 0.5 * options.vertical_fov_deg * M_PI / 180.0;
  tan_half_vfov_ = std::tan(half_vfov);

  // Levels: the finest has rays ray_spacing voxels apart at the range; each coarser level has twice
  // the spacing and covers half the distances.
  const double v = map.voxelSize();
  const double finest = options.ray_spacing * v / options.range;
  const int finest_level = std::max(0, static_cast<int>(std::ceil(std::log2(kCoarsestSpacing / finest))));
  const double coarsest = finest * std::ldexp(1.0, finest_level);
  const int azimuths0 = std::max(4, static_cast<int>(std::ceil(2.0 * M_PI / coarsest)));
  const int intervals0 = std::max(1, static_cast<int>(std::ceil(2.0 * half_vfov / coarsest)));
  levels_.resize(static_cast<size_t>(finest_level) + 1);
  for (int k = 0; k <= finest_level; ++k) {
    Level& level = levels_[static_cast<size_t>(k)];
    level.azimuths = azimuths0 << k;
    const int intervals = intervals0 << k;
    level.elevations = intervals + 1;
    level.d_azimuth = 2.0 * M_PI / level.azimuths;
    level.d_elevation = 2.0 * half_vfov / intervals;
    level.t_end = k == finest_level ? options.range + v : std::ldexp(options.range, k - finest_level);
    level.t_begin = k == 0 ? 0.0 : std::ldexp(options.range, k - 1 - finest_level);
    for (int e = 0; e < level.elevations; ++e) {
      const double el = -half_vfov + e * level.d_elevation;
      const double rows = (e == 0 || e == intervals) ? 0.5 : 1.0;
      for (int a = 0; a < level.azimuths; ++a) {
        const double az = a * level.d_azimuth;
        level.directions.emplace_back(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
        level.solid_angle.push_back(rows * level.d_azimuth * level.d_elevation * std::cos(el));
      }
    }
  }
  for (int j = 0; j <= sections; ++j) {
    const double az = 2.0 * M_PI * j / sections;
    section_bounds_.emplace_back(std::cos(az), std::sin(az));
  }
  stamp_.assign(map.size(), 0);
  for (auto& listed : listed_) listed.assign(map.changes().blockCount(), Listed{});
  const core::VoxelIndex corner = core::blockIndex(map.origin(), maps::kBlockSize) * maps::kBlockSize;
  for (int axis = 0; axis < 3; ++axis)
    for (int l = 0; l < map.dims()[axis]; ++l) {
      // The shares of the voxel l along `axis` from the corner of the origin's block.
      core::VoxelIndex v = corner;
      v[axis] = map.origin()[axis] + l;
      block_share_[axis].push_back(
          static_cast<uint32_t>(map.changes().blockLinear(core::blockIndex(v, maps::kBlockSize))));
      cell_share_[axis].push_back(static_cast<uint32_t>(MapChanges::cellInBlock(v)));
    }
}

int RayCaster::sectionOf(double dx, double dy, int j) const {
  if (sections_ <= 2) {
    double az = std::atan2(dy, dx);
    if (az < 0.0) az += 2.0 * M_PI;
    return std::min(sections_ - 1, static_cast<int>(az / (2.0 * M_PI) * sections_));
  }
  // Exact side tests against the boundary directions, walking from the guess.
  const auto left_of = [&](int b) {
    const Eigen::Vector2d& u = section_bounds_[static_cast<size_t>(b)];
    return u.x() * dy - u.y() * dx;
  };
  for (int k = 0; k < sections_ && left_of(j) < 0.0; ++k) j = (j + sections_ - 1) % sections_;
  for (int k = 0; k < sections_ && left_of(j + 1) >= 0.0; ++k) j = (j + 1) % sections_;
  return j;
}

bool RayCaster::inView(const Eigen::Vector3d& d) const {
  return d.squaredNorm() <= options_.range * options_.range &&
         d.z() * d.z() <= tan_half_vfov_ * tan_half_vfov_ * (d.x() * d.x() + d.y() * d.y());
}

void RayCaster::cast(const Eigen::Vector3d& origin, const float* value, GainWeight gain_weight, double* section_sums,
                     std::vector<VisibleVoxel>* visible, CellsRead* cells) {
  if (visible) visible->clear();
  if (cells) {
    cells->all.clear();
    cells->coarse.clear();
  }
  walkRays(origin, value, gain_weight, section_sums, visible, cells, nullptr);
}

void RayCaster::markNear(const Eigen::Vector3d& origin, const std::vector<MapChanges::BlockCells>& changed) {
  const Level& finest = levels_.back();
  std::vector<uint8_t>& near = walked_.near.back();
  std::fill(near.begin(), near.end(), 0);
  const double v = map_.voxelSize();
  const double half_vfov = 0.5 * options_.vertical_fov_deg * M_PI / 180.0;
  // A cell lies within the sphere of its half diagonal around its centre (with a margin for the
  // rounding of the walks); a ray through it points within the sphere's cone of directions.
  const double radius = (0.5 * std::sqrt(3.0) * MapChanges::kCellSize + 0.01) * v;
  constexpr double kMargin = 1e-9;  // [rad]
  for (const MapChanges::BlockCells& b : changed)
    for (size_t w = 0; w < b.cells.size(); ++w)
      for (uint64_t bits = b.cells[w]; bits != 0; bits &= bits - 1) {
        const int cell = static_cast<int>(64 * w) + __builtin_ctzll(bits);
        const Eigen::Vector3d centre = (map_.changes().cellFirstVoxel(b.block, cell).cast<double>() +
                                        Eigen::Vector3d::Constant(0.5 * MapChanges::kCellSize)) *
                                       v;
        const Eigen::Vector3d d = centre - origin;
        const double distance = d.norm();
        if (distance <= 2.0 * radius) {  // around the sensor: every direction
          std::fill(near.begin(), near.end(), 1);
          return;
        }
        const double cone = std::asin(radius / distance) + kMargin;
        const double elevation = std::atan2(d.z(), std::hypot(d.x(), d.y()));
        const int e0 = std::max(0, static_cast<int>(std::ceil((elevation - cone + half_vfov) / finest.d_elevation)));
        const int e1 = std::min(finest.elevations - 1,
                                static_cast<int>(std::floor((elevation + cone + half_vfov) / finest.d_elevation)));
        if (e0 > e1) continue;
        // The azimuths of the cone: sin(half width) = sin(cone) / cos(elevation), at the cone's steepest.
        const double steepest = std::abs(elevation) + cone;
        const bool around = steepest >= 0.5 * M_PI || std::sin(cone) >= std::cos(steepest);
        const double width = around ? M_PI : std::asin(std::sin(cone) / std::cos(steepest)) + kMargin;
        const double azimuth = std::atan2(d.y(), d.x());
        const int a0 = static_cast<int>(std::ceil((azimuth - width) / finest.d_azimuth));
        const int a1 =
            around ? a0 + finest.azimuths - 1 : static_cast<int>(std::floor((azimuth + width) / finest.d_azimuth));
        for (int e = e0; e <= e1; ++e)
          for (int a = a0; a <= a1; ++a)
            near[static_cast<size_t>(e) * finest.azimuths +
                 static_cast<size_t>(((a % finest.azimuths) + finest.azimuths) % finest.azimuths)] = 1;
      }
}

bool RayCaster::castsNothing(const Eigen::Vector3d& origin, const float* value, GainWeight gain_weight,
                             const std::vector<MapChanges::BlockCells>& changed, CellsRead& cells) {
  if (walked_.near.empty()) {
    for (const Level& level : levels_)
      walked_.near.emplace_back(static_cast<size_t>(level.azimuths) * level.elevations);
    changed_stamp_.assign(map_.changes().blockCount() * MapChanges::kCellsPerBlock, 0);
  }
  if (++walked_.stamp == 0) {
    std::fill(changed_stamp_.begin(), changed_stamp_.end(), 0);
    walked_.stamp = 1;
  }
  for (const MapChanges::BlockCells& b : changed)
    for (size_t w = 0; w < b.cells.size(); ++w)
      for (uint64_t bits = b.cells[w]; bits != 0; bits &= bits - 1)
        changed_stamp_[b.block * MapChanges::kCellsPerBlock + 64 * w + static_cast<size_t>(__builtin_ctzll(bits))] =
            walked_.stamp;
  markNear(origin, changed);
  // A coarser ray is near where one of its descendants on the finest level is.
  const int finest = static_cast<int>(levels_.size()) - 1;
  for (int k = finest - 1; k >= 0; --k) {
    const Level& level = levels_[static_cast<size_t>(k)];
    const Level& finer = levels_[static_cast<size_t>(k) + 1];
    std::vector<uint8_t>& near = walked_.near[static_cast<size_t>(k)];
    std::fill(near.begin(), near.end(), 0);
    for (int e = 0; e < finer.elevations; ++e)
      for (int a = 0; a < finer.azimuths; ++a)
        near[static_cast<size_t>(e / 2) * level.azimuths + static_cast<size_t>(a / 2)] |=
            walked_.near[static_cast<size_t>(k) + 1][static_cast<size_t>(e) * finer.azimuths + static_cast<size_t>(a)];
  }
  return walkRays(origin, value, gain_weight, nullptr, nullptr, &cells, &walked_);
}

bool RayCaster::walkRays(const Eigen::Vector3d& origin, const float* value, GainWeight gain_weight,
                         double* section_sums, std::vector<VisibleVoxel>* visible, CellsRead* cells,
                         const Walked* walked) {
  if (!map_.containsPoint(origin)) return true;
  if (++cast_id_ == 0) {  // wrapped: forget all stamps
    std::fill(stamp_.begin(), stamp_.end(), 0);
    for (auto& listed : listed_) std::fill(listed.begin(), listed.end(), Listed{});
    cast_id_ = 1;
  }
  if (walked) {  // the cells listed already
    for (size_t i = 0; i < cells->all.size(); ++i)
      listed_[0][cells->all[i].block] = {cast_id_, static_cast<uint32_t>(i)};
    for (size_t i = 0; i < cells->coarse.size(); ++i)
      listed_[1][cells->coarse[i].block] = {cast_id_, static_cast<uint32_t>(i)};
  }
  const double v = map_.voxelSize();
  const double v2 = v * v, v3 = v2 * v;
  const Eigen::Vector3i dims = map_.dims();
  const core::VoxelIndex grid_first = map_.origin();
  const Eigen::Vector3d grid_origin = map_.origin().cast<double>() * v;                      // world corner of voxel 0
  const Eigen::Vector3d corner = grid_origin + Eigen::Vector3d::Constant(0.5 * v) - origin;  // voxel 0's centre
  const long stride[3] = {1, static_cast<long>(map_.strideY()), static_cast<long>(map_.strideZ())};
  const VoxelCode* codes = map_.codes();
  const float* probabilities = map_.probabilities();
  const int finest = static_cast<int>(levels_.size()) - 1;

  stack_.clear();
  for (int e = 0; e < levels_[0].elevations; ++e)
    for (int a = 0; a < levels_[0].azimuths; ++a) stack_.push_back({0, a, e, 0.0});

  while (!stack_.empty()) {
    const Ray ray = stack_.back();
    stack_.pop_back();
    const Level& level = levels_[static_cast<size_t>(ray.level)];
    const size_t dir = static_cast<size_t>(ray.elevation) * level.azimuths + ray.azimuth;
    // Where neither the ray's start nor anything its descendants pass moved, they walk as before.
    if (walked && !ray.moved && !walked->near[static_cast<size_t>(ray.level)][dir]) continue;
    ++rays_cast_;
    bool moves = ray.moved;  // whether the walk read a changed cell (castsNothing)
    const Eigen::Vector3d& d = level.directions[dir];
    const double solid_angle = level.solid_angle[dir];
    const double t0 = ray.t_begin, t1 = level.t_end;
    const bool refinable = ray.level < finest;

    // Voxel traversal (Amanatides & Woo) from the point at t0, in grid coordinates.
    const Eigen::Vector3d q = (origin + d * t0 - grid_origin) / v;
    int l[3], step[3];
    double t_max[3], t_delta[3];
    bool inside = true;
    for (int i = 0; i < 3; ++i) {
      l[i] = static_cast<int>(std::floor(q[i]));
      inside &= l[i] >= 0 && l[i] < dims[i];
      step[i] = d[i] > 0.0 ? 1 : -1;
      if (d[i] != 0.0) {
        const double boundary = d[i] > 0.0 ? l[i] + 1.0 : static_cast<double>(l[i]);
        t_max[i] = t0 + (boundary - q[i]) * v / d[i];
        t_delta[i] = v / std::abs(d[i]);
      } else {
        t_max[i] = t_delta[i] = std::numeric_limits<double>::infinity();
      }
    }
    if (!inside) continue;
    long idx = l[0] + stride[1] * l[1] + stride[2] * l[2];
    int section = std::min(sections_ - 1, ray.azimuth * sections_ / level.azimuths);  // the voxels' guess
    double t = t0;
    bool open = true;  // neither blocked nor out of the bounds
    double blocked_at = -1.0;
    // The walk's state in scalars (an array indexed by the axis would go through memory each step).
    int lx = l[0], ly = l[1], lz = l[2];
    double tx = t_max[0], ty = t_max[1], tz = t_max[2];
    // Listing the change cells of the voxels walked: the masks of the voxel's block in the lists
    // (found when the walk enters the block, from its share of the block's linear index per axis),
    // and its cell's bit there (from the shares on entering the block, then a step of one cell).
    uint64_t* mask_all = nullptr;
    uint64_t* mask_coarse = nullptr;
    uint32_t block = 0;
    int cell = 0;
    const auto enter_block = [&] {
      const size_t x = static_cast<size_t>(lx), y = static_cast<size_t>(ly), z = static_cast<size_t>(lz);
      block = block_share_[0][x] + block_share_[1][y] + block_share_[2][z];
      const auto mask = [&](int list, std::vector<MapChanges::BlockCells>& read) {
        Listed& listed = listed_[list][block];
        if (listed.cast != cast_id_) {
          listed = {cast_id_, static_cast<uint32_t>(read.size())};
          read.push_back({block, {}});
        }
        return read[listed.at].cells.data();
      };
      mask_all = mask(0, cells->all);
      if (refinable) mask_coarse = mask(1, cells->coarse);
      cell = static_cast<int>(cell_share_[0][x] + cell_share_[1][y] + cell_share_[2][z]);
    };
    const auto mark_cell = [&] {
      const uint64_t bit = uint64_t{1} << (cell % 64);
      mask_all[cell / 64] |= bit;
      if (refinable) mask_coarse[cell / 64] |= bit;
      if (walked && changed_stamp_[block * MapChanges::kCellsPerBlock + static_cast<size_t>(cell)] == walked->stamp)
        moves = true;
    };
    constexpr int kCellStride[3] = {1, MapChanges::kCellsPerSide,
                                    MapChanges::kCellsPerSide * MapChanges::kCellsPerSide};
    if (cells) {
      enter_block();
      mark_cell();
    }
    // A step enters another cell (block) where the voxel's absolute coordinate is the cell's
    // (block's) first along the step.
    const auto first_along = [&](int size) {
      return std::array<int, 3>{step[0] > 0 ? 0 : size - 1, step[1] > 0 ? 0 : size - 1, step[2] > 0 ? 0 : size - 1};
    };
    const std::array<int, 3> cell_entry = first_along(MapChanges::kCellSize),
                             block_entry = first_along(maps::kBlockSize);
    // One step across the boundary of `axis`; false when it leaves the grid.
    const auto advance = [&](int axis, int& coordinate, double& boundary) {
      coordinate += step[axis];
      if (coordinate < 0 || coordinate >= dims[axis]) return false;
      idx += step[axis] * stride[axis];
      boundary += t_delta[axis];
      if (cells) {
        const int absolute = grid_first[axis] + coordinate;
        if ((absolute & (maps::kBlockSize - 1)) == block_entry[static_cast<size_t>(axis)]) {
          enter_block();
          mark_cell();
        } else if ((absolute & (MapChanges::kCellSize - 1)) == cell_entry[static_cast<size_t>(axis)]) {
          cell += step[axis] * kCellStride[axis];
          mark_cell();
        }
      }
      return true;
    };
    while (t < t1) {
      const int axis = tx < ty ? (tx < tz ? 0 : 2) : (ty < tz ? 1 : 2);
      const double t_boundary = axis == 0 ? tx : axis == 1 ? ty : tz;
      const double t_next = std::min(t_boundary, t1);
      const VoxelCode code = codes[idx];
      if (blocks_[code] && refinable) {
        blocked_at = t;  // the finer rays find the obstacle's outline (and count it)
        break;
      }
      // A voxel of value 0 adds nothing, however often it is met: only a recorded cast needs its
      // stamp, view test and section.
      if (visible || value[code] != 0.0f) {
        const double mid = 0.5 * (t + t_next);
        const double area = solid_angle * mid * mid;
        // Rays denser than voxels count each voxel once; sparser rays sample the volume of their cones.
        const bool dense = area <= v2;
        bool count = true;
        if (dense) {
          uint32_t& stamp = stamp_[static_cast<size_t>(idx)];
          count = stamp != cast_id_;
          stamp = cast_id_;
        }
        const Eigen::Vector3d c(corner.x() + lx * v, corner.y() + ly * v, corner.z() + lz * v);
        if (count && inView(c)) {
          const double weight = dense ? 1.0 : area * (t_next - t) / v3;
          section = sectionOf(c.x(), c.y(), section);
          double contribution = weight * value[code];
          if (gain_weight) contribution *= gain_weight(probabilities[idx]);
          if (walked) {
            if (contribution != 0.0) return false;
          } else {
            section_sums[section] += contribution;
          }
          if (visible)
            visible->push_back(
                {static_cast<uint32_t>(idx), static_cast<uint16_t>(section), static_cast<float>(weight)});
        }
      }
      if (blocks_[code]) {
        open = false;
        break;
      }
      if (t_boundary >= t1) break;
      t = t_boundary;
      if (!(axis == 0 ? advance(0, lx, tx) : axis == 1 ? advance(1, ly, ty) : advance(2, lz, tz))) {
        open = false;
        break;
      }
    }
    if ((open || blocked_at >= 0.0) && refinable) {
      const Level& next = levels_[static_cast<size_t>(ray.level) + 1];
      const double start = blocked_at >= 0.0 ? blocked_at : next.t_begin;
      for (int de = 0; de < 2; ++de) {
        const int e = 2 * ray.elevation + de;
        if (e >= next.elevations) continue;
        for (int da = 0; da < 2; ++da) stack_.push_back({ray.level + 1, 2 * ray.azimuth + da, e, start, moves});
      }
    }
  }
  return true;
}

}  // namespace scx::planners
