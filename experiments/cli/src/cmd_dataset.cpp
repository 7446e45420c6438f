// scx dataset --split train|val|test --worlds N --views M --out DIR [--noise] [--style STYLE]
// Synthesises scene-completion samples from procedural worlds of the split's seed range
// (learning/dataset.h): one shard per world.
#include <iostream>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "commands.h"
#include "scx/learning/dataset.h"

namespace scx::experiments {

void addDatasetCommand(CLI::App& app) {
  struct Args {
    learning::DatasetOptions options;
    std::string out;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("dataset", "synthesise scene-completion training data");
  auto& o = args->options;
  cmd->add_option("--split", o.split, "train (seeds 1000-1999) | val (2000-2099) | test (3000-3099)")->required();
  cmd->add_option("--worlds", o.worlds, "number of worlds")->required();
  cmd->add_option("--views", o.views, "views per world")->required();
  cmd->add_option("--out", args->out, "output directory")->required();
  cmd->add_option("--style", o.world.style,
                  fmt::format("world style: {}", fmt::join(sim::GeneratorOptions::styles(), " | ")));
  cmd->add_option("--width", o.camera.width, "image width [px]");
  cmd->add_option("--height", o.camera.height, "image height [px]");
  cmd->add_flag("--noise", o.camera.noise.enabled, "apply the depth noise model");
  cmd->callback([args] {
    learning::buildDataset(args->options, args->out, [](int done, int total, size_t samples) {
      std::cerr << "\rworld " << done << "/" << total << ", " << samples << " samples" << std::flush;
    });
    std::cerr << "\n";
    std::cout << "wrote " << args->options.split << " split to " << args->out << "\n";
  });
}

}  // namespace scx::experiments
