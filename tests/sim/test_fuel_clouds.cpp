// FUEL-style point-cloud worlds (an open map: a floor and the walls of a room sampled every 0.1 m,
// no ceiling), as the FUEL and ego-planner simulators ship them: imported with closed floors and
// walls, a volume that world.bounds and world.floor_z / ceiling_z keep bounded, and one ground
// truth for the ASCII and the binary file of the same cloud.
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "scx/core/files.h"
#include "scx/sim/ground_truth.h"
#include "scx/sim/world_loader.h"
#include "test_util.h"

using namespace scx;

namespace {

constexpr double kVoxel = 0.08;

// Points in decimetres: the ASCII file holds "0.3" (no float32 exactly), the binary file float32.
std::vector<Eigen::Vector3i> fuelRoom() {
  std::vector<Eigen::Vector3i> dm;
  for (int x = -10; x <= 50; ++x)
    for (int y = -10; y <= 40; ++y) dm.emplace_back(x, y, 0);  // the floor, beyond the room
  for (int z = 1; z <= 24; ++z) {
    for (int x = 0; x <= 40; ++x)
      for (int y : {0, 30}) dm.emplace_back(x, y, z);
    for (int y = 1; y < 30; ++y)
      for (int x : {0, 40}) dm.emplace_back(x, y, z);
  }
  return dm;
}

std::string header(size_t n, const char* data) {
  return "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n"
         "WIDTH " +
         std::to_string(n) + "\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " + std::to_string(n) + "\nDATA " + data +
         "\n";
}

std::string writeCloud(const std::string& name, bool binary) {
  const auto dm = fuelRoom();
  std::string body = header(dm.size(), binary ? "binary" : "ascii");
  for (const auto& p : dm) {
    if (binary) {
      for (int k = 0; k < 3; ++k) {
        const float v = static_cast<float>(p[k] / 10.0);
        body.append(reinterpret_cast<const char*>(&v), 4);
      }
    } else {
      char line[64];
      std::snprintf(line, sizeof line, "%.1f %.1f %.1f\n", p.x() / 10.0, p.y() / 10.0, p.z() / 10.0);
      body += line;
    }
  }
  const std::string path = test::tempPath(name);
  core::writeTextAtomic(path, body);
  return path;
}

sim::World load(const std::string& file, const std::string& extra = "") {
  sim::WorldOptions o;
  o.read(core::ConfigNode(YAML::Load("file: " + file + "\nstart: [2, 1.5, 1.2]\n" + extra), "world"));
  return sim::loadWorld(o);
}

// Observable voxels whose centre lies outside [lo, hi] in z.
size_t observableOutsideZ(const core::GroundTruthGrid& g, double lo, double hi) {
  size_t n = 0;
  for (int z = 0; z < g.dims().z(); ++z)
    for (int y = 0; y < g.dims().y(); ++y)
      for (int x = 0; x < g.dims().x(); ++x) {
        const core::VoxelIndex v = g.origin() + core::VoxelIndex(x, y, z);
        const double c = (v.z() + 0.5) * kVoxel;
        n += g.observable(v) && (c < lo || c > hi);
      }
  return n;
}

}  // namespace

TEST(FuelClouds, AsciiAndBinaryGiveOneGroundTruth) {
  const auto a = sim::buildGroundTruth(load(writeCloud("fuel_ascii.pcd", false)), kVoxel);
  const auto b = sim::buildGroundTruth(load(writeCloud("fuel_binary.pcd", true)), kVoxel);
  ASSERT_EQ(a.origin(), b.origin());
  ASSERT_EQ(a.dims(), b.dims());
  EXPECT_EQ(a.observableCount(), b.observableCount());
  size_t differing = 0;
  for (int z = 0; z < a.dims().z(); ++z)
    for (int y = 0; y < a.dims().y(); ++y)
      for (int x = 0; x < a.dims().x(); ++x) {
        const core::VoxelIndex v = a.origin() + core::VoxelIndex(x, y, z);
        differing += a.label(v) != b.label(v) || a.observable(v) != b.observable(v);
      }
  EXPECT_EQ(differing, 0u);
}

