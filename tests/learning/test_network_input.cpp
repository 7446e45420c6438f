// The network's input: the pixel-to-voxel projection and the view classes on a hand-made 4 x 3 frame,
// and PALNet's position-aware weights, against answers worked out by hand.
#include <gtest/gtest.h>

#include "scx/core/pose.h"
#include "scx/learning/network_input.h"

namespace {

using scx::learning::ViewClass;

// Camera at (0, 0, 1) looking along +x (optical x = world -y, optical y = world -z); f = 2 px. The
// default volume's origin for this pose is (0, -30, -1).
scx::core::DepthFrame handMadeFrame() {
  scx::core::DepthFrame f;
  f.intrinsics.width = 4;
  f.intrinsics.height = 3;
  f.intrinsics.fx = f.intrinsics.fy = 2.0;
  f.intrinsics.cx = 2.0;
  f.intrinsics.cy = 1.5;
  f.intrinsics.max_range = 8.0;
  f.T_W_C = scx::core::cameraPose({0.0, 0.0, 1.0}, 0.0);
  f.depth.assign(12, 0.0f);
  f.depth[0 * 4 + 0] = 1.0f;   // ray (-0.75, -0.5, 1) -> world (1.0, 0.75, 1.5)
  f.depth[1 * 4 + 2] = 2.02f;  // ray (0.25, 0, 1)     -> world (2.02, -0.505, 1.0)
  f.depth[2 * 4 + 3] = 4.5f;   // ray (0.75, 0.5, 1)   -> world z -1.25: below the volume
  f.depth[0 * 4 + 3] = 6.0f;   // world x 6.0: beyond the volume's far side
  return f;
}

size_t linear(int x, int y, int z) { return static_cast<size_t>(x + 60 * (y + 60 * z)); }

TEST(NetworkInput, PixelToVoxelOfAHandMadeFrame) {
  const scx::core::ScVolumeOptions volume;
  const auto frame = handMadeFrame();
  ASSERT_EQ(volume.origin(frame.T_W_C), scx::core::VoxelIndex(0, -30, -1));
  const std::vector<int64_t> map = scx::learning::pixelToVoxel(frame, volume);
  const int64_t spare = static_cast<int64_t>(volume.voxelCount());
  std::vector<int64_t> expected(12, spare);
  expected[0] = static_cast<int64_t>(linear(12, 39, 19));  // voxel (12, 9, 18) in the world
  expected[6] = static_cast<int64_t>(linear(25, 23, 13));  // voxel (25, -7, 12)
  EXPECT_EQ(map, expected);
}

TEST(NetworkInput, ViewClassesAlongARay) {
  const scx::core::ScVolumeOptions volume;
  const auto in = scx::learning::makeNetworkInput(handMadeFrame(), volume, 5.0);
  EXPECT_EQ(in.view[linear(25, 23, 13)], ViewClass::ObservedSurface);
  EXPECT_EQ(in.view[linear(12, 26, 13)], ViewClass::ObservedFree);   // depth 1.0 on pixel (2, 1)'s ray
  EXPECT_EQ(in.view[linear(37, 20, 13)], ViewClass::Occluded);       // depth 3.0 behind it
  EXPECT_EQ(in.view[linear(2, 59, 13)], ViewClass::OutsideFrustum);  // far to the left
  const size_t n = volume.voxelCount();
  EXPECT_FLOAT_EQ(in.channels[n + linear(12, 26, 13)], 1.0f);
  EXPECT_FLOAT_EQ(in.channels[n + linear(37, 20, 13)], -1.0f);
  EXPECT_FLOAT_EQ(in.channels[n + linear(2, 59, 13)], 0.0f);
  EXPECT_FLOAT_EQ(in.depth[6], 2.02f / 5.0f);
}

TEST(NetworkInput, PositionAwareWeights) {
  std::vector<uint8_t> labels(27, 0);
  labels[13] = 3;  // the centre of a 3 x 3 x 3 volume
  const auto w = scx::learning::positionAwareWeights(labels, {3, 3, 3});
  EXPECT_FLOAT_EQ(w[13], 1.5f);                // all 26 neighbours differ
  EXPECT_FLOAT_EQ(w[0], 1.0f + 0.5f / 26.0f);  // a corner: 7 neighbours, one of them the centre
  EXPECT_FLOAT_EQ(w[1], 1.0f + 0.5f / 26.0f);
}

}  // namespace
