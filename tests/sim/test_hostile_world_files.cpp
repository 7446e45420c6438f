// Crafted hostile world files, each refused with one line naming the file (or key)
// and the problem, and the limits of sim::WorldLimits.
#include <cstring>
#include <functional>

#include <gtest/gtest.h>

#include "scx/core/error.h"
#include "scx/core/files.h"
#include "scx/sim/ground_truth.h"
#include "scx/sim/world_loader.h"
#include "test_util.h"
#include "world_files.h"

using namespace scx;

namespace {

std::string write(const std::string& name, const std::string& bytes) {
  const std::string path = test::tempPath(name);
  core::writeTextAtomic(path, bytes);
  return path;
}

// The error of loading `bytes` as `name`; it must be one line and start with the file's path.
std::string refusal(const std::string& name, const std::string& bytes, const sim::WorldLimits& limits = {}) {
  const std::string path = write(name, bytes);
  const std::string e = test::errorOf([&] { sim::loadWorldFile(path, limits); });
  EXPECT_EQ(e.rfind(path + ": ", 0), 0u) << e;
  EXPECT_EQ(e.find('\n'), std::string::npos) << e;
  return e;
}

bool has(const std::string& s, const std::string& part) {
  if (s.find(part) != std::string::npos) return true;
  ADD_FAILURE() << "'" << s << "' lacks '" << part << "'";
  return false;
}

template <class T>
std::string bin(const T& v) {
  return std::string(reinterpret_cast<const char*>(&v), sizeof(v));
}

std::string pcdHeader(const std::string& fields, const std::string& points, const std::string& data) {
  return "# .PCD v0.7\nVERSION 0.7\n" + fields + "POINTS " + points + "\nDATA " + data + "\n";
}
const std::string kXyz = "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n";

std::string binaryPoints(int n) {
  std::string s;
  for (int i = 0; i < n; ++i)
    for (float v : {0.1f * i, 0.2f, 0.3f}) s += bin(v);
  return s;
}

// A PLY of `faces` declared triangles over 4 vertices; `body` follows end_header.
std::string plyHeader(const std::string& format, int faces) {
  return "ply\nformat " + format +
         " 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
         "element face " +
         std::to_string(faces) + "\nproperty list uchar int vertex_indices\nend_header\n";
}
const std::string kAsciiVertices = "0 0 0\n1 0 0\n1 1 0\n0 1 0\n";

std::string binaryPly(int32_t last_index) {
  std::string s = plyHeader("binary_little_endian", 2);
  for (float v : {0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 1.f, 1.f, 0.f, 0.f, 1.f, 0.f}) s += bin(v);
  for (int32_t i : {0, 1, 2}) s += (i == 0 ? std::string(1, '\3') : "") + bin(i);
  s += std::string(1, '\3') + bin(int32_t{0}) + bin(int32_t{2}) + bin(last_index);
  return s;
}

}  // namespace

TEST(HostileWorldFiles, PcdWhosePointSizeWouldOverflowIsRefused) {
  // 16 fields of SIZE = COUNT = 2^30: the per-point size wrapped to 12 and the readers ran off the data.
  std::string fields = "FIELDS x y z", size = "SIZE 4 4 4", type = "TYPE F F F", count = "COUNT 1 1 1";
  for (int i = 0; i < 13; ++i) {
    fields += " f" + std::to_string(i);
    size += " 1073741824";
    type += " U";
    count += " 1073741824";
  }
  const std::string header = fields + "\n" + size + "\n" + type + "\n" + count + "\n";
  for (const char* kind : {"binary", "binary_compressed"})
    EXPECT_TRUE(has(refusal("overflow.pcd", pcdHeader(header, "1", kind) + binaryPoints(1)),
                    "invalid SIZE of field f0 1073741824"));
  const std::string wide_count = "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 2000000000\n";
  EXPECT_TRUE(has(refusal("count.pcd", pcdHeader(wide_count, "1", "ascii") + "1 2 3\n"),
                  "invalid COUNT of field z 2000000000"));
}

