// scx config [--config FILE] [--set key=value]... [--keys]
// Prints the configuration a mission of that scenario runs with, every default included, as JSON:
// the `config` that `scx explore` writes into summary.json. The scenario is read and validated
// whole, so an unknown key or a value out of range is refused as `scx explore` refuses it.
// With --keys, one line per key instead: its name, value, allowed values, unit and description.
#include <iostream>
#include <memory>

#include <fmt/format.h>

#include "commands.h"
#include "scx/experiments/mission_outputs.h"
#include "scx/experiments/scenario.h"

namespace scx::experiments {
namespace {

struct ConfigArgs {
  std::string config;
  std::vector<std::string> overrides;
  bool keys = false;
};

void runConfig(const ConfigArgs& args) {
  const Scenario scenario = Scenario::fromYaml(loadScenario(args.config, args.overrides));
  if (!args.keys) {
    std::cout << yamlToJson(scenario.effective).dump(2) << "\n";
    return;
  }
  for (const core::OptionInfo& o : core::describeOptions(scenario)) {
    const std::string allowed = o.allowed.empty() ? "" : " in " + o.allowed;
    const std::string unit = o.unit.empty() ? "" : " [" + o.unit + "]";
    std::cout << fmt::format("{} = {}{}{}  {}\n", o.key, o.value.empty() ? "(unset)" : o.value, allowed, unit, o.doc);
  }
}

}  // namespace

void addConfigCommand(CLI::App& app) {
  auto args = std::make_shared<ConfigArgs>();
  CLI::App* cmd =
      app.add_subcommand("config", "print the configuration a scenario runs with, defaults included (JSON)");
  cmd->add_option("--config", args->config, "scenario YAML (default: every option at its default)")
      ->transform(existingDataFile());
  cmd->add_option("--set", args->overrides, "override a config value: key.path=value (repeatable)");
  cmd->add_flag("--keys", args->keys, "list every key with its value, allowed values, unit and description");
  cmd->callback([args] { runConfig(*args); });
}

}  // namespace scx::experiments
