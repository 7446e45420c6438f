#pragma once
// A simulated indoor world: solid primitives, triangle meshes and point-cloud occupancy, each with a
// semantic class, plus a free start position. The floor is at z = 0 in generated worlds.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "scx/sim/world_limits.h"

namespace scx::sim {

// Solid axis-aligned box (walls, slabs, furniture parts).
struct Box {
  Eigen::Vector3d min;
  Eigen::Vector3d max;
  uint8_t label = 0;
};

// Solid vertical cylinder.
struct Cylinder {
  Eigen::Vector2d center;
  double radius = 0.0;
  double z_min = 0.0;
  double z_max = 0.0;
  uint8_t label = 0;
};

// Triangle surface (imported meshes); occupies the voxels its triangles touch.
struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<Eigen::Vector3i> triangles;
  uint8_t label = 0;
};

// Occupancy from points (FUEL / ego-planner style maps): every point occupies its voxel, and with an
// inflation radius every voxel whose cube is within that radius of the point. Rendered as cubes of
// `resolution`.
struct PointCloud {
  std::vector<Eigen::Vector3d> points;
  double inflation = 0.0;
  double spacing = 0.0;                 // [m] median nearest-neighbour distance of the points, at import
  bool inflation_from_spacing = false;  // no inflation was given: it closes the gaps of `spacing`
  double resolution = 0.1;
  uint8_t label = 0;
};

// Triangles with a class each: what the camera sees and what the PLY export writes.
struct TriangleSoup {
  std::vector<Eigen::Vector3f> vertices;
  std::vector<Eigen::Vector3i> triangles;
  std::vector<uint8_t> labels;  // one per triangle
  void append(const TriangleSoup& other);
};

struct World {
  std::string name;
  std::vector<Box> boxes;
  std::vector<Cylinder> cylinders;
  std::vector<TriangleMesh> meshes;
  std::vector<PointCloud> clouds;
  Eigen::Vector3d start = Eigen::Vector3d::Zero();
  WorldLimits limits;  // what it was loaded under; its ground truth is held to max_grid_voxels
  // world.bounds: the volume evaluated and flown in (geometry outside it is still seen); none: the
  // geometry's box.
  std::optional<Eigen::AlignedBox3d> clip;

  // The geometry's box, within `clip` when there is one.
  Eigen::AlignedBox3d bounds() const;
  bool empty() const { return boxes.empty() && cylinders.empty() && meshes.empty() && clouds.empty(); }
  TriangleSoup triangulate() const;
};

// Binary little-endian PLY with per-vertex colours by class: a vertex is written once for all the
// triangles of one class that use it (again for another class). Deterministic byte for byte.
void writeWorldPly(const TriangleSoup& soup, const std::string& path);

}  // namespace scx::sim