TEST(FuelClouds, FloorAndWallsAreClosed) {
  const sim::World world = load(writeCloud("fuel_closed.pcd", false));
  EXPECT_TRUE(world.clouds[0].inflation_from_spacing);
  EXPECT_NEAR(world.clouds[0].spacing, 0.1, 1e-6);
  const auto g = sim::buildGroundTruth(world, kVoxel);
  size_t floor_holes = 0, wall_holes = 0;
  for (int i = 0; i < 50; ++i)
    for (int j = 0; j < 37; ++j) floor_holes += !g.occupied(core::VoxelIndex(i, j, 0));  // [0, 4) x [0, 3) m
  for (int k = 1; k < 30; ++k)
    for (int j = 0; j < 37; ++j) wall_holes += !g.occupied(core::VoxelIndex(0, j, k));  // the wall x = 0
  EXPECT_EQ(floor_holes, 0u);
  EXPECT_EQ(wall_holes, 0u);
}

// Open, the map's free space reaches over the walls and round the floor's edge below it; a floor
// and a ceiling plane close it, world.bounds clips it.
TEST(FuelClouds, PlanesAndBoundsKeepTheVolumeBounded) {
  const std::string file = writeCloud("fuel_open.pcd", true);
  const auto open = sim::buildGroundTruth(load(file), kVoxel);
  EXPECT_GT(observableOutsideZ(open, -0.1, 2.5), 1000u);  // below the floor and above the walls

  const sim::World planes = load(file, "floor_z: 0\nceiling_z: 2.4\n");
  ASSERT_TRUE(planes.clip.has_value());
  const auto closed = sim::buildGroundTruth(planes, kVoxel);
  EXPECT_EQ(observableOutsideZ(closed, -0.1, 2.5), 0u);
  EXPECT_LT(closed.observableCount(), open.observableCount());

  const sim::World clipped = load(file, "bounds: {min: [0.4, 0.4, 0], max: [3.6, 2.6, 2.4]}\n");
  const auto inside = sim::buildGroundTruth(clipped, kVoxel);
  EXPECT_EQ(inside.origin(), core::VoxelIndex(5, 5, 0));
  EXPECT_EQ(inside.dims(), Eigen::Vector3i(40, 28, 30));  // [0.4, 3.6) / 0.08 ...
  EXPECT_LE(inside.observableCount(), 40u * 28u * 30u);
  EXPECT_GT(inside.observableCount(), 20000u);
  EXPECT_EQ(clipped.bounds().max(), Eigen::Vector3d(3.6, 2.6, 2.4));
}

TEST(FuelClouds, BadBoundsAndPlanesAreRefusedByKey) {
  const std::string file = writeCloud("fuel_bad.pcd", false);
  EXPECT_EQ(test::errorOf([&] { load(file, "bounds: {min: [0, 0, 0], max: [1, -1, 1]}\n"); }),
            "world.bounds: needs finite min < max in x, y and z");
  EXPECT_EQ(test::errorOf([&] { load(file, "bounds: {min: [0, 0, 0]}\n"); }), "world.bounds: needs 'min' and 'max'");
  EXPECT_EQ(test::errorOf([&] { load(file, "floor_z: 2\nceiling_z: 1\n"); }),
            "world.ceiling_z: must lie above floor_z");
  EXPECT_EQ(test::errorOf([&] { load(file, "bounds: {min: [3, 3, 0], max: [3.5, 3.5, 2]}\n"); }),
            "world.bounds: the start (2.00, 1.50, 1.20) lies outside them (3.00, 3.00, 0.00) .. (3.50, 3.50, 2.00) m");
  EXPECT_EQ(test::errorOf([&] {
              load(file, "bounds: {min: [30, 30, 0], max: [31, 31, 2]}\n");
            }).rfind("world.bounds: do not overlap the world's geometry", 0),
            0u);
}
