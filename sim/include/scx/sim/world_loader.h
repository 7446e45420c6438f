#pragma once
// Worlds from files and from configs.
//   .yaml/.yml  declarative world (units, rooms, walls with openings, boxes, cylinders, meshes, clouds)
//   .obj/.ply   triangle mesh through assimp, metres, class "objects"
//   .pcd        point-cloud occupancy map (ASCII or binary), as the FUEL / ego-planner simulators use;
//               without an explicit inflation (YAML `inflation:`) a cloud is inflated by the distance
//               that closes the gaps of its own point spacing (PointCloud::spacing, estimated)
// The kind is decided by content where the format has a signature (PLY, PCD), else by extension.
// An empty, malformed or unit-less file, or one beyond the WorldLimits, is refused with a one-line
// scx::Error naming file and problem.
#include <optional>
#include <string>

#include <Eigen/Geometry>

#include "scx/core/config.h"
#include "scx/sim/world.h"
#include "scx/sim/world_generator.h"
#include "scx/sim/world_limits.h"

namespace scx::sim {

enum class WorldFileKind { Yaml, Obj, Ply, Pcd };
// Throws scx::Error for a missing file or one of no known kind.
WorldFileKind worldFileKind(const std::string& path);

World loadWorldFile(const std::string& path, const WorldLimits& limits = {});

// The `world:` section of a scenario file: a file, or the generator with its options.
//   bounds: {min: [x, y, z], max: [x, y, z]}   [m] clips the evaluated and flown volume (World::clip)
//   floor_z: Z, ceiling_z: Z                  [m] close an open map (a point cloud without floor or
//                                             ceiling): a slab of class floor below Z, of class
//                                             ceiling above Z, over the world's (clipped) box,
//                                             which then bounds the world (no free rim round it)
struct WorldOptions {
  std::string file;                        // empty: generate
  GeneratorOptions generator;              // `seed` is world.seed
  std::optional<Eigen::Vector3d> start;    // overrides the world's own start
  std::optional<Eigen::AlignedBox3d> bounds;
  std::optional<double> floor_z, ceiling_z;
  WorldLimits limits;

  void read(core::ConfigNode node);
  void validate(const std::string& path) const;
};

// A start (the file's or the override) more than 2 m outside the world's bounds is refused; with
// world.bounds, one outside them (an imported world's automatic start is then the clipped box's).
World loadWorld(const WorldOptions& options);

}  // namespace scx::sim