TEST(HostileWorldFiles, PcdPointCountsOutOfReachAreRefusedWithTheLimit) {
  EXPECT_TRUE(has(refusal("exp.pcd", pcdHeader(kXyz, "1e15", "ascii") + "1 2 3\n"), "invalid POINTS '1e15'"));
  EXPECT_TRUE(has(refusal("neg.pcd", pcdHeader(kXyz, "-4", "ascii") + "1 2 3\n"), "invalid POINTS '-4'"));
  EXPECT_TRUE(has(refusal("huge.pcd", pcdHeader(kXyz, "1000000000000000", "binary") + binaryPoints(2)),
                  "1000000000000000 points exceed world.limits.max_points = 50000000"));
  sim::WorldLimits small;
  small.max_points = 3;
  EXPECT_TRUE(has(refusal("four.pcd", pcdHeader(kXyz, "4", "binary") + binaryPoints(4), small),
                  "4 points exceed world.limits.max_points = 3"));
}

TEST(HostileWorldFiles, PcdDataBeyondItsPointsIsRefused) {
  EXPECT_TRUE(has(refusal("more.pcd", pcdHeader(kXyz, "1", "ascii") + "1 2 3\n4 5 6\n"), "data beyond its 1 POINTS"));
  EXPECT_TRUE(has(refusal("moreb.pcd", pcdHeader(kXyz, "1", "binary") + binaryPoints(2)),
                  "12 bytes of data beyond its 1 POINTS"));
  EXPECT_TRUE(has(refusal("trail.pcd", pcdHeader(kXyz, "2", "binary") + binaryPoints(2) + "x"),
                  "1 bytes of data beyond its 2 POINTS"));
  EXPECT_TRUE(has(refusal("wh.pcd", "FIELDS x y z\nWIDTH 3\nHEIGHT 1\nPOINTS 2\nDATA ascii\n1 2 3\n4 5 6\n"),
                  "WIDTH x HEIGHT = 3 x 1 differs from POINTS 2"));
  EXPECT_TRUE(has(refusal("junk.pcd", pcdHeader(kXyz, "1", "ascii") + "1 2 3x\n"), "malformed value '3x'"));
}

TEST(HostileWorldFiles, AsciiAndBinaryOfOneCloudGiveTheSamePoints) {
  // 0.1, 0.7 and 1.3 are no floats: read as the header types them (float32) in both encodings.
  const float xyz[2][3] = {{0.1f, 0.7f, 1.3f}, {2.9f, 0.3f, 0.05f}};
  std::string binary;
  for (const auto& p : xyz)
    for (float v : p) binary += bin(v);
  const auto a = sim::loadWorldFile(write("a.pcd", pcdHeader(kXyz, "2", "ascii") + "0.1 0.7 1.3\n2.9 0.3 0.05\n"));
  const auto b = sim::loadWorldFile(write("b.pcd", pcdHeader(kXyz, "2", "binary") + binary));
  ASSERT_EQ(a.clouds[0].points.size(), 2u);
  EXPECT_EQ(a.clouds[0].points, b.clouds[0].points);
  EXPECT_EQ(a.clouds[0].points[0].x(), static_cast<double>(0.1f));
  EXPECT_NE(a.clouds[0].points[0].x(), 0.1);
  // SIZE 8 stays a double.
  const auto d = sim::loadWorldFile(
      write("d.pcd", pcdHeader("FIELDS x y z\nSIZE 8 8 8\nTYPE F F F\n", "1", "ascii") + "0.1 0.7 1.3\n"));
  EXPECT_EQ(d.clouds[0].points[0].x(), 0.1);
}

