#pragma once
// The SHA-256 of a file, as 64 lower-case hex digits: which model file a result was made with
// (summary.json). Throws scx::Error naming a file that cannot be read.
#include <string>

namespace scx::experiments {

std::string sha256OfFile(const std::string& path);

}  // namespace scx::experiments
