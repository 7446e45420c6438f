#pragma once
// A hand-made room for the tests of what readers of the planning map may reuse (map_changes.h):
// 6 x 4 x 2.4 m inside measured occupied walls 0.16 m thick, with a closet (x < 2) behind a wall
// from floor to ceiling, measured free inside; the room (x > 2.16) has a predicted table (occupied
// top, free below), an unknown corner and, beyond x = 4.6, scattered predicted free voxels; ESDF
// distances on the measured free voxels within 0.5 m of a wall. And random edits of it, in clusters of a few voxels,
// to every code, probability and distance.
#include <cmath>

#include "scx/core/rng.h"
#include "scx/planners/planning_map.h"

namespace scx::test {

constexpr double kRoomVoxel = 0.08;

inline planners::PlanningBounds roomBounds() {
  planners::PlanningBounds b;
  b.min = {0.0, 0.0, 0.0};
  b.max = {6.0, 4.0, 2.4};
  return b;
}

inline planners::PlanningMap roomMap() {
  using core::Source;
  using core::VoxelState;
  planners::PlanningMap map(roomBounds(), kRoomVoxel);
  const Eigen::Vector3d size = roomBounds().max;
  for (size_t i = 0; i < map.size(); ++i) {
    const core::VoxelIndex v = map.voxelAt(i);
    const Eigen::Vector3d c = core::voxelCenter(v, kRoomVoxel);
    const double wall = std::min(
        {c.x(), c.y(), c.z(), size.x() - c.x(), size.y() - c.y(), size.z() - c.z(), std::abs(c.x() - 2.08) + 0.08});
    if (wall < 0.16) {
      map.set(v, VoxelState::Occupied, Source::Measured, 1.0f);
    } else if (c.x() > 3.5 && c.x() < 4.5 && c.y() > 1.5 && c.y() < 2.5 && c.z() < 0.8) {
      const bool top = c.z() > 0.7;
      map.set(v, top ? VoxelState::Occupied : VoxelState::Free, Source::Predicted, top ? 0.8f : 0.3f);
    } else if (c.x() > 5.0 && c.y() > 3.0) {
      map.set(v, VoxelState::Unknown, Source::None, 0.5f);
    } else if (c.x() > 4.6 && (v.x() * 7 + v.y() * 13 + v.z() * 5) % 23 == 0) {
      map.set(v, VoxelState::Free, Source::Predicted, 0.4f);
    } else {
      const float d = wall < 0.5 ? static_cast<float>(wall - 0.16) : planners::PlanningMap::kNoDistance;
      map.set(v, VoxelState::Free, Source::Measured, 0.0f, d);
    }
  }
  return map;
}

// Every voxel of the box [lo, hi] (voxel indices) set to the answer.
inline void fill(planners::PlanningMap& map, const core::VoxelIndex& lo, const core::VoxelIndex& hi,
                 core::VoxelState state, core::Source source, float probability) {
  for (int z = lo.z(); z <= hi.z(); ++z)
    for (int y = lo.y(); y <= hi.y(); ++y)
      for (int x = lo.x(); x <= hi.x(); ++x) map.set({x, y, z}, state, source, probability);
}

// One voxel's random answer: any code, a probability of 0.5 +- 0.5, and a distance or none.
inline void setRandomly(planners::PlanningMap& map, const core::VoxelIndex& v, core::Rng& rng) {
  const auto state = static_cast<core::VoxelState>(rng.uniformInt(0, 2));
  const auto source = static_cast<core::Source>(rng.uniformInt(0, 2));
  const float distance =
      rng.bernoulli(0.5) ? static_cast<float>(rng.uniform(0.0, 0.5)) : planners::PlanningMap::kNoDistance;
  map.set(v, state, source, static_cast<float>(rng.uniformInt(0, 4)) * 0.25f, distance);
}

// `clusters` random clusters of up to 3^3 voxels inside the room (walls included), each voxel set
// with probability 1/2.
inline void editRandomly(planners::PlanningMap& map, core::Rng& rng, int clusters) {
  for (int k = 0; k < clusters; ++k) {
    const core::VoxelIndex c(rng.uniformInt(0, map.dims().x() - 1), rng.uniformInt(0, map.dims().y() - 1),
                             rng.uniformInt(0, map.dims().z() - 1));
    for (int z = -1; z <= 1; ++z)
      for (int y = -1; y <= 1; ++y)
        for (int x = -1; x <= 1; ++x) {
          const core::VoxelIndex v = map.origin() + c + core::VoxelIndex(x, y, z);
          if (map.contains(v) && rng.bernoulli(0.5)) setRandomly(map, v, rng);
        }
  }
}

}  // namespace scx::test
