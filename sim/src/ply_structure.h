#pragma once
// The structure of a PLY file, checked before assimp reads it. Assimp 5.2 spins forever on a header
// without end_header, aborts on truncated ASCII data, reads past the end of truncated binary data and
// fills declared but missing faces with empty ones; a file that passes this check has a complete
// header, exactly the elements it declares (every value of the declared type, every list as long as
// its count says) and nothing after them. Internal to the world loader.
#include <cstdint>
#include <string>
#include <vector>

#include "scx/sim/world_limits.h"

namespace scx::sim::detail {

// Throws scx::Error naming the file and the first problem; vertex and face counts are held to
// limits.max_points and limits.max_faces.
void checkPlyStructure(const std::vector<uint8_t>& bytes, const std::string& path, const WorldLimits& limits);

}  // namespace scx::sim::detail
