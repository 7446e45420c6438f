// Marching cubes of an integrated box room closes: every edge is shared by exactly two triangles
// (once in each direction), and the surface is a sphere topologically (V - E + F = 2).
#include <cmath>
#include <map>

#include <gtest/gtest.h>

#include "analytic_scene.h"
#include "scx/core/files.h"
#include "scx/maps/mesh.h"
#include "scx/maps/tsdf_layer.h"
#include "test_util.h"

using namespace scx;
using namespace scx::maps;

namespace {

constexpr double kVoxel = 0.08;

// The empty room seen in the six directions of a cube map (100 deg views, so that they overlap at the
// seams) from its middle and from near each of its corners, so that no corner is seen only at a
// grazing angle.
TsdfLayer boxRoom() {
  test::AnalyticScene room;
  room.room = Eigen::AlignedBox3d(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(6, 4.98, 2.98));  // see analytic_scene.h
  const auto k = core::CameraIntrinsics::fromHorizontalFov(128, 128, 100.0 * M_PI / 180.0, 5.0);
  TsdfLayer layer(kVoxel, TsdfLayerOptions());
  for (const Eigen::Vector3d& spot :
       {Eigen::Vector3d(3.01, 2.47, 1.51), Eigen::Vector3d(1.03, 0.99, 1.51), Eigen::Vector3d(4.97, 1.01, 1.49),
        Eigen::Vector3d(4.99, 3.97, 1.52), Eigen::Vector3d(1.01, 4.03, 1.48)}) {
    for (int i = 0; i < 4; ++i) layer.integrate(room.render(core::cameraPose(spot, i * M_PI / 2), k));
    for (double pitch : {M_PI / 2, -M_PI / 2}) layer.integrate(room.render(core::cameraPose(spot, 0.0, pitch), k));
  }
  return layer;
}

}  // namespace

TEST(Mesh, BoxRoomIsClosedAndFacesTheFreeSide) {
  const TsdfLayer layer = boxRoom();
  const Mesh mesh = extractMesh(layer.tsdf());
  ASSERT_GT(mesh.triangles.size(), 10000u);

  std::map<std::pair<int, int>, int> directed;
  for (const auto& t : mesh.triangles)
    for (int i = 0; i < 3; ++i) ++directed[{t[i], t[(i + 1) % 3]}];
  size_t undirected = 0;
  for (const auto& [edge, count] : directed) {
    ASSERT_EQ(count, 1) << "edge " << edge.first << "-" << edge.second << " used twice in one direction";
    ASSERT_EQ(directed.count({edge.second, edge.first}), 1u) << "open edge " << edge.first << "-" << edge.second;
    undirected += edge.first < edge.second;
  }
  const long euler = static_cast<long>(mesh.vertices.size()) - static_cast<long>(undirected) +
                     static_cast<long>(mesh.triangles.size());
  EXPECT_EQ(euler, 2);

  const Eigen::Vector3f inside(3.0f, 2.5f, 1.5f);
  test::AnalyticScene room;
  room.room = Eigen::AlignedBox3d(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(6, 4.98, 2.98));  // see analytic_scene.h
  for (const auto& v : mesh.vertices) ASSERT_LT(std::abs(room.signedDistance(v.cast<double>())), 0.5 * kVoxel);
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3f a = mesh.vertices[t[0]], b = mesh.vertices[t[1]], c = mesh.vertices[t[2]];
    ASSERT_GT((b - a).cross(c - a).dot(inside - (a + b + c) / 3.0f), 0.0f);
  }
}

TEST(Mesh, PlyHoldsEveryVertexAndTriangle) {
  const Mesh mesh = extractMesh(boxRoom().tsdf());
  const std::string path = test::tempPath("room.ply");
  writeMeshPly(mesh, path);
  const auto bytes = core::readFileBytes(path);
  const std::string text(bytes.begin(), bytes.end());
  const std::string header_end = "end_header\n";
  const size_t body = text.find(header_end) + header_end.size();
  EXPECT_EQ(text.rfind("ply\nformat binary_little_endian 1.0\n", 0), 0u);
  EXPECT_NE(text.find("element vertex " + std::to_string(mesh.vertices.size()) + "\n"), std::string::npos);
  EXPECT_NE(text.find("element face " + std::to_string(mesh.triangles.size()) + "\n"), std::string::npos);
  EXPECT_EQ(bytes.size(), body + 12 * mesh.vertices.size() + 13 * mesh.triangles.size());
  float first[3];
  std::memcpy(first, bytes.data() + body, sizeof(first));
  EXPECT_EQ(first[0], mesh.vertices[0].x());
  EXPECT_EQ(first[2], mesh.vertices[0].z());
}
