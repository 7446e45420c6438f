// Block revisions (layer.h): readers skip a block while its revision is the one they saw, so every
// way of changing voxels must give the block a new revision, and reading must not.
#include <gtest/gtest.h>

#include "scx/maps/tsdf_layer.h"
#include "wall_room.h"

namespace scx::maps {
namespace {

TEST(LayerRevision, AllocationAndMutableAccessStampAndReadingDoesNot) {
  Layer<float> layer(0.1);
  const core::VoxelIndex v(3, 4, 5);
  const core::BlockIndex b = core::blockIndex(v, kBlockSize);
  EXPECT_EQ(layer.blockRevision(b), 0u);  // not allocated
  const uint64_t allocated = layer.allocateBlock(b).revision;
  EXPECT_GT(allocated, 0u);
  EXPECT_EQ(layer.allocateBlock(b).revision, allocated);  // the existing block: not a change
  const Layer<float>& reader = layer;
  EXPECT_NE(reader.voxel(v), nullptr);
  EXPECT_EQ(layer.blockRevision(b), allocated);
  *layer.voxel(v) = 1.0f;
  const uint64_t written = layer.blockRevision(b);
  EXPECT_GT(written, allocated);
  layer.allocateVoxel(v) = 2.0f;
  EXPECT_GT(layer.blockRevision(b), written);
  // A layer rebuilt from nothing never repeats a revision the old one had.
  Layer<float> rebuilt(0.1);
  EXPECT_GT(rebuilt.allocateBlock(b).revision, layer.blockRevision(b));
}

// The TSDF's integration stamps the blocks it changed, one revision per frame; its ESDF stamps the
// blocks whose distances it recomputed; a frame seen again changes both, a block behind the camera
// keeps its revision.
TEST(LayerRevision, IntegrationAndTheEsdfStampTheBlocksTheyChange) {
  TsdfLayer tsdf(test::kWallRoomVoxel, TsdfLayerOptions{});
  tsdf.integrate(test::wallFrame(1.0));
  tsdf.integrate(test::wallFrame(3.0));
  const core::BlockIndex seen = core::blockIndex(test::wallRoomVoxel(4.0), kBlockSize);
  const core::BlockIndex behind = core::blockIndex(test::wallRoomVoxel(0.2), kBlockSize);  // x in [0, 1.28)
  const uint64_t measured = tsdf.blockRevision(seen), distances = tsdf.esdf().blockRevision(seen);
  const uint64_t behind_measured = tsdf.blockRevision(behind);
  ASSERT_GT(measured, 0u);
  ASSERT_GT(distances, 0u);
  ASSERT_GT(behind_measured, 0u);  // seen from x = 1
  tsdf.integrate(test::wallFrame(3.0));
  EXPECT_GT(tsdf.blockRevision(seen), measured);
  EXPECT_GT(tsdf.esdf().blockRevision(seen), distances);
  EXPECT_EQ(tsdf.blockRevision(behind), behind_measured);  // behind the camera at x = 3: not integrated
}

}  // namespace
}  // namespace scx::maps
