#include <cmath>
// The network on a tiny dataset: a few training steps lower its loss; a saved and loaded model predicts
// identically; missing, truncated, foreign and incompatible model files fail with a named error.
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "scx/core/binary_io.h"
#include "scx/core/error.h"
#include "scx/core/files.h"
#include "scx/learning/dataset.h"
#include "scx/learning/network_predictor.h"
#include "scx/learning/training.h"

namespace {

namespace fs = std::filesystem;
using scx::learning::ScNetwork;

// A 20 x 20 x 12 volume, a 32 x 24 camera and three views of one world.
scx::learning::DatasetOptions tinyOptions() {
  scx::learning::DatasetOptions o;
  o.views = 3;
  o.camera.width = 32;
  o.camera.height = 24;
  o.volume.dims = {20, 20, 12};
  o.volume.ahead = 0.8;
  return o;
}

scx::learning::NetworkConfig tinyConfig() {
  scx::learning::NetworkConfig c;
  c.depth_channels = 2;
  c.trunk_channels = 4;
  c.dilations = {1, 2};
  c.seed = 7;
  return c;
}

struct TinyData : ::testing::Test {
  static void SetUpTestSuite() {
    samples_ = new std::vector<scx::learning::ScSample>(scx::learning::synthesizeWorld(tinyOptions(), 1000));
  }
  static void TearDownTestSuite() { delete samples_; }

  ScNetwork tinyNetwork() const {
    const auto o = tinyOptions();
    return ScNetwork(tinyConfig(), {o.camera.intrinsics(), o.volume, 5.0});
  }
  std::vector<const scx::learning::ScSample*> batch() const {
    std::vector<const scx::learning::ScSample*> b;
    for (const auto& s : *samples_) b.push_back(&s);
    return b;
  }
  std::string tempPath(const std::string& name) const {
    return (fs::temp_directory_path() / ("scx_test_network_model_" + name)).string();
  }

