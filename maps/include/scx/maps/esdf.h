#pragma once
// The Euclidean signed distance field of the TSDF layer (voxblox's ESDF layer), for collision
// checking and clearance costs: the truncation band (3 voxels, 0.24 m) is thinner than the robot.
//
// Every observed voxel in front of a surface holds the distance to the nearest surface point, up to
// max_distance. Sites are the observed voxels in front of a surface within one voxel of it: TSDF in
// [0, 1 voxel), or an observed 6-neighbour behind the surface; their distance to the surface is the
// smaller of the TSDF (when below one voxel) and the linear zero crossings towards such neighbours.
// The second kind catches surfaces seen only along their plane, where the distance along the rays
// over-estimates the distance to them. Observed voxels less than one voxel behind a surface are sites
// too (at their negative TSDF), for surfaces whose voxels in front were never observed (seen at
// grazing angles only). Each site carries a sub-voxel surface point, its centre moved by its distance
// along the TSDF's normal. A voxel's distance is the smallest |c_v - p_s| over the sites s nearest
// (by centre, an exact Euclidean distance transform) to it and to its 26 neighbours: distances
// between centres alone err by almost a voxel at convex edges, where the nearest site by centre is
// not the one with the nearest surface point. Voxels behind a surface hold their (negative) TSDF
// distance; unobserved voxels hold nothing.
//
// The transform is kept between updates, so that an update's work follows what changed rather than
// the volume around it. Over the grid box (the bounding box of the allocated blocks) it keeps, per
// cell, the nearest site after each of the three separable passes (x, then y, then z; sites ranked by
// exact keys, see esdf.cpp), and per site cell its surface point. An update re-derives the sites
// within one voxel of the TSDF blocks flagged `updated` and then redoes only
//   - the x lines through a site that appeared or vanished, the y lines of those sites' planes within
//     R = reach + 3 voxels of them, the z lines within R of them in x and y (a line elsewhere can
//     only change in keys beyond R^2: farther than any site that can matter, see below);
//   - the distance of each voxel next to a cell whose nearest site changed, or moved its surface
//     point, or whose own observation changed (unobserved, behind or in front of a surface).
// With reach = max_distance in voxels: a surface point lies within a voxel of its site, so a site
// more than reach + 1 from a voxel's centre is beyond max_distance; through a neighbour's nearest
// site it matters only within reach + 1 + sqrt(3) < R of that neighbour. Every nearest site within R
// of its cell is the one a full rebuild finds (one beyond R may be stale, or a site since removed,
// which counts nothing), so the distances equal a rebuild's bit for bit
// (IncrementalUpdateEqualsFullRebuild). The grid box growing (a block allocated outside it) rebuilds
// everything.
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "scx/core/options.h"
#include "scx/core/shared_defaults.h"
#include "scx/maps/layer.h"
#include "scx/maps/tsdf_voxel.h"

namespace scx::maps {

struct EsdfVoxel {
  float distance = 0.0f;  // [m], meaningful where observed
  uint8_t observed = 0;
  uint8_t padding[3] = {0, 0, 0};
};
static_assert(sizeof(EsdfVoxel) == 8, "EsdfVoxel must stay at 8 bytes");

struct EsdfOptions : core::Options<EsdfOptions> {
  double max_distance = 2.0;
  double sphere_radius = core::kCollisionRadius;
  bool unknown_blocks = true;

  template <class V>
  void fields(V& v) {
    v.number("max_distance", max_distance, core::Range::positive(), "m", "distances are capped here");
    v.number("sphere_radius", sphere_radius, core::Range::positive(), "m",
             "default radius of isSphereFree (below max_distance)");
    v.flag("unknown_blocks", unknown_blocks, "default of isSphereFree: unknown space blocks (conservative)");
  }
  void check(const std::string& path) const;
};

class Esdf {
 public:
  Esdf(double voxel_size, const EsdfOptions& options);

  // Recomputes what the TSDF blocks flagged `updated` can change, then clears their flags.
  void update(Layer<TsdfVoxel>& tsdf);
  // Recomputes everything from the TSDF (flags are left as they are).
  void rebuild(const Layer<TsdfVoxel>& tsdf);

