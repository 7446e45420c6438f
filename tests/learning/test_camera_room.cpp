// The camera's room (SSCNet's protocol) on a hand-made grid: two rooms split by a two-voxel wall with
// a doorway below the layer height; the mask holds the camera's room and its wall, not the room
// through the doorway; a camera whose column is blocked in the layer gets no restriction.
#include <gtest/gtest.h>

#include <algorithm>

#include "scx/core/pose.h"
#include "scx/learning/camera_room.h"

namespace {

using scx::core::VoxelIndex;

// 40 x 20 x 32 voxels of 0.08 m from the world origin; the wall occupies x = 20, 21 over the full
// height except a doorway at y 8..11 below z = 26 (2.08 m); the layer (2.28 m) is z = 28.
scx::core::GroundTruthGrid twoRooms() {
  scx::core::GroundTruthGrid gt(0.08, VoxelIndex::Zero(), {40, 20, 32});
  for (int z = 0; z < 32; ++z)
    for (int y = 0; y < 20; ++y)
      for (int x = 20; x <= 21; ++x)
        if (!(y >= 8 && y <= 11 && z < 26)) gt.setLabel({x, y, z}, 2);
  return gt;
}

TEST(CameraRoom, HoldsTheCameraRoomAndItsWallOnly) {
  const auto gt = twoRooms();
  const scx::core::ScVolumeOptions volume;
  const Eigen::Isometry3d T_W_C = scx::core::cameraPose({0.4, 0.8, 1.2}, 0.0);
  const std::vector<uint8_t> mask = scx::learning::cameraRoomMask(gt, volume, T_W_C);
  ASSERT_EQ(mask.size(), volume.voxelCount());
  const VoxelIndex origin = volume.origin(T_W_C);
  size_t i = 0, in_room = 0;
  for (int z = 0; z < volume.dims.z(); ++z)
    for (int y = 0; y < volume.dims.y(); ++y)
      for (int x = 0; x < volume.dims.x(); ++x, ++i) {
        const VoxelIndex v = origin + VoxelIndex(x, y, z);
        const bool footprint = v.x() >= 0 && v.x() < 40 && v.y() >= 0 && v.y() < 20;
        const bool expected = footprint && v.x() <= 21;
        ASSERT_EQ(mask[i] != 0, expected) << "voxel " << v.transpose();
        in_room += mask[i];
      }
  EXPECT_GT(in_room, 0u);
}

TEST(CameraRoom, BlockedCameraColumnRestrictsNothing) {
  auto gt = twoRooms();
  gt.setLabel({5, 10, 28}, 6);  // a tall cabinet above the camera
  const scx::core::ScVolumeOptions volume;
  const std::vector<uint8_t> mask =
      scx::learning::cameraRoomMask(gt, volume, scx::core::cameraPose({0.44, 0.84, 1.2}, 0.0));
  EXPECT_EQ(std::count(mask.begin(), mask.end(), 1), static_cast<std::ptrdiff_t>(volume.voxelCount()));
}

}  // namespace
