#include <gtest/gtest.h>

#include "scx/experiments/world_collision.h"

using namespace scx;

TEST(WorldCollision, SphereAgainstABoxRoomAnalytically) {
  sim::World world;
  world.boxes.push_back({Eigen::Vector3d(0, 0, -0.1), Eigen::Vector3d(4, 3, 0), 2});  // floor
  world.boxes.push_back({Eigen::Vector3d(2, 1, 0), Eigen::Vector3d(3, 2, 0.8), 10});  // a block
  const experiments::WorldCollision c(world);
  EXPECT_NEAR(c.distance({1.0, 1.5, 1.0}), 1.0, 1e-6);  // nearest: the block's face x = 2
  EXPECT_NEAR(c.distance({2.5, 1.5, 1.3}), 0.5, 1e-6);  // above the block's top
  EXPECT_NEAR(c.distance({0.5, 0.5, 0.3}), 0.3, 1e-6);  // above the floor
  EXPECT_FALSE(c.collides({2.5, 1.5, 1.3}, 0.25));
  EXPECT_TRUE(c.collides({2.5, 1.5, 1.0}, 0.25));
  EXPECT_TRUE(c.collides({3.1, 1.5, 0.5}, 0.25));  // 0.1 m beside the block
}