TEST(HostileWorldFiles, PlyWithOutOfRangeFaceIndicesIsRefused) {
  // Each crashed inside assimp's post-processing before the mesh was validated.
  for (const char* index : {"100000", "-5000000"})
    EXPECT_TRUE(has(refusal("badindex.ply", plyHeader("ascii", 2) + kAsciiVertices + "3 0 1 2\n3 0 2 " + index + "\n"),
                    "out of range"));
  EXPECT_TRUE(has(refusal("badindex_b.ply", binaryPly(1 << 30)), "out of range"));
  const std::string good = binaryPly(3);
  EXPECT_EQ(sim::loadWorldFile(write("good_b.ply", good)).meshes[0].triangles.size(), 2u);
  EXPECT_TRUE(has(refusal("short_b.ply", good.substr(0, good.size() - 9)), "truncated: face 1 of 2"));
}

TEST(HostileWorldFiles, PlyFaceWithoutCornersIsRefused) {
  // Found by fuzz_mesh in CI: assimp flagged the mesh as polygons, and its triangulation aborted.
  EXPECT_TRUE(has(refusal("empty_face.ply", plyHeader("ascii", 2) + kAsciiVertices + "0\n3 0 1 2\n"),
                  "face 0 has no vertex indices"));
  std::string binary = binaryPly(3);
  const size_t second_face = binary.size() - (1 + 3 * 4);
  binary = binary.substr(0, second_face) + std::string(1, '\0');
  EXPECT_TRUE(has(refusal("empty_face_b.ply", binary), "face 1 has no vertex indices"));
}

TEST(HostileWorldFiles, MalformedObjIsRefused) {
  // Found by fuzz_mesh: assimp's OBJ reader gives up on it (and leaks, see tests/fuzz/lsan_suppressions.txt).
  const std::vector<uint8_t> file =
      core::readFileBytes(std::string(SCX_SOURCE_DIR) + "/tests/fuzz/corpus/mesh/assimp_obj_leak.obj");
  const std::string bytes(file.begin(), file.end());
  EXPECT_TRUE(has(refusal("leak.obj", bytes), "cannot read mesh"));
}

TEST(HostileWorldFiles, PlyThatWouldHangAssimpIsRefused) {
  EXPECT_TRUE(has(refusal("noend.ply", "ply\nformat ascii 1.0\n"), "PLY header has no end_header line"));
  std::string noise;
  for (int i = 0; i < 200; ++i) noise += static_cast<char>((i * 97 + 13) % 256);
  EXPECT_TRUE(has(refusal("noise.ply", plyHeader("ascii", 2) + noise), "malformed value"));
  EXPECT_TRUE(has(refusal("noise_b.ply", plyHeader("binary_little_endian", 2) + noise), "truncated: face 0 of 2"));
}

TEST(HostileWorldFiles, PlyWithMissingFacesOrTruncatedDataIsRefused) {
  std::string twelve;
  for (int i = 0; i < 12; ++i) twelve += "3 0 1 2\n";
  EXPECT_TRUE(
      has(refusal("faces.ply", plyHeader("ascii", 1000) + kAsciiVertices + twelve), "truncated: face 12 of 1000"));
  EXPECT_TRUE(
      has(refusal("trunc.ply", plyHeader("ascii", 2) + kAsciiVertices + "3 0 1 2\n3 0 1\n"), "truncated: face 1 of 2"));
  EXPECT_TRUE(has(refusal("extra.ply", plyHeader("ascii", 1) + kAsciiVertices + "3 0 1 2\n3 0 2 3\n"),
                  "data after the declared elements"));
  sim::WorldLimits small;
  small.max_faces = 1;
  EXPECT_TRUE(has(refusal("many.ply", plyHeader("ascii", 2) + kAsciiVertices + "3 0 1 2\n3 0 2 3\n", small),
                  "2 face elements exceed world.limits.max_faces = 1"));
}

