#pragma once
// Child processes started without a shell (arguments pass as they are, whatever a path holds).
#include <sys/types.h>

#include <string>
#include <vector>

namespace scx::experiments {

struct ChildOptions {
  std::string output;            // file that takes stdout and stderr (appended to); empty: /dev/null
  bool die_with_parent = false;  // SIGKILL when the starting process dies (PR_SET_PDEATHSIG)
};

// Starts argv[0] (an absolute path, or a name looked up in PATH); scx::Error when it cannot.
pid_t startChild(const std::vector<std::string>& argv, const ChildOptions& options);

struct CommandOutput {
  int exit_code = -1;  // -1: not started or ended by a signal
  std::string output;  // stdout and stderr together
};
// Runs argv to its end and returns what it printed; a command that cannot be started gives -1.
CommandOutput runCommand(const std::vector<std::string>& argv);

}  // namespace scx::experiments
