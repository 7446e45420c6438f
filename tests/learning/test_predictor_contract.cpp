// The contract every registered predictor kind must pass, written once and run over the registry:
// a new kind (its files and one line of kPredictors in learning/src/predictor_registry.cpp) is
// covered without editing this file, as long as its default options and the inputs below (the
// world's ground truth, a recording of the frame, the shipped network) are what it needs.
//   - a completion is placed for the frame: its time and pose, the volume's dimensions, voxel size
//     and origin (core::ScVolumeOptions::origin), a validity mask and 12 class probabilities per voxel
//   - where valid, the class probabilities are probabilities: in [0, 1], summing to 1
//   - the same frame gives the same completion (from a new predictor of the same options)
#include <cmath>

#include <gtest/gtest.h>

#include "scx/learning/predictor_registry.h"
#include "scx/learning/recording.h"
#include "test_util.h"

using scx::core::ScPrediction;
using scx::learning::PredictorOptions;

namespace {

// A camera 1.2 m above the floor looking along +x at a wall 3 m ahead.
scx::core::DepthFrame wallFrame() {
  scx::core::DepthFrame frame;
  frame.time = 4.0;
  Eigen::Matrix3d r;
  r.col(0) = Eigen::Vector3d(0, -1, 0);  // the optical frame's x, y, z in the world
  r.col(1) = Eigen::Vector3d(0, 0, -1);
  r.col(2) = Eigen::Vector3d(1, 0, 0);
  frame.T_W_C.linear() = r;
  frame.T_W_C.translation() = Eigen::Vector3d(2.0, 2.0, 1.2);
  frame.depth.assign(static_cast<size_t>(frame.intrinsics.width * frame.intrinsics.height), 3.0f);
  frame.labels.assign(frame.depth.size(), 3);
  return frame;
}

// The ground truth around it: a floor and the wall.
scx::core::GroundTruthGrid wallTruth() {
  scx::core::GroundTruthGrid gt(0.08, scx::core::VoxelIndex(-10, -20, -5), Eigen::Vector3i(120, 100, 50));
  for (size_t i = 0; i < gt.size(); ++i) {
    const scx::core::VoxelIndex v = gt.voxelAt(i);
    if (v.z() == -1) gt.setLabel(v, 2);
    if (v.x() == 62) gt.setLabel(v, 3);
  }
  return gt;
}

class PredictorContract : public testing::TestWithParam<std::string> {
 protected:
  static void SetUpTestSuite() {
    // What the replay kind replays: the oracle's completion of the frame.
    PredictorOptions oracle;
    oracle.kind = "oracle";
    scx::learning::RecordingHeader header;
    header.predictor = "oracle";
    scx::learning::Recording recording(header);
    recording.addPrediction(scx::learning::makePredictor(oracle, {&truth()})->predict(wallFrame()));
    recording.save(recordingPath());
  }
  static const scx::core::GroundTruthGrid& truth() {
    static const scx::core::GroundTruthGrid gt = wallTruth();
    return gt;
  }
  static std::string recordingPath() { return scx::test::tempPath("predictor_contract.screc"); }

  PredictorOptions options() const {
    PredictorOptions o;
    o.kind = GetParam();
    o.replay.file = recordingPath();
    return o;
  }
  ScPrediction predict() const { return scx::learning::makePredictor(options(), {&truth()})->predict(wallFrame()); }
};

}  // namespace

TEST_P(PredictorContract, PlacesProbabilitiesForTheFrameAndRepeatsThem) {
  const scx::core::DepthFrame frame = wallFrame();
  const scx::core::ScVolumeOptions& volume = options().volume;
  const ScPrediction p = predict();
  EXPECT_EQ(p.time, frame.time) << GetParam();
  EXPECT_TRUE(p.T_W_C.isApprox(frame.T_W_C)) << GetParam();
  EXPECT_EQ(p.dims, volume.dims) << GetParam();
  EXPECT_EQ(p.voxel_size, volume.voxel_size) << GetParam();
  EXPECT_EQ(p.origin, volume.origin(frame)) << GetParam();
  ASSERT_EQ(p.valid.size(), p.voxelCount()) << GetParam();
  ASSERT_EQ(p.probs.size(), p.voxelCount() * scx::core::kNumClasses) << GetParam();
  size_t valid = 0;
  for (size_t i = 0; i < p.voxelCount(); ++i) {
    if (!p.valid[i]) continue;
    ++valid;
    double sum = 0.0;
    for (int c = 0; c < scx::core::kNumClasses; ++c) {
      const float q = p.classProbs(i)[c];
      ASSERT_TRUE(q >= 0.0f && q <= 1.0f) << GetParam() << " voxel " << i << " class " << c << ": " << q;
      sum += q;
    }
    ASSERT_NEAR(sum, 1.0, 1e-4) << GetParam() << " voxel " << i;
  }
  EXPECT_GT(valid, 0u) << GetParam();
  const ScPrediction again = predict();
  EXPECT_EQ(again.probs, p.probs) << GetParam();
  EXPECT_EQ(again.valid, p.valid) << GetParam();
}

INSTANTIATE_TEST_SUITE_P(Registry, PredictorContract, testing::ValuesIn(scx::learning::predictorKinds()),
                         [](const testing::TestParamInfo<std::string>& info) { return info.param; });
