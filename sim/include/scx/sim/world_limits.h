#pragma once
// Upper bounds on what a world may be made of, so that a corrupt or careless input is refused with a
// one-line error naming the file and the limit instead of exhausting memory or time. The defaults
// hold worlds far larger than a building-scale exploration needs (a 100 x 100 x 10 m building at
// 0.08 m is 2e8 voxels; FUEL-style clouds of such a building have a few million points).
// Read from `world.limits` of a scenario; every refusal names its key (world.limits.max_points).
#include <cstdint>
#include <string>

#include "scx/core/options.h"

namespace scx::sim {

struct WorldLimits : core::Options<WorldLimits> {
  uint64_t max_file_bytes = uint64_t{2} << 30;
  uint64_t max_points = 50'000'000;
  uint64_t max_faces = 20'000'000;
  uint64_t max_grid_voxels = 2'000'000'000;
  double max_inflation = 0.5;

  template <class V>
  void fields(V& v) {
    using core::Range;
    v.number("max_file_bytes", max_file_bytes, Range::positive(), "B", "a world file, and a PCD's decompressed data");
    v.number("max_points", max_points, Range::positive(), "", "points of a cloud, vertices of a mesh");
    v.number("max_faces", max_faces, Range::positive(), "", "faces of a mesh");
    v.number("max_grid_voxels", max_grid_voxels, Range::positive(), "", "voxels of the ground-truth grid");
    v.number("max_inflation", max_inflation, Range::nonNegative(), "m",
             "of a point cloud (its ground truth costs r^3 per point)");
  }
};

// The key of a limit in refusals: "world.limits.max_points".
std::string limitKey(const char* field);
// Throws "<what>: <value> <noun> exceed(s) world.limits.<field> = <limit>" unless value <= limit.
void requireWithinLimit(uint64_t value, uint64_t limit, const char* field, const std::string& what,
                        const std::string& noun);

}  // namespace scx::sim