  // Distance at the voxel holding p; false where that voxel is unobserved.
  bool distance(const Eigen::Vector3d& p, double& d) const;
  bool distanceAt(const core::VoxelIndex& v, double& d) const;
  // The distances of the row of `count` voxels first, first + x, ... into out, `none` where
  // unobserved.
  void distanceRow(const core::VoxelIndex& first, int count, float none, float* out) const;
  // Equal revisions, equal distances in the block (layer.h).
  uint64_t blockRevision(const core::BlockIndex& b) const { return layer_.blockRevision(b); }
  // Central differences of the distance at the voxel holding p (one-sided next to unobserved
  // voxels; zero along an axis without observed neighbours); false where p's voxel is unobserved.
  bool gradient(const Eigen::Vector3d& p, Eigen::Vector3d& g) const;
  // Whether a sphere keeps clear of every observed surface: the distance from the centre, estimated
  // as min over observed voxels o in the sphere of (distance(o) + |c_o - center|), is at least the
  // radius. With unknown_blocks, any unobserved voxel in the sphere blocks it as well.
  bool isSphereFree(const Eigen::Vector3d& center) const {
    return isSphereFree(center, options_.sphere_radius, options_.unknown_blocks);
  }
  bool isSphereFree(const Eigen::Vector3d& center, double radius, bool unknown_blocks) const;

  const Layer<EsdfVoxel>& layer() const { return layer_; }
  const EsdfOptions& options() const { return options_; }

 private:
  // Recomputes everything over the allocated blocks' bounding box `lo`..`lo + dims - 1`.
  void recomputeAll(const Layer<TsdfVoxel>& tsdf, const core::VoxelIndex& lo, const Eigen::Vector3i& dims);
  // Re-derives the sites of `block` (and, with `ring`, of the voxels one beyond it), recording the site
  // cells that appeared or vanished and those whose surface point moved.
  void deriveSites(const Layer<TsdfVoxel>& tsdf, const core::BlockIndex& block, bool ring);
  // The transform along one line of `pass` (0: x, 1: y, 2: z) starting at cell `first`; with `flag`,
  // marks the cells whose nearest site changed.
  void transformLine(int pass, ptrdiff_t first, bool flag);
  // The distance of the voxel g of `block` (see above).
  void computeVoxel(const Block<TsdfVoxel>& block, const core::VoxelIndex& g, Block<EsdfVoxel>& out) const;
  ptrdiff_t cellOf(const core::VoxelIndex& g) const;
  size_t siteCell(int32_t site) const;

  EsdfOptions options_;
  Layer<EsdfVoxel> layer_;
  int reach_;     // [voxels] max_distance
  int key_bits_;  // per axis, of the keys' fractions that tell sites apart
  double key_fraction_;

  // The persistent transform over the grid box (cells x fastest). Sites are named by their cell's
  // coordinates in the box, packed into 10 bits per axis (-1: none).
  core::VoxelIndex grid_lo_ = core::VoxelIndex::Zero();
  Eigen::Vector3i grid_dims_ = Eigen::Vector3i::Zero();
  ptrdiff_t stride_y_ = 0, stride_z_ = 0;
  std::vector<int32_t> nearest_[3];          // per cell, after each pass
  std::vector<uint8_t> site_;                // per cell: whether it is a site (and scratch bits)
  std::vector<Eigen::Vector3f> to_surface_;  // per site cell: its surface point, from its centre

  // Scratch of one update: the site cells that appeared or vanished and those that moved, the lines
  // to redo per pass, per cell flags and their dilation, and the buffers of one line.
  std::vector<int32_t> changed_sites_, moved_sites_;
  std::vector<uint8_t> lines_[3];
  std::vector<uint8_t> flags_, dilated_;
  std::vector<TsdfVoxel> padded_;
  std::vector<double> line_, bounds_;
  std::vector<int32_t> line_sites_;
  std::vector<int> parabolas_;
};

}  // namespace scx::maps
