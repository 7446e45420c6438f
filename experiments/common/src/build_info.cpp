#include "scx/experiments/build_info.h"

namespace scx::experiments {

// Defined by the generated source that only the `scx` executable links; weak here, so that every
// other program links without it and reports "unknown".
extern const char* const kBuildVersion __attribute__((weak));
extern const char* const kBuildCommit __attribute__((weak));

BuildInfo buildInfo() {
  return {&kBuildVersion != nullptr ? kBuildVersion : "unknown", &kBuildCommit != nullptr ? kBuildCommit : "unknown"};
}

}  // namespace scx::experiments
