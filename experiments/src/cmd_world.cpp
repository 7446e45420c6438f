// scx world (--config FILE | --seed N) [--set key=value]... [--mesh-world] --out DIR
// Writes the world mesh (world.ply), its ground-truth grid (ground_truth.bin, format in
// core/ground_truth_grid.h) and a top-down picture of the floor plan (floor_plan.png); with
// --mesh-world also DIR/mesh_world/, the world as an imported mesh world (sim/world_export.h).
#include <iostream>
#include <memory>
#include <optional>

#include <fmt/format.h>

#include "commands.h"
#include "scx/core/files.h"
#include "scx/sim/ground_truth.h"
#include "scx/sim/top_down_image.h"
#include "scx/sim/world_export.h"
#include "scx/sim/world_loader.h"

namespace scx::experiments {
namespace {

struct WorldArgs {
  std::string config;
  std::optional<uint64_t> seed;
  std::vector<std::string> overrides;
  std::string out;
  double voxel_size = 0.08;
  bool mesh_world = false;
};

void runWorld(const WorldArgs& args) {
  std::vector<std::string> overrides = args.overrides;
  if (args.seed) overrides.insert(overrides.begin(), "world.seed=" + std::to_string(*args.seed));
  YAML::Node scenario = loadScenario(args.config, overrides);
  sim::WorldOptions options;
  options.read(core::ConfigNode(scenario["world"], "world"));
  const sim::World world = sim::loadWorld(options);
  const core::GroundTruthGrid grid = sim::buildGroundTruth(world, args.voxel_size);

  core::makeDirectories(args.out);
  sim::writeWorldPly(world.triangulate(), args.out + "/world.ply");
  grid.save(args.out + "/ground_truth.bin");
  sim::writeTopDownPng(grid, args.out + "/floor_plan.png");
  if (args.mesh_world) sim::writeMeshWorld(world, args.out + "/mesh_world");
  const auto b = world.bounds();
  std::cout << fmt::format("world '{}': bounds [{:.2f}, {:.2f}, {:.2f}] .. [{:.2f}, {:.2f}, {:.2f}] m, start "
                           "({:.2f}, {:.2f}, {:.2f}), {} observable voxels of {:.2f} m\n",
                           world.name, b.min().x(), b.min().y(), b.min().z(), b.max().x(), b.max().y(),
                           b.max().z(), world.start.x(), world.start.y(), world.start.z(),
                           grid.observableCount(), grid.voxelSize())
            << "wrote " << args.out << "/{world.ply, ground_truth.bin, floor_plan.png"
            << (args.mesh_world ? ", mesh_world/world.yaml" : "") << "}\n";
}

}  // namespace

void addWorldCommand(CLI::App& app) {
  auto args = std::make_shared<WorldArgs>();
  CLI::App* cmd = app.add_subcommand("world", "generate or load a world; write its mesh, ground truth and floor plan");
  auto* config = cmd->add_option("--config", args->config, "scenario YAML whose 'world' section is used")
                     ->transform(existingDataFile());
  cmd->add_option("--seed", args->seed, "generate the default world with this seed")->excludes(config);
  cmd->add_option("--set", args->overrides, "override a config value: key.path=value (repeatable)");
  cmd->add_option("--voxel-size", args->voxel_size, "ground-truth voxel size [m]")->check(CLI::PositiveNumber);
  cmd->add_flag("--mesh-world", args->mesh_world, "also write the world as an imported mesh world (one PLY per class)");
  cmd->add_option("--out", args->out, "output directory")->required();
  cmd->callback([args] { runWorld(*args); });
}

}  // namespace scx::experiments
