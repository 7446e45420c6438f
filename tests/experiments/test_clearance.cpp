// The flown clearance against hand-computed distances to voxel cubes, percentiles and times.
#include <cmath>

#include <gtest/gtest.h>

#include "scx/core/rng.h"
#include "scx/experiments/clearance.h"
#include "scx/experiments/world_collision.h"
#include "scx/sim/ground_truth.h"
#include "scx/sim/world_generator.h"

using scx::experiments::FlownClearance;
using scx::experiments::groundTruthClearance;
using scx::experiments::kClearanceReach;

namespace {

// A 0.1-m grid of 40^3 voxels from the origin with the one voxel (10, 10, 10) occupied: the cube
// [1.0, 1.1]^3.
scx::core::GroundTruthGrid oneVoxel() {
  scx::core::GroundTruthGrid g(0.1, scx::core::VoxelIndex(0, 0, 0), Eigen::Vector3i(40, 40, 40));
  g.setLabel(scx::core::VoxelIndex(10, 10, 10), 3);
  return g;
}

}  // namespace

TEST(Clearance, IsTheDistanceToTheNearestOccupiedCube) {
  const auto g = oneVoxel();
  EXPECT_NEAR(groundTruthClearance(g, {1.35, 1.05, 1.05}), 0.25, 1e-12);                // off a face
  EXPECT_NEAR(groundTruthClearance(g, {0.9, 0.9, 0.9}), std::sqrt(3.0) * 0.1, 1e-12);   // off a corner
  EXPECT_NEAR(groundTruthClearance(g, {1.05, 0.7, 1.3}), std::hypot(0.3, 0.2), 1e-12);  // off an edge
  EXPECT_EQ(groundTruthClearance(g, {1.05, 1.05, 1.05}), 0.0);                          // inside
  EXPECT_NEAR(groundTruthClearance(g, {2.3, 1.05, 1.05}), 1.2, 1e-12);                  // beyond the first search box
  EXPECT_EQ(groundTruthClearance(g, {3.5, 3.5, 3.5}), kClearanceReach);                 // farther than the reach
  EXPECT_EQ(groundTruthClearance(g, {1.05, 1.05, 1.6}, 0.3), 0.3);                      // a shorter reach
}

TEST(Clearance, NearestIsFoundAmongSeveralVoxels) {
  auto g = oneVoxel();
  g.setLabel(scx::core::VoxelIndex(14, 10, 10), 3);  // the cube [1.4, 1.5] x [1.0, 1.1]^2
  EXPECT_NEAR(groundTruthClearance(g, {1.3, 1.05, 1.05}), 0.1, 1e-12);
  EXPECT_NEAR(groundTruthClearance(g, {1.2, 1.05, 1.05}), 0.1, 1e-12);
}

// A voxel is occupied where its cube meets geometry, so the cubes hold every surface: the clearance
// never exceeds the distance to the world's triangles, and a body of radius at most the clearance
// touches nothing (the safety figures err on the safe side).
TEST(Clearance, NeverExceedsTheDistanceToTheWorldsGeometry) {
  scx::sim::GeneratorOptions options;
  options.seed = 4;
  const scx::sim::World world = scx::sim::generateWorld(options);
  const scx::core::GroundTruthGrid truth = scx::sim::buildGroundTruth(world, 0.08);
  const scx::experiments::WorldCollision geometry(world);
  const Eigen::AlignedBox3d box = world.bounds();
  scx::core::Rng rng(7);
  int near = 0;
  for (int k = 0; k < 2000; ++k) {
    Eigen::Vector3d p;
    for (int a = 0; a < 3; ++a) p[a] = rng.uniform(box.min()[a], box.max()[a]);
    const double clearance = groundTruthClearance(truth, p);
    EXPECT_LE(clearance, geometry.distance(p) + 1e-6) << p.transpose();
    if (clearance > 0.0) {
      EXPECT_FALSE(geometry.collides(p, 0.999 * clearance)) << p.transpose();
    }
    near += clearance < 0.5;
  }
  EXPECT_GT(near, 200);  // the draws probe the surfaces, not only open space
}

TEST(Clearance, SummarisesMinimumFirstPercentileAndTimeBelowTheRadius) {
  FlownClearance c(0.35);
  EXPECT_TRUE(c.empty());
  // 200 states 0.1 s apart: clearance 1 m, except states 50 and 51 (0.3 m) and 120 (0.2 m).
  for (int i = 0; i < 200; ++i) c.add(0.1 * i, i == 50 || i == 51 ? 0.3 : i == 120 ? 0.2 : 1.0);
  EXPECT_EQ(c.min(), 0.2);
  EXPECT_NEAR(c.minTime(), 12.0, 1e-12);
  EXPECT_EQ(c.percentile01(), 0.3);                 // rank 2 of 200
  EXPECT_NEAR(c.belowRadiusSeconds(), 0.3, 1e-12);  // the intervals ending at states 50, 51 and 120
  FlownClearance first(0.35);
  first.add(0.0, 0.1);  // the first state closes no interval
  EXPECT_EQ(first.belowRadiusSeconds(), 0.0);
  EXPECT_EQ(first.percentile01(), 0.1);
}
