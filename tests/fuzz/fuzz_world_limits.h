#pragma once
// The world limits of the world-file fuzz targets: small, so that no input spends seconds or
// gigabytes within the defaults (which hold real buildings).
#include "scx/sim/world_limits.h"

namespace scx::fuzz {

inline sim::WorldLimits fuzzLimits() {
  sim::WorldLimits limits;
  limits.max_file_bytes = 1 << 20;
  limits.max_points = 100'000;
  limits.max_faces = 100'000;
  limits.max_grid_voxels = 2'000'000;
  return limits;
}

}  // namespace scx::fuzz
