#pragma once
// The room both measured-layer tests integrate: its wall x = 5.98 lies inside a voxel
// ([5.92, 6.00)) and is seen head-on, so every pixel has the same depth 5.98 - x.
#include <gtest/gtest.h>

#include "analytic_scene.h"
#include "scx/core/pose.h"
#include "scx/maps/measured_layer.h"

namespace scx::test {

constexpr double kWallRoomVoxel = 0.08;

// The frame seen from `x` m along the room's centre line, looking at the wall.
inline core::DepthFrame wallFrame(double x) {
  AnalyticScene room;
  room.room = Eigen::AlignedBox3d(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(5.98, 5, 2.98));
  const auto k = core::CameraIntrinsics::fromHorizontalFov(160, 120, M_PI / 2, 5.0);
  return room.render(core::cameraPose(Eigen::Vector3d(x, 2.5, 1.5), 0.0), k);
}

// The voxel on the centre line at `x` m.
inline core::VoxelIndex wallRoomVoxel(double x) {
  return core::voxelIndex(Eigen::Vector3d(x, 2.5, 1.5), kWallRoomVoxel);
}

// The row query that fusion uses answers as observed() does, voxel by voxel, across block borders,
// unallocated blocks and negative indices, with both observed and unobserved voxels on the rows.
inline void expectObservedRowEqualsObserved(const maps::MeasuredLayer& layer) {
  const core::VoxelIndex first = wallRoomVoxel(-1.5);
  uint8_t row[40];
  size_t seen = 0, unseen = 0;
  for (int start = 0; start < 110; start += 7)
    for (int count : {1, 16, 40}) {
      const core::VoxelIndex from = first + core::VoxelIndex(start, 0, 0);
      layer.observedRow(from, count, row);
      for (int k = 0; k < count; ++k) {
        const bool observed = layer.observed(from + core::VoxelIndex(k, 0, 0));
        ASSERT_EQ(row[k] != 0, observed) << "start " << start << " voxel " << k;
        (observed ? seen : unseen) += 1;
      }
    }
  EXPECT_GT(seen, 100u);
  EXPECT_GT(unseen, 100u);
}

}  // namespace scx::test
