// Predictors chosen by name from the one registration table.
#include <gtest/gtest.h>

#include "scx/core/error.h"
#include "scx/learning/predictor_registry.h"
#include "test_util.h"

using scx::learning::PredictorOptions;

using scx::test::errorOf;

namespace {

PredictorOptions read(const std::string& yaml) {
  PredictorOptions o;
  o.read(scx::core::ConfigNode(YAML::Load(yaml), "predictor"));
  return o;
}

}  // namespace

TEST(PredictorRegistry, Kinds) {
  EXPECT_EQ(scx::learning::predictorKinds(), (std::vector<std::string>{"oracle", "replay", "network"}));
}

TEST(PredictorRegistry, ReadsOptions) {
  const auto o =
      read("kind: oracle\nvolume: {dims: [30, 20, 10], ahead: 1.5, z_min: 0.0}\noracle: {bypass_fusion: false}");
  EXPECT_EQ(o.volume.dims, Eigen::Vector3i(30, 20, 10));
  EXPECT_DOUBLE_EQ(o.volume.ahead, 1.5);
  EXPECT_DOUBLE_EQ(o.volume.z_min, 0.0);
  EXPECT_FALSE(o.oracle.bypass_fusion);
  EXPECT_EQ(errorOf([] { read("kind: oracel"); }),
            "predictor.kind: unknown value 'oracel'; expected one of oracle, replay, network");
  EXPECT_EQ(errorOf([] { read("volume: {dims: [30, 20.5, 10]}"); }),
            "predictor.volume.dims[1]: expected an integer, got '20.5'");
  EXPECT_EQ(errorOf([] { read("volume: {dims: [30, 20]}"); }),
            "predictor.volume.dims: expected 3 integers, got a list");
  EXPECT_EQ(errorOf([] { read("oracle: {bypass: true}"); }), "predictor.oracle.bypass: unknown key");
}

TEST(PredictorRegistry, MakesOracleFromTheGroundTruth) {
  scx::core::GroundTruthGrid gt(0.08, scx::core::VoxelIndex::Zero(), Eigen::Vector3i(4, 4, 4));
  const auto o = read("kind: oracle\nvolume: {dims: [2, 2, 2]}");
  const auto predictor = scx::learning::makePredictor(o, {&gt});
  EXPECT_EQ(predictor->kind(), "oracle");
  EXPECT_TRUE(predictor->bypassesFusion());
  EXPECT_EQ(predictor->predict(scx::core::DepthFrame{}).voxelCount(), 8u);
  EXPECT_EQ(errorOf([&] { scx::learning::makePredictor(o, {}); }),
            "predictor.kind: 'oracle' needs the world's ground truth");
}

TEST(PredictorRegistry, MakesReplayFromAFile) {
  EXPECT_EQ(errorOf([] { scx::learning::makePredictor(read("kind: replay"), {}); }),
            "predictor.replay.file: must name a recording");
  const std::string path = scx::test::tempPath("empty.screc");
  scx::learning::RecordingHeader header;
  header.predictor = "oracle";
  header.bypass_fusion = true;
  scx::learning::Recording(header).save(path);
  const auto predictor = scx::learning::makePredictor(read("kind: replay\nreplay: {file: " + path + "}"), {});
  EXPECT_EQ(predictor->kind(), "replay");
  EXPECT_TRUE(predictor->bypassesFusion());
}

// A run names and hashes the model its predictor runs; the registry says which kinds run one.
TEST(PredictorRegistry, SaysWhichKindsRunATrainedModel) {
  EXPECT_FALSE(scx::learning::predictorModel(read("kind: oracle")));
  EXPECT_FALSE(scx::learning::predictorModel(read("kind: replay")));
  EXPECT_EQ(scx::learning::predictorModel(read("kind: network\nnetwork: {model: m.scxnet}")), "m.scxnet");
}
