#include "scx/experiments/child_process.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstring>

#include "scx/core/error.h"

extern char** environ;

namespace scx::experiments {
namespace {

std::vector<char*> argvOf(std::vector<std::string>& args) {
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  return argv;
}

// fork + exec, for what posix_spawn cannot set up: the death signal. Between fork and exec only
// async-signal-safe calls; the parent may already be gone when prctl takes effect, hence the check.
pid_t forkDyingWithParent(std::vector<std::string> args, const std::string& output) {
  std::vector<char*> argv = argvOf(args);
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid < 0) throw Error("cannot start " + args[0] + ": " + std::strerror(errno));
  if (pid > 0) return pid;
  if (::prctl(PR_SET_PDEATHSIG, SIGKILL) != 0 || ::getppid() != parent) ::_exit(127);
  const int fd = ::open(output.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd < 0 || ::dup2(fd, STDOUT_FILENO) < 0 || ::dup2(fd, STDERR_FILENO) < 0) ::_exit(127);
  ::execv(argv[0], argv.data());
  ::_exit(127);
}

}  // namespace

pid_t startChild(const std::vector<std::string>& argv, const ChildOptions& options) {
  if (argv.empty()) throw Error("startChild: no command");
  const std::string output = options.output.empty() ? "/dev/null" : options.output;
  if (options.die_with_parent) {
    if (argv[0].empty() || argv[0][0] != '/') throw Error("startChild: " + argv[0] + " is not an absolute path");
    return forkDyingWithParent(argv, output);
  }
  std::vector<std::string> args = argv;
  std::vector<char*> cargv = argvOf(args);
  posix_spawn_file_actions_t files;
  posix_spawn_file_actions_init(&files);
  posix_spawn_file_actions_addopen(&files, STDOUT_FILENO, output.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  posix_spawn_file_actions_adddup2(&files, STDOUT_FILENO, STDERR_FILENO);
  pid_t pid = 0;
  const int rc = posix_spawnp(&pid, args[0].c_str(), &files, nullptr, cargv.data(), environ);
  posix_spawn_file_actions_destroy(&files);
  if (rc != 0) throw Error("cannot start " + args[0] + ": " + std::strerror(rc));
  return pid;
}

CommandOutput runCommand(const std::vector<std::string>& argv) {
  CommandOutput out;
  if (argv.empty()) return out;
  int pipe_fds[2];
  if (::pipe2(pipe_fds, O_CLOEXEC) != 0) return out;
  std::vector<std::string> args = argv;
  std::vector<char*> cargv = argvOf(args);
  posix_spawn_file_actions_t files;
  posix_spawn_file_actions_init(&files);
  posix_spawn_file_actions_adddup2(&files, pipe_fds[1], STDOUT_FILENO);
  posix_spawn_file_actions_adddup2(&files, pipe_fds[1], STDERR_FILENO);
  pid_t pid = 0;
  const int rc = posix_spawnp(&pid, args[0].c_str(), &files, nullptr, cargv.data(), environ);
  posix_spawn_file_actions_destroy(&files);
  ::close(pipe_fds[1]);
  if (rc == 0) {
    char buffer[4096];
    for (ssize_t n; (n = ::read(pipe_fds[0], buffer, sizeof(buffer))) != 0;) {
      if (n < 0 && errno == EINTR) continue;
      if (n < 0) break;
      out.output.append(buffer, static_cast<size_t>(n));
    }
  }
  ::close(pipe_fds[0]);
  if (rc != 0) return out;
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (WIFEXITED(status)) out.exit_code = WEXITSTATUS(status);
  return out;
}

}  // namespace scx::experiments