  static std::vector<scx::learning::ScSample>* samples_;
};
std::vector<scx::learning::ScSample>* TinyData::samples_ = nullptr;

TEST_F(TinyData, DatasetHasTheRequestedViews) { ASSERT_EQ(samples_->size(), 3u); }

TEST_F(TinyData, AFewStepsLowerTheLoss) {
  scx::learning::setTorchThreads(1);
  ScNetwork net = tinyNetwork();
  scx::learning::TrainerOptions fast;
  fast.learning_rate = 1e-2;
  scx::learning::Trainer trainer(net, fast);
  const double before = trainer.loss(batch());
  for (int step = 0; step < 15; ++step) trainer.step(batch());
  const double after = trainer.loss(batch());
  EXPECT_LT(after, 0.9 * before) << "before " << before << ", after " << after;
}

TEST_F(TinyData, SavedAndLoadedModelPredictsIdentically) {
  scx::learning::setTorchThreads(1);
  ScNetwork net = tinyNetwork();
  scx::learning::TrainerOptions fast;
  fast.learning_rate = 1e-2;
  scx::learning::Trainer trainer(net, fast);
  for (int step = 0; step < 2; ++step) trainer.step(batch());
  std::array<double, scx::core::kNumClasses> confidence{};
  for (int c = 0; c < scx::core::kNumClasses; ++c) confidence[c] = 0.05 * c;
  net.setClassConfidence(confidence);
  net.setEmptyLogitBias(1.25);
  const std::string path = tempPath("roundtrip.scxnet");
  net.save(path);
  ScNetwork loaded = ScNetwork::load(path);
  fs::remove(path);
  EXPECT_EQ(loaded.config(), net.config());
  EXPECT_EQ(loaded.parameterCount(), net.parameterCount());
  EXPECT_TRUE(loaded.calibrated());
  EXPECT_EQ(loaded.classConfidence(), confidence);
  EXPECT_EQ(loaded.emptyLogitBias(), 1.25);
  for (const auto& s : *samples_) EXPECT_EQ(loaded.classPlanes(s.frame), net.classPlanes(s.frame));
}

TEST_F(TinyData, CalibrationReachesOccupancyFusion) {
  ScNetwork net = tinyNetwork();
  scx::maps::FusionOptions fusion;
  EXPECT_THROW(scx::learning::applyCalibration(net, fusion), scx::Error);
  std::array<double, scx::core::kNumClasses> confidence{};
  confidence[7] = 0.61;
  net.setClassConfidence(confidence);
  scx::learning::applyCalibration(net, fusion);
  EXPECT_EQ(fusion.class_confidence[7], 0.61);
  EXPECT_EQ(fusion.class_confidence[3], 0.0);
  // A class calibrated to 1 (every prediction occupied) saturates the clamp range in one update
  // instead of being infinite: from the lower clamp bound, one detection reaches the upper one.
  confidence[4] = 1.0;
  net.setClassConfidence(confidence);
  scx::learning::applyCalibration(net, fusion);
  EXPECT_NO_THROW(fusion.validate("fusion"));
  const double increment = std::log((1 + fusion.class_confidence[4]) / (1 - fusion.class_confidence[4]));
  EXPECT_NEAR(increment, scx::maps::logOdds(fusion.clamp.y()) - scx::maps::logOdds(fusion.clamp.x()), 1e-9);
}

void expectErrorContaining(const std::string& path, const std::string& what) {
  try {
    ScNetwork::load(path);
    ADD_FAILURE() << "loading " << path << " did not fail";
  } catch (const scx::Error& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
  }
}

TEST_F(TinyData, BadModelFilesFailWithANamedError) {
  const std::string missing = tempPath("missing.scxnet");
  fs::remove(missing);
  expectErrorContaining(missing, "");

  ScNetwork net = tinyNetwork();
  const std::string truncated = tempPath("truncated.scxnet");
  net.save(truncated);
  fs::resize_file(truncated, fs::file_size(truncated) / 2);
  expectErrorContaining(truncated, "checksum mismatch");

  const std::string foreign = tempPath("foreign.scxnet");
  scx::learning::saveShard(foreign, tinyOptions().volume, 1000, *samples_);
  expectErrorContaining(foreign, "wrong magic");

  const std::string future = tempPath("future.scxnet");
  scx::core::BinaryWriter(std::string("SCXSCNET"), 2).save(future);
  expectErrorContaining(future, "version 2");

  // A model for another volume or camera is refused where it is used.
  const std::string other = tempPath("other_volume.scxnet");
  net.save(other);
  scx::learning::NetworkOptions options;
  options.model = other;
  EXPECT_THROW(scx::learning::NetworkPredictor::fromOptions(options, scx::core::ScVolumeOptions{}), scx::Error);
  scx::core::DepthFrame frame = (*samples_)[0].frame;
  frame.intrinsics.fx *= 2.0;
  EXPECT_THROW(net.predict(frame), scx::Error);
  for (const auto& p : {truncated, foreign, future, other}) fs::remove(p);
}

TEST_F(TinyData, AModelWhoseDeclaredArchitectureDiffersFromItsParametersIsRefused) {
  // trunk_channels 16 -> 256 with the checksum recomputed loaded, and the field was silently ignored.
  const std::string path = tempPath("wide_trunk.scxnet");
  tinyNetwork().save(path);
  auto bytes = scx::core::readFileBytes(path);
  const int32_t trunk = 256;
  std::memcpy(&bytes[8 + 4 + 4], &trunk, sizeof(trunk));  // magic, version, depth_channels
  bytes.resize(bytes.size() - 4);
  const uint32_t crc = scx::core::crc32(bytes.data(), bytes.size());
  scx::core::writeFileAtomic(path, {{bytes.data(), bytes.size()}, {&crc, sizeof(crc)}});
  expectErrorContaining(path, "incompatible model: parameter");
  fs::remove(path);
}

}  // namespace
