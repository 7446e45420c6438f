// occupiedVoxelMesh: the exposed faces of the occupied voxels, corners shared, wound outwards.
#include <cmath>
#include <map>

#include <gtest/gtest.h>

#include "scx/maps/voxel_mesh.h"

using namespace scx;

namespace {

// A layer whose occupied voxels are a given set (everything else free).
class SetLayer final : public maps::MeasuredLayer {
 public:
  explicit SetLayer(std::vector<core::VoxelIndex> occupied) : occupied_(std::move(occupied)) {}
  std::string kind() const override { return "set"; }
  double voxelSize() const override { return 0.5; }
  void integrate(const core::DepthFrame&) override {}
  core::VoxelState state(const core::VoxelIndex& v) const override {
    for (const auto& o : occupied_)
      if (o == v) return core::VoxelState::Occupied;
    return core::VoxelState::Free;
  }
  void save(const std::string&) const override {}

 private:
  std::vector<core::VoxelIndex> occupied_;
};

}  // namespace

TEST(VoxelMesh, OneVoxelIsAClosedOutwardCube) {
  const SetLayer layer({core::VoxelIndex(1, 0, -1)});
  const maps::Mesh m = maps::occupiedVoxelMesh(layer, core::VoxelIndex(-2, -2, -2), Eigen::Vector3i(5, 5, 5));
  EXPECT_EQ(m.vertices.size(), 8u);
  ASSERT_EQ(m.triangles.size(), 12u);
  const Eigen::Vector3f centre(0.75f, 0.25f, -0.25f);
  std::map<std::pair<int, int>, int> edges;
  for (const auto& t : m.triangles) {
    const Eigen::Vector3f a = m.vertices[t[0]], b = m.vertices[t[1]], c = m.vertices[t[2]];
    EXPECT_GT((b - a).cross(c - a).dot((a + b + c) / 3 - centre), 0.0f);  // normal points away from the voxel
    for (int k = 0; k < 3; ++k) ++edges[{t[k], t[(k + 1) % 3]}];
  }
  for (const auto& [e, n] : edges) {  // closed: each edge once each way
    EXPECT_EQ(n, 1);
    EXPECT_EQ(edges.count({e.second, e.first}), 1u);
  }
  for (const auto& v : m.vertices)
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(std::abs(v[k] - centre[k]), 0.25f, 1e-6f);
}

// Two neighbours share their inner face (not drawn) and its corners; a voxel outside the box is left out.
TEST(VoxelMesh, NeighboursShareCornersAndTheBoxClips) {
  const SetLayer layer({core::VoxelIndex(0, 0, 0), core::VoxelIndex(1, 0, 0), core::VoxelIndex(9, 9, 9)});
  const maps::Mesh m = maps::occupiedVoxelMesh(layer, core::VoxelIndex(0, 0, 0), Eigen::Vector3i(4, 4, 4));
  EXPECT_EQ(m.vertices.size(), 12u);
  EXPECT_EQ(m.triangles.size(), 20u);
}