TEST(HostileWorldFiles, AsciiPlyElementsAreOnePerLine) {
  // Found by fuzz_mesh: a NUL inside a value ended the value check early, and assimp, which reads one
  // element per line, then aborted in its triangulation (an ai_assert).
  EXPECT_TRUE(has(refusal("nul.ply", plyHeader("ascii", 2) + "0 0 0\n1 0 0" + std::string(1, '\0') +
                                         "\n\n1 1 0\n0 1 0\n3 0 1 2\n3 0 2 3\n"),
                  "malformed value '0"));
  EXPECT_TRUE(has(refusal("empty_line.ply", plyHeader("ascii", 1) + "0 0 0\n\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n"),
                  "truncated: vertex 1 of 4"));
  EXPECT_TRUE(has(refusal("split.ply", plyHeader("ascii", 1) + "0 0\n0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n"),
                  "truncated: vertex 0 of 4"));
  EXPECT_TRUE(has(refusal("joined.ply", plyHeader("ascii", 1) + "0 0 0 1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n"),
                  "more values than declared in vertex 0"));
  const std::string crlf = plyHeader("ascii", 1) + "0 0 0\r\n1 0 0\r\n1 1 0 \r\n0 1 0\r\n3 0 1 2\r\n";
  EXPECT_EQ(sim::loadWorldFile(write("crlf.ply", crlf)).meshes.size(), 1u);
}

TEST(HostileWorldFiles, ACloudTooSmallToMeasureHasNoSpacing) {
  // Found by fuzz_pcd: two points 1e-200 m apart gave zero-sized search cells, and the cell of a
  // point was NaN cast to an integer (undefined behaviour, UBSan).
  const std::string doubles = "FIELDS x y z\nSIZE 8 8 8\nTYPE F F F\nCOUNT 1 1 1\n";
  const auto world = sim::loadWorldFile(write("speck.pcd", pcdHeader(doubles, "2", "ascii") + "0 0 0\n0 0 1e-200\n"));
  ASSERT_EQ(world.clouds.size(), 1u);
  EXPECT_EQ(world.clouds[0].spacing, 0.0);
}

TEST(HostileWorldFiles, FilesAreKnownByTheirContent) {
  const std::string cloud = pcdHeader(kXyz, "1", "ascii") + "1 2 3\n";
  EXPECT_EQ(sim::loadWorldFile(write("cloud.txt", cloud)).clouds.size(), 1u);
  EXPECT_EQ(sim::loadWorldFile(write("mesh.dat", plyHeader("ascii", 1) + kAsciiVertices + "3 0 1 2\n")).meshes.size(),
            1u);
  EXPECT_TRUE(has(refusal("notply.ply", "solid ascii\n"), "not a .ply file"));
  EXPECT_TRUE(has(refusal("x.bin", "abc"), "unknown world file type '.bin'"));
}

TEST(HostileWorldFiles, OversizedFilesAndGridsAreRefusedWithTheirLimit) {
  sim::WorldLimits tiny;
  tiny.max_file_bytes = 10;
  EXPECT_TRUE(has(refusal("big.yaml", test::kClosedRoomYaml, tiny), "bytes exceed world.limits.max_file_bytes = 10"));
  const std::string far = write("far.yaml",
                                "units: m\nboxes:\n  - {min: [0, 0, 0], max: [1, 1, 1]}\n"
                                "  - {min: [1.0e7, 0, 0], max: [1.00001e7, 1, 1]}\nstart: [0.5, 0.5, 1.5]\n");
  const auto world = sim::loadWorldFile(far);
  EXPECT_TRUE(has(test::errorOf([&] { sim::buildGroundTruth(world, 0.08); }),
                  "voxels at 0.080000 m exceed world.limits.max_grid_voxels = 2000000000"));
  const std::string overflow = write("overflow.yaml",
                                     "units: m\nboxes:\n  - {min: [-1.0e300, 0, 0], max: [1.0e300, 1, 1]}\n"
                                     "start: [0, 0.5, 0.5]\n");
  EXPECT_TRUE(has(test::errorOf([&] { sim::buildGroundTruth(sim::loadWorldFile(overflow), 0.08); }),
                  "exceed world.limits.max_grid_voxels"));
}

TEST(HostileWorldFiles, PointCloudInflationIsBounded) {
  write("one.pcd", pcdHeader(kXyz, "1", "ascii") + "1 2 3\n");
  EXPECT_TRUE(has(refusal("inflated.yaml", "units: m\npoint_clouds:\n  - {file: one.pcd, inflation: 3}\n"),
                  "point_clouds[0].inflation: 3.000000 m exceeds world.limits.max_inflation = 0.500000 m"));
}

