// measured.bt: every measured layer kind exports its classification voxel for voxel, and the
// OctoMap library reads it back with the same occupied, free and unknown voxels.
#include <gtest/gtest.h>

#include <octomap/OcTree.h>

#include "scx/maps/measured_layer_registry.h"
#include "scx/maps/octomap_export.h"
#include "test_util.h"
#include "wall_room.h"

using namespace scx;

class OctomapExport : public testing::TestWithParam<std::string> {};

TEST_P(OctomapExport, TheLibraryReadsBackEveryVoxelsState) {
  maps::MeasuredLayerOptions options;
  options.kind = GetParam();
  options.voxel_size = test::kWallRoomVoxel;
  auto layer = maps::makeMeasuredLayer(options);
  for (double x : {1.0, 2.0}) layer->integrate(test::wallFrame(x));
  layer->flush();
  // A box across the wall and beyond it, with negative indices (the layer saw from x = 1 m).
  const core::VoxelIndex first = test::wallRoomVoxel(0.5) - core::VoxelIndex(0, 12, 8);
  const Eigen::Vector3i dims(80, 24, 16);
  const std::string path = test::tempPath("measured_" + GetParam() + ".bt");
  maps::writeOctomapBinary(*layer, first, dims, path);

  octomap::OcTree tree(0.1);
  ASSERT_TRUE(tree.readBinary(path));
  EXPECT_DOUBLE_EQ(tree.getResolution(), test::kWallRoomVoxel);
  size_t counts[3] = {0, 0, 0};
  for (int z = 0; z < dims.z(); ++z)
    for (int y = 0; y < dims.y(); ++y)
      for (int x = 0; x < dims.x(); ++x) {
        const core::VoxelIndex v = first + core::VoxelIndex(x, y, z);
        const Eigen::Vector3d c = core::voxelCenter(v, test::kWallRoomVoxel);
        const octomap::OcTreeNode* node = tree.search(c.x(), c.y(), c.z());
        const core::VoxelState expected = layer->state(v);
        const core::VoxelState read = !node                       ? core::VoxelState::Unknown
                                      : tree.isNodeOccupied(node) ? core::VoxelState::Occupied
                                                                  : core::VoxelState::Free;
        ASSERT_EQ(read, expected) << GetParam() << " voxel " << v.transpose();
        ++counts[static_cast<int>(expected) % 3];
      }
  // The box holds voxels of all three states.
  for (size_t c : counts) EXPECT_GT(c, 0u);
}

INSTANTIATE_TEST_SUITE_P(Kinds, OctomapExport, testing::ValuesIn(maps::measuredLayerKinds()),
                         [](const testing::TestParamInfo<std::string>& info) { return info.param; });
