#pragma once
// Helpers shared by the test suites.
#include <filesystem>
#include <string>

#include "scx/core/error.h"

#include <unistd.h>

namespace scx::test {

// A fresh path inside a per-process temporary directory.
inline std::string tempPath(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("scx_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

// The message of the scx::Error that f throws, or "" when it throws none.
template <class F>
std::string errorOf(F&& f) {
  try {
    f();
  } catch (const scx::Error& e) {
    return e.what();
  }
  return "";
}

}  // namespace scx::test
