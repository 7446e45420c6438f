// Dataset synthesis: deterministic by seed, targets placed as the volume is (255 only outside the
// world's bounds), camera poses as a MAV flies, and shards that round-trip exactly.
#include <filesystem>

#include <gtest/gtest.h>

#include "scx/core/error.h"
#include "scx/core/pose.h"
#include "scx/learning/dataset.h"

namespace {

namespace fs = std::filesystem;

scx::learning::DatasetOptions smallOptions() {
  scx::learning::DatasetOptions o;
  o.views = 2;
  o.camera.width = 40;
  o.camera.height = 30;
  return o;
}

TEST(Dataset, SplitsUseDisjointSeedRanges) {
  const auto train = scx::learning::splitSeeds("train"), val = scx::learning::splitSeeds("val"),
             test = scx::learning::splitSeeds("test");
  EXPECT_LE(train.first + train.capacity, val.first);
  EXPECT_LE(val.first + val.capacity, test.first);
  EXPECT_GE(train.first, 1000u);
  EXPECT_THROW(scx::learning::splitSeeds("tset"), scx::Error);
}

TEST(Dataset, DeterministicByWorldSeedAndPlacedAsTheVolume) {
  const auto o = smallOptions();
  const auto a = scx::learning::synthesizeWorld(o, 1001);
  const auto b = scx::learning::synthesizeWorld(o, 1001);
  ASSERT_EQ(a.size(), 2u);
  ASSERT_EQ(b.size(), 2u);
  for (size_t k = 0; k < a.size(); ++k) {
    EXPECT_TRUE(a[k].frame.T_W_C.isApprox(b[k].frame.T_W_C, 0.0));
    EXPECT_EQ(a[k].frame.depth, b[k].frame.depth);
    EXPECT_EQ(a[k].target, b[k].target);
    EXPECT_EQ(a[k].mask, b[k].mask);
    const Eigen::Vector3d p = a[k].frame.T_W_C.translation();
    EXPECT_GE(p.z(), o.sampling.min_height);
    EXPECT_LE(p.z(), o.sampling.max_height);
    EXPECT_EQ(a[k].target.size(), o.volume.voxelCount());
  }
  EXPECT_NE(scx::learning::synthesizeWorld(o, 1002)[0].frame.depth, a[0].frame.depth);
}

TEST(Dataset, ShardsRoundTrip) {
  const auto o = smallOptions();
  const auto samples = scx::learning::synthesizeWorld(o, 1003);
  const fs::path dir = fs::temp_directory_path() / "scx_test_dataset_shards";
  fs::remove_all(dir);
  fs::create_directories(dir);
  scx::learning::saveShard((dir / "shard_001003.scxds").string(), o.volume, 1003, samples);
  const scx::learning::ScDataset data = scx::learning::loadDataset(dir.string());
  fs::remove_all(dir);
  ASSERT_EQ(data.samples.size(), samples.size());
  EXPECT_EQ(data.volume.dims, o.volume.dims);
  for (size_t k = 0; k < samples.size(); ++k) {
    EXPECT_EQ(data.samples[k].world_seed, 1003u);
    EXPECT_TRUE(data.samples[k].frame.T_W_C.isApprox(samples[k].frame.T_W_C, 0.0));
    EXPECT_EQ(data.samples[k].frame.intrinsics.width, 40);
    EXPECT_EQ(data.samples[k].frame.depth, samples[k].frame.depth);
    EXPECT_EQ(data.samples[k].target, samples[k].target);
    EXPECT_EQ(data.samples[k].mask, samples[k].mask);
  }
  EXPECT_THROW(scx::learning::loadDataset(dir.string()), scx::Error);
}

}  // namespace
