#include <functional>

#include <gtest/gtest.h>

#include "test_util.h"

#include "scx/core/error.h"
#include "scx/core/files.h"
#include "scx/core/semantic_class.h"
#include "scx/sim/ground_truth.h"
#include "scx/sim/world_loader.h"
#include "world_files.h"

using namespace scx;

using scx::test::errorOf;

namespace {

std::string loadError(const std::string& name, const std::string& text) {
  const std::string path = test::writeWorldFile(name, text);
  return errorOf([&] { sim::loadWorldFile(path); });
}

void writeBytes(const std::string& path, const std::string& bytes) { core::writeTextAtomic(path, bytes); }

std::string pcdHeader(size_t points, const std::string& data) {
  return "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH " +
         std::to_string(points) + "\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " + std::to_string(points) + "\nDATA " +
         data + "\n";
}

}  // namespace

TEST(WorldFiles, YamlPrimitivesAndUnits) {
  const auto world = sim::loadWorldFile(test::writeWorldFile("prims.yaml", R"(units: cm
name: prims
boxes:
  - {min: [0, 0, 0], max: [100, 50, 80], class: table}
cylinders:
  - {center: [200, 0], radius: 10, z: [0, 30], class: objects}
start: [50, 150, 100]
)"));
  EXPECT_EQ(world.name, "prims");
  ASSERT_EQ(world.boxes.size(), 1u);
  EXPECT_TRUE(world.boxes[0].max.isApprox(Eigen::Vector3d(1.0, 0.5, 0.8)));
  EXPECT_EQ(world.boxes[0].label, static_cast<uint8_t>(core::SemanticClass::Table));
  ASSERT_EQ(world.cylinders.size(), 1u);
  EXPECT_DOUBLE_EQ(world.cylinders[0].radius, 0.1);
  EXPECT_TRUE(world.start.isApprox(Eigen::Vector3d(0.5, 1.5, 1.0)));
}

TEST(WorldFiles, MeshThroughAssimp) {
  const std::string obj = test::tempPath("quad.obj");
  writeBytes(obj, "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n");
  const auto world = sim::loadWorldFile(test::writeWorldFile("with_mesh.yaml", R"(units: m
meshes:
  - {file: quad.obj, class: floor, offset: [0, 0, 0.5]}
start: [0.5, 0.5, 1.0]
)"));
  ASSERT_EQ(world.meshes.size(), 1u);
  EXPECT_EQ(world.meshes[0].triangles.size(), 2u);  // the quad is triangulated
  EXPECT_DOUBLE_EQ(world.meshes[0].vertices[0].z(), 0.5);
  const auto grid = sim::buildGroundTruth(world, 0.1);
  // The quad at z = 0.5 lies on the face between voxel layers 4 and 5: layer 5 owns it.
  EXPECT_TRUE(grid.occupied({3, 3, 5}));
  EXPECT_FALSE(grid.occupied({3, 3, 4}));
  // A bare mesh file is a world too (metres, class objects, automatic start).
  const auto bare = sim::loadWorldFile(obj);
  EXPECT_EQ(bare.meshes[0].label, static_cast<uint8_t>(core::SemanticClass::Objects));
}

TEST(WorldFiles, PointCloudsAsciiBinaryAndCompressed) {
  const std::string ascii = test::tempPath("cloud_ascii.pcd");
  writeBytes(ascii, pcdHeader(3, "ascii") + "0 0 0\n1 2 3\nnan nan nan\n");
  const auto a = sim::loadWorldFile(ascii);
  ASSERT_EQ(a.clouds.size(), 1u);
  ASSERT_EQ(a.clouds[0].points.size(), 2u);  // the NaN point is PCL's "invalid" and is skipped
  EXPECT_TRUE(a.clouds[0].points[1].isApprox(Eigen::Vector3d(1, 2, 3)));

  const std::string binary = test::tempPath("cloud_binary.pcd");
  const float xyz[6] = {0.5f, 0.25f, 0.125f, -1.f, 2.f, -3.f};
  writeBytes(binary, pcdHeader(2, "binary") + std::string(reinterpret_cast<const char*>(xyz), sizeof(xyz)));
  const auto b = sim::loadWorldFile(binary);
  ASSERT_EQ(b.clouds[0].points.size(), 2u);
  EXPECT_TRUE(b.clouds[0].points[1].isApprox(Eigen::Vector3d(-1, 2, -3)));

  // binary_compressed with an LZF stream of literals only: field-major x0 x1 y0 y1 z0 z1.
  const float soa[6] = {0.5f, -1.f, 0.25f, 2.f, 0.125f, -3.f};
  std::string lzf(1, static_cast<char>(23));  // a literal run of 24 bytes
  lzf += std::string(reinterpret_cast<const char*>(soa), sizeof(soa));
  const uint32_t sizes[2] = {static_cast<uint32_t>(lzf.size()), 24u};
  const std::string compressed = test::tempPath("cloud_compressed.pcd");
  writeBytes(compressed, pcdHeader(2, "binary_compressed") +
                             std::string(reinterpret_cast<const char*>(sizes), sizeof(sizes)) + lzf);
  const auto c = sim::loadWorldFile(compressed);
  ASSERT_EQ(c.clouds[0].points.size(), 2u);
  EXPECT_TRUE(c.clouds[0].points[0].isApprox(Eigen::Vector3d(0.5, 0.25, 0.125)));
  EXPECT_TRUE(c.clouds[0].points[1].isApprox(Eigen::Vector3d(-1, 2, -3)));
}

TEST(WorldFiles, EveryKindOfBadFileIsRefusedWithItsError) {
  auto has = [](const std::string& error, const std::string& part) { return error.find(part) != std::string::npos; };
  EXPECT_TRUE(has(loadError("empty.yaml", ""), "world file is empty"));
  EXPECT_TRUE(has(loadError("malformed.yaml", "units: m\nboxes: [ {min: [0,0"), "malformed YAML"));
  EXPECT_TRUE(has(loadError("unitless.yaml", "boxes:\n  - {min: [0,0,0], max: [1,1,1]}\n"), "has no 'units'"));
  EXPECT_TRUE(has(loadError("badunits.yaml", "units: feet\n"), "units: unknown value 'feet'"));
  EXPECT_TRUE(has(loadError("nogeometry.yaml", "units: m\n"), "world has no geometry"));
  EXPECT_TRUE(has(loadError("typo.yaml", "units: m\nboxs: []\n"), "boxs: unknown key"));
  EXPECT_TRUE(has(loadError("badclass.yaml", "units: m\nboxes:\n  - {min: [0,0,0], max: [1,1,1], class: sofaa}\n"),
                  "boxes[0].class: unknown class 'sofaa'"));
  EXPECT_TRUE(has(loadError("badbox.yaml", "units: m\nboxes:\n  - {min: [0,0,0], max: [1,0,1]}\n"),
                  "boxes[0]: max must exceed min"));
  EXPECT_TRUE(has(loadError("shortvec.yaml", "units: m\nboxes:\n  - {min: [0,0], max: [1,1,1]}\n"),
                  "boxes[0].min: expected 3 numbers"));
  EXPECT_TRUE(has(loadError("badopening.yaml",
                            "units: m\nwalls:\n  - {from: [0,0], to: [2,0], openings: [{from: 1.5, to: 2.5}]}\n"),
                  "must lie within the wall"));
  EXPECT_TRUE(has(loadError("diagonal.yaml", "units: m\nwalls:\n  - {from: [0,0], to: [2,1]}\n"), "axis-aligned"));
  EXPECT_TRUE(has(loadError("missingmesh.yaml", "units: m\nmeshes:\n  - {file: nothere.obj}\n"), "does not exist"));
  EXPECT_TRUE(has(loadError("world.txt", "hello"), "unknown world file type '.txt'"));
  EXPECT_TRUE(has(errorOf([] { sim::loadWorldFile("/nonexistent/world.yaml"); }), "does not exist"));

  EXPECT_TRUE(has(loadError("garbage.obj", "x\n"), "garbage.obj: cannot read mesh"));
  EXPECT_TRUE(has(loadError("text.obj", "this is not a mesh\n"), "text.obj: cannot read mesh"));
  EXPECT_TRUE(has(loadError("nofaces.obj", "v 0 0 0\nv 1 0 0\n"), "nofaces.obj: cannot read mesh"));
  EXPECT_TRUE(has(loadError("points.ply",
                            "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n"
                            "property float y\nproperty float z\nend_header\n0 0 0\n"),
                  "points.ply"));
  EXPECT_TRUE(has(loadError("empty.pcd", ""), "file is empty"));
  EXPECT_TRUE(has(loadError("nodata.pcd", "VERSION 0.7\nFIELDS x y z\nPOINTS 1\n"), "no DATA line"));
  EXPECT_TRUE(
      has(loadError("noxyz.pcd", "FIELDS a b c\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nPOINTS 1\nDATA ascii\n1 2 3\n"),
          "no x y z fields"));
  EXPECT_TRUE(has(loadError("zeropoints.pcd", pcdHeader(0, "ascii")), "no points"));
  EXPECT_TRUE(has(loadError("shortascii.pcd", pcdHeader(2, "ascii") + "1 2 3\n4 5\n"), "truncated ASCII data"));
  EXPECT_TRUE(
      has(loadError("shortbinary.pcd", pcdHeader(2, "binary") + std::string(13, '\0')), "truncated binary data"));
  EXPECT_TRUE(has(loadError("badkind.pcd", pcdHeader(1, "zip") + "x"), "unknown PCD DATA kind 'zip'"));
}

TEST(WorldFiles, WorldOptions) {
  sim::WorldOptions o;
  o.read(core::ConfigNode(YAML::Load("seed: 4\nstart: [1, 2, 1]\ngenerator: {style: office}"), "world"));
  EXPECT_EQ(o.generator.seed, 4u);
  EXPECT_EQ(o.generator.style, "office");
  EXPECT_TRUE(sim::loadWorld(o).start.isApprox(Eigen::Vector3d(1, 2, 1)));
  EXPECT_THROW(o.read(core::ConfigNode(YAML::Load("generator: {style: castle}"), "world")), Error);
}

// world.ply shares vertices between the triangles of one class: a box is its 8 corners; a corner
// used by two classes is written once for each.
TEST(WorldFiles, WorldPlySharesVerticesWithinAClass) {
  sim::World w;
  w.boxes.push_back({Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 1, 1), 3});
  sim::TriangleSoup soup = w.triangulate();
  soup.append(soup);       // a copy with 8 corners of its own
  soup.labels.back() = 5;  // one of its triangles of another class: its 3 corners again
  const std::string path = test::tempPath("shared.ply");
  sim::writeWorldPly(soup, path);
  const auto bytes = core::readFileBytes(path);
  const std::string text(bytes.begin(), bytes.end());
  EXPECT_NE(text.find("element vertex 19\n"), std::string::npos);  // 8 + 8 + 3 of class 5
  EXPECT_NE(text.find("element face 24\n"), std::string::npos);
  EXPECT_EQ(bytes.size(), text.find("end_header\n") + 11 + 19 * 15 + 24 * 13);
}
