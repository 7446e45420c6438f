#pragma once
// Iterative ray casting of the visible voxels (eq:ray_casting) around a position, over the full
// circle of azimuths, for yaw optimisation (eq:yaw_optimization) to pick the window afterwards.
//
// The sensor model: a voxel is in view of a position p when its centre c lies within the range of p
// and within the vertical field of view (elevation of c - p at most vfov/2 above or below the
// horizon); the horizontal field of view is a window of azimuth sections. It is visible when in view
// and some ray reaches it: rays walk the grid voxel by voxel (every voxel they cross) and stop after
// the first blocking voxel, which is visible itself; unknown space never blocks.
//   blocking      measured and predicted occupied voxels block (SC-blocking)
//   non_blocking  only measured occupied voxels block
// Rays leaving the planning bounds end there: nothing outside counts.
//
// Iterative casting (Active3D's): a coarse grid of ray directions near the sensor is refined 2 x 2
// each time the distance doubles, so that rays are never more than `ray_spacing` voxels apart. A ray
// that meets a blocking voxel hands over to its four finer rays from there, down to the finest
// level, whose rays count the blocking voxel and stop: obstacles' outlines are found at the finest
// spacing. With ray_spacing <= 1 rays are denser than voxels and every voxel
// counts once (weight 1). With sparser rays each voxel a ray crosses stands for the volume of the
// ray's cone inside it, weight = (solid angle of the ray) r^2 (length in the voxel) / v^3, so that
// summed weights estimate voxel counts (a voxel crossed by two sparse rays is two samples).
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "scx/core/options.h"
#include "scx/planners/planning_map.h"
#include "scx/planners/registry.h"

namespace scx::planners {

// A gain's weight of a voxel by its fused occupancy probability (GainEntry::weight); null: none.
using GainWeight = double (*)(float probability);

struct RayCastingOptions : core::Options<RayCastingOptions> {
  // Below this many voxels apart, rays would only multiply the work (a voxel is counted once anyway).
  static constexpr double kMinRaySpacing = 0.25;

  std::string mode = "blocking";
  // The sensor model; unset (NaN) until fitted to the camera (GainOptions::fitToCamera).
  double range = std::numeric_limits<double>::quiet_NaN();
  double vertical_fov_deg = std::numeric_limits<double>::quiet_NaN();
  double ray_spacing = 5.0;  // Active3D's downsampling of 5 at the range

  template <class V>
  void fields(V& v) {
    using core::Range;
    v.choice("mode", mode, rayCastingModes(), "what stops a ray");
    v.number("range", range, Range::positive(), "m", "of the sensor model (unset: camera.max_range)");
    v.number("vertical_fov_deg", vertical_fov_deg, Range::open(0, 180), "deg",
             "of the sensor model (unset: the camera's)");
    v.number("ray_spacing", ray_spacing, Range::atLeast(kMinRaySpacing), "voxels",
             "largest distance between neighbouring rays at the range");
  }
};

// The planning map's change cells (map_changes.h) a cast's rays read: the cast depends on nothing
// else of the map. `coarse` holds those the rays that hand over to finer ones read (every level but
// the finest): their walks decide which finer rays follow and where.
struct CellsRead {
  std::vector<MapChanges::BlockCells> all, coarse;
};

// One visible voxel: its linear index in the planning map, its azimuth section and its weight.
struct VisibleVoxel {
  uint32_t index;
  uint16_t section;
  float weight;
};

class RayCaster {
 public:
  // `sections`: the number of equal azimuth sections, starting at azimuth 0 counter-clockwise.
  RayCaster(const PlanningMap& map, const RayCastingOptions& options, int sections);

  const RayCastingOptions& options() const { return options_; }
  int sections() const { return sections_; }
  // Section of the azimuth of (dx, dy), floor(atan2(dy, dx) / (2 pi / sections)) mod sections,
  // searched from the guess `j` (cheap when the guess is close).
  int sectionOf(double dx, double dy, int j) const;
  // Whether a voxel centre at offset d from the sensor is in view (range and vertical FoV).
  bool inView(const Eigen::Vector3d& d) const;
  // Whether a voxel of this code stops a ray (and is itself the last voxel it sees).
  bool blocks(VoxelCode code) const { return blocks_[code]; }

