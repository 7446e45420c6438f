#include "scx/experiments/cli.h"

#include <filesystem>
#include <iostream>

#include "commands.h"
#include "scx/core/config.h"
#include "scx/core/data_files.h"
#include "scx/core/error.h"
#include "scx/experiments/build_info.h"
#include "scx/experiments/log.h"
#include "scx/sim/world_loader.h"

namespace scx::experiments {

CLI::Validator existingDataFile() {
  return CLI::Validator(
      [](std::string& path) {
        path = core::findDataFile(path);
        return std::filesystem::is_regular_file(path) ? std::string() : "File does not exist: " + path;
      },
      "FILE");
}

YAML::Node loadScenario(const std::string& config_file, const std::vector<std::string>& overrides) {
  YAML::Node root = config_file.empty() ? YAML::Node(YAML::NodeType::Map) : core::loadYamlFile(config_file);
  if (!root || root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
  if (!root.IsMap()) throw Error(config_file + ": a scenario file must be a YAML mapping");
  for (const auto& o : overrides) core::applyOverride(root, o);
  return root;
}

Scenario worldScenario(const std::string& config, const std::vector<std::string>& overrides) {
  const std::string config_file = config.empty() ? config : core::findDataFile(config);
  const bool world_file = !config_file.empty() && (sim::worldFileKind(config_file) != sim::WorldFileKind::Yaml ||
                                                   core::loadYamlFile(config_file)["units"]);
  if (!world_file) return Scenario::fromYaml(loadScenario(config_file, overrides));
  YAML::Node root(YAML::NodeType::Map);
  root["world"]["file"] = config_file;
  for (const auto& o : overrides) core::applyOverride(root, o);
  return Scenario::fromYaml(root);
}

int runCli(int argc, char** argv) {
  CLI::App app{"scx: scene-completion-aware exploration mapping and planning sandbox"};
  app.require_subcommand(1);
  app.option_defaults()->always_capture_default();  // --help shows each option's default
  const BuildInfo build = buildInfo();
  app.set_version_flag("--version", std::string("scx ") + build.version + " (commit " + build.commit + ")");
  bool quiet = false, verbose = false;
  auto* quiet_flag = app.add_flag("--quiet,-q", quiet, "only warnings and errors on stderr");
  app.add_flag("--verbose,-v", verbose, "also debug messages on stderr")->excludes(quiet_flag);
  app.fallthrough();  // both also after the subcommand
  app.parse_complete_callback([&] {
    setUpLogging(quiet ? Verbosity::Quiet : verbose ? Verbosity::Verbose : Verbosity::Normal);
  });
  addWorldCommand(app);
  addRenderCommand(app);
  addExploreCommand(app);
  addSweepCommand(app);
  addReportCommand(app);
  addDatasetCommand(app);
  addTrainCommand(app);
  addEvalScCommand(app);
  addCalibrateCommand(app);
  addViewCommand(app);
  addPlanCommand(app);
  addConfigCommand(app);
  try {
    // CLI11 would report a mistyped subcommand as "A subcommand is required".
    if (argc > 1 && argv[1][0] != '-') {
      std::string known;
      bool found = false;
      for (CLI::App* c : app.get_subcommands({})) {
        known += (known.empty() ? "" : ", ") + c->get_name();
        found = found || c->check_name(argv[1]);
      }
      if (!found) throw Error(std::string("unknown subcommand '") + argv[1] + "'; expected one of " + known);
    }
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  } catch (const scx::Error& e) {
    std::cerr << "scx: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "scx: internal error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}

}  // namespace scx::experiments
