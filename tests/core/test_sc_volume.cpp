// Where the prediction volume sits: scx's placement ahead of the camera, and the release's at the
// minimum corner of the frame's back-projected returns, against hand-computed corners.
#include <gtest/gtest.h>

#include "scx/core/error.h"
#include "scx/core/pose.h"
#include "scx/core/sc_prediction.h"

using scx::core::ScVolumeOptions;
using scx::core::VoxelIndex;

namespace {

// Three pixels in a row (fx = 1, cx = 1.5: rays x_C = -1, 0, 1 at z_C = 1) with depths 2, 4 and no
// return, seen from (1, 2, 1.2) facing +x: the returns are at world (3, 4) and (5, 2).
scx::core::DepthFrame threePixels() {
  scx::core::DepthFrame f;
  f.intrinsics.width = 3;
  f.intrinsics.height = 1;
  f.intrinsics.fx = f.intrinsics.fy = 1.0;
  f.intrinsics.cx = 1.5;
  f.intrinsics.cy = 0.5;
  f.T_W_C = scx::core::cameraPose({1.0, 2.0, 1.2}, 0.0);
  f.depth = {2.0f, 4.0f, 0.0f};
  f.time = 3.0;
  return f;
}

}  // namespace

TEST(ScVolume, AheadCentresTheVolumeAheadOfTheCamera) {
  ScVolumeOptions o;
  o.voxel_size = 0.1;
  o.z_min = 0.0;
  // Centre (1 + 2.4, 2): minimum corner (3.4 - 3.0, 2 - 3.0) in voxels of 0.1 m.
  EXPECT_EQ(o.origin(threePixels()), VoxelIndex(4, -10, 0));
  EXPECT_EQ(o.origin(threePixels()), o.origin(threePixels().T_W_C));
}

TEST(ScVolume, PointsMinPutsTheMinimumCornerAtTheReturnsMinimum) {
  ScVolumeOptions o;
  o.voxel_size = 0.1;
  o.z_min = 0.0;
  o.placement = "points_min";
  o.validate("predictor.volume");
  EXPECT_EQ(o.origin(threePixels()), VoxelIndex(30, 20, 0));  // min of (3, 4) and (5, 2); the third pixel has no return
  const scx::core::ScPrediction p = scx::core::ScPrediction::empty(o, threePixels());
  EXPECT_EQ(p.origin, VoxelIndex(30, 20, 0));
  EXPECT_EQ(p.time, 3.0);
  // Without any return the volume starts at the camera.
  scx::core::DepthFrame none = threePixels();
  none.depth.assign(3, 0.0f);
  EXPECT_EQ(o.origin(none), VoxelIndex(10, 20, 0));
  // A pose alone cannot place it.
  try {
    o.origin(none.T_W_C);
    FAIL();
  } catch (const scx::Error& e) {
    EXPECT_EQ(
        std::string(e.what()),
        "predictor.volume.placement: 'points_min' places the volume from the depth image, which is not at hand here");
  }
  o.placement = "centre";
  EXPECT_THROW(o.validate("predictor.volume"), scx::Error);
}
