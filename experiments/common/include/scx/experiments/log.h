#pragma once
// scx's messages on stderr through spdlog: what a command is doing (set-up steps, a mission's
// progress, a sweep's runs) as "[HH:MM:SS level] text" lines, apart from the one-line
// "scx: error: ..." a failed command ends with. The wall clock is only shown, never consulted.
#include <chrono>
#include <string>

#include <spdlog/spdlog.h>

namespace scx::experiments {

enum class Verbosity { Quiet, Normal, Verbose };  // --quiet: warnings only; --verbose: also debug

// Makes spdlog's default logger write to stderr at this verbosity.
void setUpLogging(Verbosity verbosity);

// A duration for people: "42 s", "3 min 05 s", "1 h 02 min".
std::string formatDuration(double seconds);

// Runs a set-up step that may take long (a world's import, its ground truth) and logs "set-up:
// <done> in X s" when it returns; returns what it returned.
template <class F>
auto setUpStep(const char* done, F&& step) {
  const auto start = std::chrono::steady_clock::now();
  auto out = step();
  spdlog::info("set-up: {} in {:.1f} s", done,
               std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  return out;
}

}  // namespace scx::experiments
