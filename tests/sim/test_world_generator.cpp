#include <gtest/gtest.h>

#include <set>

#include <yaml-cpp/yaml.h>

#include "scx/core/config.h"
#include "scx/core/error.h"
#include "scx/core/files.h"
#include "scx/core/semantic_class.h"
#include "scx/sim/ground_truth.h"
#include "scx/sim/top_down_image.h"
#include "scx/sim/world_generator.h"
#include "test_util.h"

using namespace scx;

namespace {

// Free voxels in the horizontal slice at `z` inside the footprint, and how many of them are
// observable (reachable from the start).
std::pair<size_t, size_t> freeSlice(const core::GroundTruthGrid& g, double z, const Eigen::Vector2d& size) {
  size_t free = 0, reached = 0;
  const int k = static_cast<int>(z / g.voxelSize());
  for (int y = 0; y < static_cast<int>(size.y() / g.voxelSize()); ++y)
    for (int x = 0; x < static_cast<int>(size.x() / g.voxelSize()); ++x) {
      const core::VoxelIndex v(x, y, k);
      if (g.occupied(v)) continue;
      ++free;
      reached += g.observable(v);
    }
  return {free, reached};
}

}  // namespace

TEST(WorldGenerator, SameSeedGivesByteIdenticalFiles) {
  sim::GeneratorOptions o;
  o.seed = 11;
  std::vector<std::vector<uint8_t>> files;
  for (int run = 0; run < 2; ++run) {
    const sim::World w = sim::generateWorld(o);
    const auto grid = sim::buildGroundTruth(w, 0.08);
    const std::string dir = test::tempPath("determinism_" + std::to_string(run));
    core::makeDirectories(dir);
    sim::writeWorldPly(w.triangulate(), dir + "/world.ply");
    grid.save(dir + "/ground_truth.bin");
    sim::writeTopDownPng(grid, dir + "/floor_plan.png");
    for (const char* f : {"/world.ply", "/ground_truth.bin", "/floor_plan.png"})
      files.push_back(core::readFileBytes(dir + f));
  }
  for (int k = 0; k < 3; ++k) EXPECT_EQ(files[k], files[k + 3]) << k;
  o.seed = 12;
  EXPECT_NE(sim::generateWorld(o).boxes.size() + sim::generateWorld(o).cylinders.size(), 0u);
}

TEST(WorldGenerator, WorldsAreClosedConnectedAndFurnished) {
  for (const std::string style : {"apartment", "office", "flat"})
    for (uint64_t seed = 0; seed < 6; ++seed) {
      sim::GeneratorOptions o;
      o.seed = seed;
      o.style = style;
      const sim::World w = sim::generateWorld(o);
      const auto g = sim::buildGroundTruth(w, 0.08);
      const auto b = w.bounds();
      EXPECT_NEAR(b.min().z(), -0.1, 1e-9);
      EXPECT_GE(b.max().z(), 2.4 + 0.1 - 1e-9);
      EXPECT_LE(b.max().z(), 3.0 + 0.1 + 1e-9);
      EXPECT_NEAR(b.max().x() - b.min().x(), 12.0, 0.21);
      // No free space leaks out of the building: nothing observable outside the outer walls.
      for (size_t i = 0; i < g.size(); ++i) {
        if (!g.observableMask()[i]) continue;
        const Eigen::Vector3d c = core::voxelCenter(g.voxelAt(i), 0.08);
        ASSERT_TRUE(c.x() > -0.2 && c.x() < 12.2 && c.y() > -0.2 && c.y() < 10.2) << style << seed;
      }
      // Every room is reachable: almost all free space at 1 m is observable (pockets inside
      // furniture, such as between shelf boards, are the rest).
      const auto [free, reached] = freeSlice(g, 1.0, o.size);
      EXPECT_GT(static_cast<double>(reached), 0.97 * free) << style << " seed " << seed;
      std::set<int> classes(g.labels().begin(), g.labels().end());
      for (const auto c : {core::SemanticClass::Wall, core::SemanticClass::Floor, core::SemanticClass::Ceiling,
                           core::SemanticClass::Table, core::SemanticClass::Furniture, core::SemanticClass::Objects})
        EXPECT_TRUE(classes.count(static_cast<int>(c)))
            << style << seed << " lacks " << core::className(static_cast<int>(c));
    }
}

TEST(WorldGenerator, SizeKnobFromOneRoomToLargeFloors) {
  sim::GeneratorOptions one;
  one.size = {4.0, 3.5};
  one.min_rooms = one.max_rooms = 1;
  const sim::World small = sim::generateWorld(one);
  const auto g = sim::buildGroundTruth(small, 0.08);
  EXPECT_GT(g.observableCount(), 1000u);

  sim::GeneratorOptions large;
  large.size = {20.0, 15.0};
  large.min_rooms = 10;
  large.max_rooms = 14;
  large.style = "office";
  const sim::World big = sim::generateWorld(large);
  const auto gb = sim::buildGroundTruth(big, 0.08);
  const auto [free, reached] = freeSlice(gb, 1.0, large.size);
  EXPECT_GT(static_cast<double>(reached), 0.97 * free);

  sim::GeneratorOptions bad;
  bad.size = {1.0, 10.0};
  EXPECT_THROW(sim::generateWorld(bad), Error);
}

TEST(WorldGenerator, ThePaperScalePresetIsALargeFlatWithACorridor) {
  sim::GeneratorOptions o;
  o.read(core::ConfigNode(YAML::Load("{preset: paper_scale, seed: 3, max_rooms: 14}"), "world.generator"));
  EXPECT_EQ(o.preset, "paper_scale");
  EXPECT_EQ(o.style, "flat");
  EXPECT_EQ(o.size, Eigen::Vector2d(24.0, 16.0));
  EXPECT_EQ(o.min_rooms, 12);
  EXPECT_EQ(o.furniture_density, 1.5);
  EXPECT_EQ(o.max_rooms, 14);  // a key beside the preset overrides it
  EXPECT_EQ(o.seed, 3u);
  const sim::World w = sim::generateWorld(o);
  const auto g = sim::buildGroundTruth(w, 0.08);
  const auto [free, reached] = freeSlice(g, 1.0, o.size);
  EXPECT_GT(static_cast<double>(reached), 0.97 * free);
  EXPECT_NEAR(w.bounds().max().x() - w.bounds().min().x(), 24.0, 0.21);
  try {
    sim::GeneratorOptions().read(core::ConfigNode(YAML::Load("{preset: huge}"), "world.generator"));
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), "world.generator.preset: unknown value 'huge'; expected one of none, paper_scale");
  }
}
