#include "scx/sim/world_limits.h"

#include <cmath>

namespace scx::sim {

void WorldLimits::read(core::ConfigNode node) {
  node.get("max_file_bytes", max_file_bytes);
  node.get("max_points", max_points);
  node.get("max_faces", max_faces);
  node.get("max_grid_voxels", max_grid_voxels);
  node.get("max_inflation", max_inflation);
  node.finish();
}

void WorldLimits::validate(const std::string& path) const {
  core::require(max_file_bytes > 0, path + ".max_file_bytes", "must be positive");
  core::require(max_points > 0, path + ".max_points", "must be positive");
  core::require(max_faces > 0, path + ".max_faces", "must be positive");
  core::require(max_grid_voxels > 0, path + ".max_grid_voxels", "must be positive");
  core::require(std::isfinite(max_inflation) && max_inflation >= 0, path + ".max_inflation",
                "must be a finite length >= 0 m");
}

std::string limitKey(const char* field) { return std::string("world.limits.") + field; }

void requireWithinLimit(uint64_t value, uint64_t limit, const char* field, const std::string& what,
                        const std::string& noun) {
  if (value > limit)
    throw Error(what + ": " + std::to_string(value) + " " + noun + " exceed " + limitKey(field) + " = " +
                std::to_string(limit));
}

}  // namespace scx::sim
