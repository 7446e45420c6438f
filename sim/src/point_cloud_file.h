#pragma once
// PCD point-cloud files (ASCII, binary and binary_compressed), as the FUEL and ego-planner simulators
// store occupancy maps. Internal to the world loader.
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "scx/sim/world_limits.h"

namespace scx::sim::detail {

// The finite x, y, z of every point (NaN points, PCL's "invalid", are skipped). Values are read as
// the header types them, also in ASCII (TYPE F SIZE 4 is a float32, as PCL reads it), so the ASCII
// and binary versions of one cloud give the same points. Throws scx::Error naming the file for an
// empty, malformed, truncated or over-long file (data beyond POINTS), and for one beyond `limits`.
std::vector<Eigen::Vector3d> parsePcd(const std::vector<uint8_t>& bytes, const std::string& path,
                                      const WorldLimits& limits);

}  // namespace scx::sim::detail
