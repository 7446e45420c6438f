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

#include "scx/core/options.h"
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
struct WorldBounds : core::Options<WorldBounds> {
  std::optional<Eigen::Vector3d> min, max;

  Eigen::AlignedBox3d box() const { return {*min, *max}; }
  template <class V>
  void fields(V& v) {
    v.optional("min", min, core::Range::any(), "m", "lowest corner");
    v.optional("max", max, core::Range::any(), "m", "highest corner");
  }
  void check(const std::string& path) const;
};

struct WorldOptions : core::Options<WorldOptions> {
  std::string file;
  GeneratorOptions generator;
  std::optional<Eigen::Vector3d> start;
  std::optional<WorldBounds> bounds;
  std::optional<double> floor_z, ceiling_z;
  WorldLimits limits;

  template <class V>
  void fields(V& v) {
    using core::Range;
    v.text("file", file, "a world file (empty: generate)");
    v.section("limits", limits);
    v.section("generator", generator, file.empty());
    v.number("seed", generator.seed, Range::nonNegative(), "", "the generator's seed (world.generator.seed)");
    v.optional("start", start, Range::any(), "m", "overrides the world's own start");
    v.optionalSection("bounds", bounds, "clips the evaluated and flown volume");
    v.optional("floor_z", floor_z, Range::any(), "m", "a floor slab below this height closes an open map");
    v.optional("ceiling_z", ceiling_z, Range::any(), "m", "a ceiling slab above this height");
  }
  void check(const std::string& path) const;
};

// A start (the file's or the override) more than 2 m outside the world's bounds is refused; with
// world.bounds, one outside them (an imported world's automatic start is then the clipped box's).
World loadWorld(const WorldOptions& options);

}  // namespace scx::sim
