#pragma once
// PCD point-cloud files (ASCII, binary and binary_compressed), as the FUEL and ego-planner simulators
// store occupancy maps. Internal to the world loader.
#include <string>
#include <vector>

#include <Eigen/Core>

namespace scx::sim::detail {

// The finite x, y, z of every point (NaN points, PCL's "invalid", are skipped). Throws scx::Error
// naming the file for an empty, malformed or truncated file.
std::vector<Eigen::Vector3d> readPcd(const std::string& path);

}  // namespace scx::sim::detail