  // Casts from `origin`, adding weight * value[code] (times gain_weight(p) where one is given) of every
  // visible voxel to section_sums[section]; records the visible voxels in `visible` and the cells
  // the rays read in `cells` where they are non-null.
  void cast(const Eigen::Vector3d& origin, const float* value, GainWeight gain_weight, double* section_sums,
            std::vector<VisibleVoxel>* visible, CellsRead* cells = nullptr);
  // Whether a cast from `origin` adds nothing, given a cast from there that added nothing and read
  // the cells `cells` lists, and the cells of those whose voxels changed since (`changed`): it walks
  // only the rays whose directions a changed cell's cone of directions holds, with those of their
  // ancestors and, where a walk read a changed cell, of their descendants; the others walk as they
  // did, through voxels worth nothing. The cells the walks read are added to `cells`.
  bool castsNothing(const Eigen::Vector3d& origin, const float* value, GainWeight gain_weight,
                    const std::vector<MapChanges::BlockCells>& changed, CellsRead& cells);

  size_t raysCast() const { return rays_cast_; }

 private:
  struct Level {
    int azimuths = 0, elevations = 0;  // grid size; elevations include both boundary rows
    double d_azimuth = 0.0, d_elevation = 0.0;
    double t_begin = 0.0, t_end = 0.0;        // [m] the stretch of each ray cast at this level
    std::vector<Eigen::Vector3d> directions;  // azimuth fastest
    std::vector<double> solid_angle;          // per direction (boundary rows count half)
  };
  struct Ray {
    int level, azimuth, elevation;
    double t_begin;      // [m] where this ray starts: its level's start, or where its parent met an obstacle
    bool moved = false;  // (castsNothing) its start may differ from the earlier cast's
  };
  // What castsNothing() walks: per level, whether a ray's descendants on the finest level (and so
  // the ray itself and every ray between) hold a direction near a changed cell (azimuth fastest);
  // the changed cells, stamped per block and cell.
  struct Walked {
    std::vector<std::vector<uint8_t>> near;
    uint32_t stamp = 0;
  };
  // Both casts: a full one where `walked` is null; else castsNothing's, false at the first voxel
  // that adds something.
  bool walkRays(const Eigen::Vector3d& origin, const float* value, GainWeight gain_weight, double* section_sums,
                std::vector<VisibleVoxel>* visible, CellsRead* cells, const Walked* walked);
  // Marks in walked_.near the directions of the changed cells, seen from `origin`.
  void markNear(const Eigen::Vector3d& origin, const std::vector<MapChanges::BlockCells>& changed);

  const PlanningMap& map_;
  RayCastingOptions options_;
  int sections_;
  bool blocks_[kVoxelCodes];
  double tan_half_vfov_;
  std::vector<Level> levels_;
  std::vector<Eigen::Vector2d> section_bounds_;  // unit vectors at the section starts (one extra)
  std::vector<uint32_t> stamp_;                  // cast counter per voxel: dense rays count it once
  // Per block, the cast that last listed it in CellsRead::all and ::coarse, and where.
  struct Listed {
    uint32_t cast = 0, at = 0;
  };
  std::vector<Listed> listed_[2];
  // Per axis, a voxel's grid coordinate to its share of the linear index of its block
  // (MapChanges::blockLinear) and of its cell in the block (MapChanges::cellInBlock): the three
  // shares of each add up to it.
  std::vector<uint32_t> block_share_[3], cell_share_[3];
  Walked walked_;
  std::vector<uint32_t> changed_stamp_;  // per block and cell (MapChanges), the castsNothing() it was changed for
  uint32_t cast_id_ = 0;
  std::vector<Ray> stack_;
  size_t rays_cast_ = 0;
};

}  // namespace scx::planners
