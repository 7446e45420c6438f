// everyVoxelInSphere against a brute-force count of the voxel centres within the radius, and its
// early stop.
#include <gtest/gtest.h>

#include <cmath>

#include "scx/core/voxel_sphere.h"

using scx::core::VoxelIndex;

TEST(VoxelSphere, VisitsExactlyTheVoxelsWhoseCentresLieWithinTheRadius) {
  for (const double voxel : {0.05, 0.08, 0.1}) {
    const Eigen::Vector3d center(1.03, -0.41, 0.77);
    const double radius = 0.35;
    size_t expected = 0;
    for (int z = -40; z <= 40; ++z)
      for (int y = -40; y <= 40; ++y)
        for (int x = -40; x <= 40; ++x)
          expected += (scx::core::voxelCenter({x, y, z}, voxel) - center).norm() <= radius;
    size_t visited = 0;
    EXPECT_TRUE(scx::core::everyVoxelInSphere(center, radius, voxel, [&](const VoxelIndex& v, double offset2) {
      EXPECT_NEAR(offset2, (scx::core::voxelCenter(v, voxel) - center).squaredNorm(), 1e-12);
      ++visited;
      return true;
    }));
    EXPECT_EQ(visited, expected) << "voxel " << voxel;
    EXPECT_GT(visited, 0u);
  }
}

TEST(VoxelSphere, StopsAtTheFirstVoxelThatFails) {
  size_t visited = 0;
  EXPECT_FALSE(
      scx::core::everyVoxelInSphere({0, 0, 0}, 0.3, 0.1, [&](const VoxelIndex&, double) { return ++visited < 3; }));
  EXPECT_EQ(visited, 3u);
}
