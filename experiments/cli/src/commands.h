#pragma once
// The subcommands of the `scx` CLI, one file each. Each adds itself to the app; its callback throws
// scx::Error on user error, which runCli prints as one line (exit code 2).
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <yaml-cpp/yaml.h>

#include "scx/experiments/scenario.h"

namespace scx::experiments {

void addWorldCommand(CLI::App& app);
void addRenderCommand(CLI::App& app);
void addExploreCommand(CLI::App& app);
void addSweepCommand(CLI::App& app);
void addReportCommand(CLI::App& app);
void addDatasetCommand(CLI::App& app);
void addTrainCommand(CLI::App& app);
void addEvalScCommand(CLI::App& app);
void addCalibrateCommand(CLI::App& app);
void addViewCommand(CLI::App& app);
void addPlanCommand(CLI::App& app);
void addConfigCommand(CLI::App& app);

// A file option that must exist, found from any working directory as core::findDataFile finds the
// files scx ships (the option's value becomes the path found).
CLI::Validator existingDataFile();

// The scenario YAML of --config FILE (an empty mapping without one) with every --set applied.
YAML::Node loadScenario(const std::string& config_file, const std::vector<std::string>& overrides);

// The world a command takes (`scx world --config`, `scx render --world`), told apart by content:
// a world file (YAML with `units` at its root, OBJ, PLY, PCD: sim::loadWorldFile) stands for the
// scenario `world: {file: F}`; any other YAML is a scenario; none is the default scenario. The
// overrides apply to that scenario, which is read and validated whole, as `scx explore` reads it:
// an unknown key anywhere is refused with its path.
Scenario worldScenario(const std::string& config_file, const std::vector<std::string>& overrides);

}  // namespace scx::experiments
