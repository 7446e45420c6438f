#pragma once
// Worlds from files and from configs.
//   .yaml/.yml  declarative world (units, rooms, walls with openings, boxes, cylinders, meshes, clouds)
//   .obj/.ply   triangle mesh through assimp, metres, class "objects"
//   .pcd        point-cloud occupancy map (ASCII or binary), as the FUEL / ego-planner simulators use
// An empty, malformed or unit-less file is refused with a one-line scx::Error naming file and problem.
#include <optional>
#include <string>

#include <Eigen/Core>

#include "scx/core/config.h"
#include "scx/sim/world.h"
#include "scx/sim/world_generator.h"

namespace scx::sim {

World loadWorldFile(const std::string& path);

// The `world:` section of a scenario file: a file, or the generator with its options.
struct WorldOptions {
  std::string file;                        // empty: generate
  GeneratorOptions generator;              // `seed` is world.seed
  std::optional<Eigen::Vector3d> start;    // overrides the world's own start

  void read(core::ConfigNode node);
  void validate(const std::string& path) const;
};

World loadWorld(const WorldOptions& options);
// "seed:N" generates with default options and seed N; anything else is a world file.
World loadWorldSpec(const std::string& spec);

}  // namespace scx::sim
