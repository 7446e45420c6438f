#include <gtest/gtest.h>

#include "scx/core/error.h"
#include "scx/core/semantic_class.h"
#include "scx/sim/ground_truth.h"
#include "scx/sim/world_loader.h"
#include "world_files.h"

using scx::core::GroundTruthGrid;
using scx::core::VoxelIndex;

namespace {

bool inBox(const VoxelIndex& v, const VoxelIndex& lo, const VoxelIndex& hi) {
  return (v.array() >= lo.array()).all() && (v.array() <= hi.array()).all();
}

}  // namespace

TEST(GroundTruth, BoxOccupiesHalfOpenVoxels) {
  scx::sim::World world;
  // [0.1, 0.3] x [0, 0.2] x [0.25, 0.35] at 0.1 m: faces at 0.3, 0.2 belong to the voxel above.
  world.boxes.push_back({Eigen::Vector3d(0.1, 0.0, 0.25), Eigen::Vector3d(0.3, 0.2, 0.35), 10});
  world.start = Eigen::Vector3d(1.0, 1.0, 1.0);
  world.boxes.push_back({Eigen::Vector3d(2.0, 2.0, 2.0), Eigen::Vector3d(2.05, 2.05, 2.05), 3});
  const GroundTruthGrid g = scx::sim::buildGroundTruth(world, 0.1);
  size_t occupied = 0;
  for (size_t i = 0; i < g.size(); ++i) {
    const VoxelIndex v = g.voxelAt(i);
    const bool expect_box = inBox(v, {1, 0, 2}, {3, 2, 3});
    const bool expect_small = v == VoxelIndex(20, 20, 20);
    EXPECT_EQ(g.labels()[i], expect_box ? 10 : expect_small ? 3 : 0) << v.transpose();
    occupied += g.labels()[i] != 0;
  }
  EXPECT_EQ(occupied, 3u * 3u * 2u + 1u);
}

TEST(GroundTruth, ObservableSpaceOfClosedRoomIsInteriorPlusShell) {
  const auto world = scx::sim::loadWorldFile(scx::test::writeWorldFile("closed.yaml", scx::test::kClosedRoomYaml));
  const GroundTruthGrid g = scx::sim::buildGroundTruth(world, 0.1);
  // Interior [0, 4] x [0, 3] x [0, 2.5]: free voxels 1..39 x 1..29 x 1..24 (voxel 0 owns the wall face
  // at 0, voxel 40 the face at 4.0), so the observable set is the box 0..40 x 0..30 x 0..25.
  const VoxelIndex lo(0, 0, 0), hi(40, 30, 25), free_lo(1, 1, 1), free_hi(39, 29, 24);
  for (size_t i = 0; i < g.size(); ++i) {
    const VoxelIndex v = g.voxelAt(i);
    ASSERT_EQ(g.observable(v), inBox(v, lo, hi)) << v.transpose();
    if (inBox(v, lo, hi)) {
      ASSERT_EQ(g.occupied(v), !inBox(v, free_lo, free_hi)) << v.transpose();
    }
  }
  EXPECT_EQ(g.observableCount(), 41u * 31u * 26u);
  EXPECT_EQ(g.label({0, 5, 5}), static_cast<uint8_t>(scx::core::SemanticClass::Wall));
  EXPECT_EQ(g.label({5, 5, 0}), static_cast<uint8_t>(scx::core::SemanticClass::Floor));
  EXPECT_EQ(g.label({5, 5, 25}), static_cast<uint8_t>(scx::core::SemanticClass::Ceiling));
}

TEST(GroundTruth, DoorwayJoinsRoomsAndClosedDoorSeparatesThem) {
  const Eigen::Vector3d right_room(6.0, 1.5, 1.2);
  for (const std::string kind : {"doorway", "closed_door", "window"}) {
    const auto world =
        scx::sim::loadWorldFile(scx::test::writeWorldFile(kind + ".yaml", scx::test::twoRoomsYaml(kind)));
    const GroundTruthGrid g = scx::sim::buildGroundTruth(world, 0.1);
    const VoxelIndex r = scx::core::voxelIndex(right_room, 0.1);
    EXPECT_FALSE(g.occupied(r));
    EXPECT_EQ(g.observable(r), kind == "doorway") << kind;
    // The far wall of the right room is observable only through the doorway.
    EXPECT_EQ(g.observable({80, 15, 12}), kind == "doorway") << kind;
  }
}

TEST(GroundTruth, PointCloudOccupiesInflatedVoxels) {
  scx::sim::World world;
  scx::sim::PointCloud cloud;
  cloud.points = {Eigen::Vector3d(0.55, 0.55, 0.55)};
  cloud.inflation = 0.1;
  cloud.label = 11;
  world.clouds.push_back(cloud);
  world.start = Eigen::Vector3d(0.05, 0.05, 0.05);
  const GroundTruthGrid g = scx::sim::buildGroundTruth(world, 0.1);
  // The point's voxel and its 6 face neighbours are within 0.1 m; edge neighbours are 0.0707 m away,
  // corners 0.0866 m: all 27 voxels of the 3x3x3 block.
  size_t occupied = 0;
  for (size_t i = 0; i < g.size(); ++i) occupied += g.labels()[i] != 0;
  EXPECT_EQ(occupied, 27u);
  EXPECT_TRUE(g.occupied({4, 4, 4}));
  EXPECT_TRUE(g.occupied({6, 6, 6}));
  EXPECT_FALSE(g.occupied({7, 5, 5}));
}

TEST(GroundTruth, StartInsideGeometryIsRefused) {
  scx::sim::World world;
  world.boxes.push_back({Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 1, 1), 10});
  world.start = Eigen::Vector3d(0.5, 0.5, 0.5);
  EXPECT_THROW(scx::sim::buildGroundTruth(world, 0.1), scx::Error);
  EXPECT_THROW(scx::sim::buildGroundTruth(world, -0.1), scx::Error);
}
