#pragma once
// Helpers shared by the test suites.
#include <filesystem>
#include <string>

#include <unistd.h>

namespace scx::test {

// A fresh path inside a per-process temporary directory.
inline std::string tempPath(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("scx_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

}  // namespace scx::test
