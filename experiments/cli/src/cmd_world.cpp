// scx world (--config FILE | --seed N) [--set key=value]... [--voxel-size V] [--mesh-world] --out DIR
// --config takes what worldScenario (commands.h) takes: a scenario, of which the `world:` section and
// map.measured.voxel_size are used, or a world file.
// Writes the world mesh (world.ply), its ground-truth grid (ground_truth.bin, format in
// core/ground_truth_grid.h) and the floor plan from above with axes and a class legend
// (floor_plan.png and .pdf, experiments/top_view.h); with
// --mesh-world also DIR/mesh_world/, the world as an imported mesh world (sim/world_export.h).
#include <iostream>
#include <memory>
#include <optional>

#include <fmt/format.h>

#include "commands.h"
#include "scx/core/files.h"
#include "scx/experiments/log.h"
#include "scx/experiments/scenario.h"
#include "scx/experiments/top_view.h"
#include "scx/sim/ground_truth.h"
#include "scx/sim/world_export.h"
#include "scx/sim/world_loader.h"

namespace scx::experiments {
namespace {

struct WorldArgs {
  std::string config;
  std::optional<uint64_t> seed;
  std::vector<std::string> overrides;
  std::string out;
  std::optional<double> voxel_size;  // default: the scenario's map.measured.voxel_size
  bool mesh_world = false;
};

// One line per point cloud: its estimated spacing and the inflation its ground truth got.
std::string cloudLines(const sim::World& world) {
  std::string lines;
  for (size_t i = 0; i < world.clouds.size(); ++i) {
    const sim::PointCloud& c = world.clouds[i];
    lines += fmt::format("point cloud {}: {} points, spacing {:.3f} m, inflation {:.3f} m ({})\n", i, c.points.size(),
                         c.spacing, c.inflation, c.inflation_from_spacing ? "closing its spacing" : "given");
  }
  return lines;
}

void runWorld(const WorldArgs& args) {
  std::vector<std::string> overrides = args.overrides;
  if (args.seed) overrides.insert(overrides.begin(), "world.seed=" + std::to_string(*args.seed));
  const Scenario scenario = worldScenario(args.config, overrides);
  const sim::World world = setUpStep("world loaded", [&] { return sim::loadWorld(scenario.world); });
  const double voxel_size = args.voxel_size.value_or(scenario.map.measured.voxel_size);
  const core::GroundTruthGrid grid =
      setUpStep("ground truth built", [&] { return sim::buildGroundTruth(world, voxel_size); });

  core::makeDirectories(args.out);
  sim::writeWorldPly(world.triangulate(), args.out + "/world.ply");
  grid.save(args.out + "/ground_truth.bin");
  plotTopView(args.out + "/floor_plan", grid, "world '" + world.name + "' from above");
  if (args.mesh_world) sim::writeMeshWorld(world, args.out + "/mesh_world");
  const auto b = world.bounds();
  std::cout << fmt::format(
                   "world '{}': bounds [{:.2f}, {:.2f}, {:.2f}] .. [{:.2f}, {:.2f}, {:.2f}] m, start "
                   "({:.2f}, {:.2f}, {:.2f}), {} observable voxels of {:.2f} m\n",
                   world.name, b.min().x(), b.min().y(), b.min().z(), b.max().x(), b.max().y(), b.max().z(),
                   world.start.x(), world.start.y(), world.start.z(), grid.observableCount(), grid.voxelSize())
            << cloudLines(world) << "wrote " << args.out
            << "/{world.ply, ground_truth.bin, floor_plan.png, floor_plan.pdf"
            << (args.mesh_world ? ", mesh_world/world.yaml" : "") << "}\n";
}

}  // namespace

void addWorldCommand(CLI::App& app) {
  auto args = std::make_shared<WorldArgs>();
  CLI::App* cmd = app.add_subcommand("world", "generate or load a world; write its mesh, ground truth and floor plan");
  auto* config = cmd->add_option("--config", args->config,
                                 "a scenario (its 'world' section and map.measured.voxel_size) or a world file "
                                 "(.yaml world, .obj, .ply, .pcd)")
                     ->transform(existingDataFile());
  cmd->add_option("--seed", args->seed, "generate the default world with this seed")
      ->excludes(config)
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--set", args->overrides, "override a config value: key.path=value (repeatable)");
  cmd->add_option("--voxel-size", args->voxel_size,
                  "ground-truth voxel size [m] (default: map.measured.voxel_size, 0.08)")
      ->check(CLI::PositiveNumber);
  cmd->add_flag("--mesh-world", args->mesh_world, "also write the world as an imported mesh world (one PLY per class)");
  cmd->add_option("--out", args->out, "output directory")->required();
  cmd->callback([args] { runWorld(*args); });
}

}  // namespace scx::experiments
