#pragma once
// Which scx made a result: its version and the git commit it was built from ("+dirty" when the
// tree had uncommitted changes to tracked files, "unknown" outside a git checkout). Generated into
// the `scx` executable only (cmake/build_info.cmake), so that a commit relinks one binary; other
// programs (tests, notebooks, benchmarks) report "unknown".
namespace scx::experiments {

struct BuildInfo {
  const char* version;
  const char* commit;
};

BuildInfo buildInfo();

}  // namespace scx::experiments
