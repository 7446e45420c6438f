#pragma once
// The subcommands of the `scx` CLI, one file each. Each adds itself to the app; its callback throws
// scx::Error on user error, which runCli prints as one line (exit code 2).
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <yaml-cpp/yaml.h>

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

// A file option that must exist, found from any working directory as core::findDataFile finds the
// files scx ships (the option's value becomes the path found).
CLI::Validator existingDataFile();

// The scenario YAML of --config FILE (an empty mapping without one) with every --set applied.
YAML::Node loadScenario(const std::string& config_file, const std::vector<std::string>& overrides);

}  // namespace scx::experiments
