// The OctoMap layer: OctoMap's hit/miss updates and clamping, rays without a return, and the
// MeasuredLayer queries on it.
#include <gtest/gtest.h>

#include "scx/maps/octomap_layer.h"
#include "wall_room.h"

using namespace scx;
using namespace scx::maps;
using scx::test::wallFrame;

namespace {
constexpr double kVoxel = scx::test::kWallRoomVoxel;
core::VoxelIndex at(double x) { return scx::test::wallRoomVoxel(x); }
}  // namespace

TEST(OctomapLayer, HitsAndMissesWithClamping) {
  const OctomapLayerOptions options;
  OctomapLayer layer(kVoxel, options);
  layer.integrate(wallFrame(2.0));
  double p;
  ASSERT_TRUE(layer.probability(at(5.95), p));
  EXPECT_NEAR(p, options.prob_hit, 1e-6);
  EXPECT_EQ(layer.state(at(5.95)), core::VoxelState::Occupied);
  ASSERT_TRUE(layer.probability(at(4.0), p));
  EXPECT_NEAR(p, options.prob_miss, 1e-6);
  EXPECT_EQ(layer.state(at(4.0)), core::VoxelState::Free);
  EXPECT_EQ(layer.state(at(6.1)), core::VoxelState::Unknown);
  for (int i = 0; i < 9; ++i) layer.integrate(wallFrame(2.0));
  ASSERT_TRUE(layer.probability(at(5.95), p));
  EXPECT_NEAR(p, options.clamping_max, 1e-4);
  ASSERT_TRUE(layer.probability(at(4.0), p));
  EXPECT_NEAR(p, options.clamping_min, 1e-4);
  EXPECT_EQ(layer.kind(), "octomap");
}

TEST(OctomapLayer, RaysWithoutReturnFreeSpaceUpToTheRange) {
  OctomapLayer layer(kVoxel, OctomapLayerOptions());
  const core::DepthFrame frame = wallFrame(0.3);  // the wall is 5.68 m away: beyond the range
  EXPECT_EQ(frame.at(80, 60), 0.0f);
  layer.integrate(frame);
  EXPECT_EQ(layer.state(at(5.0)), core::VoxelState::Free);     // 4.7 m along the optical axis
  EXPECT_EQ(layer.state(at(5.5)), core::VoxelState::Unknown);  // 5.2 m
  EXPECT_EQ(layer.state(at(5.95)), core::VoxelState::Unknown);
}

TEST(OctomapLayer, SphereQueriesInBothModes) {
  OctomapLayer layer(kVoxel, OctomapLayerOptions());
  layer.integrate(wallFrame(2.0));
  const double r = 0.35;
  for (bool unknown_blocks : {true, false}) {
    EXPECT_TRUE(layer.isSphereFree(Eigen::Vector3d(4.0, 2.5, 1.5), r, unknown_blocks));
    EXPECT_FALSE(layer.isSphereFree(Eigen::Vector3d(5.7, 2.5, 1.5), r, unknown_blocks));  // reaches the wall
  }
  // Around the camera: partly outside the view.
  EXPECT_FALSE(layer.isSphereFree(Eigen::Vector3d(2.1, 2.5, 1.5), r, true));
  EXPECT_TRUE(layer.isSphereFree(Eigen::Vector3d(2.1, 2.5, 1.5), r, false));
}

// The row query that fusion uses answers as observed() does, voxel by voxel.
TEST(OctomapLayer, ObservedRowEqualsObservedPerVoxel) {
  OctomapLayer layer(kVoxel, OctomapLayerOptions());
  layer.integrate(wallFrame(2.0));
  scx::test::expectObservedRowEqualsObserved(layer);
}
