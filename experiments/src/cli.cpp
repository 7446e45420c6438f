#include "scx/experiments/cli.h"

#include <iostream>

#include <CLI/CLI.hpp>

#include "scx/core/error.h"

namespace scx::experiments {

int runCli(int argc, char** argv) {
  CLI::App app{"scx: scene-completion-aware exploration sandbox"};
  app.require_subcommand(1);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  return 0;
}

}  // namespace scx::experiments