TEST(HostileWorldFiles, GeometryOfClassEmptyIsRefused) {
  EXPECT_TRUE(has(refusal("empty.yaml", "units: m\nboxes:\n  - {min: [0, 0, 0], max: [1, 1, 1], class: empty}\n"),
                  "boxes[0].class: 'empty' is free space, not a class of geometry"));
}

TEST(HostileWorldFiles, AStartOutsideTheWorldIsRefused) {
  const std::string room = write("room.yaml", test::kClosedRoomYaml);
  sim::WorldOptions o;
  o.file = room;
  o.start = Eigen::Vector3d(100, 100, 1);
  EXPECT_TRUE(
      has(test::errorOf([&] { sim::loadWorld(o); }), "world.start: (100.000000, 100.000000, 1.000000) lies outside"));
  o.start = Eigen::Vector3d(2, 1.5, 1.0);
  EXPECT_EQ(sim::loadWorld(o).start, *o.start);
  std::string far = test::kClosedRoomYaml;
  far.replace(far.find("start: [2.0, 1.5, 1.2]"), 22, "start: [2.0, 1.5, 9.0]");
  EXPECT_TRUE(has(refusal("far_start.yaml", far), "start: (2.000000, 1.500000, 9.000000) lies outside"));
}

TEST(HostileWorldFiles, LimitsAreOptionsOfTheWorldSection) {
  sim::WorldOptions o;
  o.read(core::ConfigNode(YAML::Load("limits: {max_points: 10, max_inflation: 0.2}"), "world"));
  EXPECT_EQ(o.limits.max_points, 10u);
  EXPECT_EQ(o.limits.max_inflation, 0.2);
  EXPECT_EQ(
      test::errorOf([] { sim::WorldOptions().read(core::ConfigNode(YAML::Load("limits: {max_pionts: 1}"), "world")); }),
      "world.limits.max_pionts: unknown key");
  o.limits.max_inflation = -1;
  EXPECT_EQ(test::errorOf([&] { o.validate("world"); }), "world.limits.max_inflation: must not be negative, got -1");
}

TEST(HostileWorldFiles, ACloudWithoutInflationGetsTheOneClosingItsSpacing) {
  // A floor (and a ceiling) sampled every 0.1 m, as FUEL's clouds are: on 0.08-m voxels, every fifth row of voxels
  // holds no point.
  std::string rows;
  int points = 0;
  for (const char* z : {" 0\n", " 2.4\n"})  // floor and ceiling
    for (int i = 0; i <= 40; ++i)
      for (int j = 0; j <= 32; ++j, ++points) rows += std::to_string(0.1 * i) + " " + std::to_string(0.1 * j) + z;
  const std::string cloud = write("floor.pcd", pcdHeader(kXyz, std::to_string(points), "ascii") + rows);
  const auto world = sim::loadWorldFile(cloud);
  ASSERT_EQ(world.clouds.size(), 1u);
  EXPECT_NEAR(world.clouds[0].spacing, 0.1, 1e-6);
  EXPECT_TRUE(world.clouds[0].inflation_from_spacing);
  EXPECT_NEAR(world.clouds[0].inflation, 0.1 / std::sqrt(2.0), 1e-6);
  auto holes = [](const sim::World& w) {
    const auto grid = sim::buildGroundTruth(w, 0.08);
    int n = 0;
    for (int i = 0; i < 50; ++i)
      for (int j = 0; j < 40; ++j) n += grid.label(core::VoxelIndex(i, j, 0)) == 0;
    return n;
  };
  EXPECT_EQ(holes(world), 0);
  write("floor_world.yaml", "units: m\npoint_clouds:\n  - {file: floor.pcd, inflation: 0}\n");
  const auto bare = sim::loadWorldFile(test::tempPath("floor_world.yaml"));
  EXPECT_FALSE(bare.clouds[0].inflation_from_spacing);
  EXPECT_GT(holes(bare), 0);
}
