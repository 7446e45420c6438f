#pragma once
// `scx ARGS...` run in-process, for tests of the CLI's commands; returns the exit code.
#include <string>
#include <vector>

#include "scx/experiments/cli.h"

namespace scx::test {

inline int runCliWith(std::vector<std::string> args) {
  args.insert(args.begin(), "scx");
  std::vector<char*> argv;
  for (auto& s : args) argv.push_back(s.data());
  return experiments::runCli(static_cast<int>(argv.size()), argv.data());
}

}  // namespace scx::test
