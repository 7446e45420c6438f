#pragma once
// scx's messages on stderr through spdlog: what a command is doing (set-up steps, a mission's
// progress, a sweep's runs) as "[HH:MM:SS level] text" lines, apart from the one-line
// "scx: error: ..." a failed command ends with. The wall clock is only shown, never consulted.
#include <string>

namespace scx::experiments {

enum class Verbosity { Quiet, Normal, Verbose };  // --quiet: warnings only; --verbose: also debug

// Makes spdlog's default logger write to stderr at this verbosity.
void setUpLogging(Verbosity verbosity);

// A duration for people: "42 s", "3 min 05 s", "1 h 02 min".
std::string formatDuration(double seconds);

}  // namespace scx::experiments
