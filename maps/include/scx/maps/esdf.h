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
// update() recomputes only the voxels that the TSDF blocks flagged `updated` can change, so that an
// incremental update equals a full rebuild exactly. With reach = max_distance in voxels: sites change
// within one voxel of a changed block; a surface point of a site more than reach + 1 from a centre is
// beyond max_distance (surface points lie within a voxel of their site), and a neighbour's nearest
// site changes with a changed site more than reach + 5 away from the voxel only between sites both
// that far: distances change within reach + 6 of the changed blocks. The nearest sites that matter
// there lie within reach + 4 of them, the region of the transform.
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "scx/core/config.h"
#include "scx/maps/layer.h"
#include "scx/maps/tsdf_voxel.h"

namespace scx::maps {

struct EsdfVoxel {
  float distance = 0.0f;  // [m], meaningful where observed
  uint8_t observed = 0;
  uint8_t padding[3] = {0, 0, 0};
};
static_assert(sizeof(EsdfVoxel) == 8, "EsdfVoxel must stay at 8 bytes");

struct EsdfOptions {
  double max_distance = 2.0;    // [m] distances are capped here
  double sphere_radius = 0.35;  // [m] default radius of isSphereFree (the paper's collision radius)
  bool unknown_blocks = true;   // default of isSphereFree: unknown space blocks (conservative)

  void read(core::ConfigNode node);
  void validate(const std::string& path) const;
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
  void recompute(const Layer<TsdfVoxel>& tsdf, const std::vector<core::BlockIndex>& changed);

  EsdfOptions options_;
  Layer<EsdfVoxel> layer_;
  // A site (see above): its voxel and its surface point, relative to the voxel's centre.
  struct Site {
    core::VoxelIndex voxel;
    Eigen::Vector3f to_surface;
  };

  // Scratch of the distance transform, kept between updates: per voxel of the region its key and
  // nearest site, the sites, and the lines of the passes.
  std::vector<double> grid_;
  std::vector<int32_t> nearest_;
  std::vector<Site> sites_;
  struct Candidate {  // a cell entered as a site: its voxel and its cell of the region
    core::VoxelIndex voxel;
    ptrdiff_t cell;
  };
  std::vector<Candidate> candidates_;
  std::vector<double> line_, bounds_;
  std::vector<int32_t> line_sites_;
  std::vector<int> parabolas_;
};

}  // namespace scx::maps
