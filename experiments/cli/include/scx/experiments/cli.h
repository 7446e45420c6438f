#pragma once
// The `scx` command line: one subcommand per task (world, render, ...). Returns the process exit code:
// 0 on success, 2 on a user error (printed as one line), 1 on an internal error.
namespace scx::experiments {
int runCli(int argc, char** argv);
}  // namespace scx::experiments
