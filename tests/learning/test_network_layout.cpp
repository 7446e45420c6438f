// The network's output layout (class planes, learning/network_input.h) carries the ground truth to
// exactly the oracle's prediction for the same frame.
#include <gtest/gtest.h>

#include "scx/core/pose.h"
#include "scx/learning/dataset.h"
#include "scx/learning/oracle_predictor.h"
#include "scx/sim/depth_camera.h"
#include "scx/sim/ground_truth.h"
#include "scx/sim/world_generator.h"

namespace {

TEST(NetworkLayout, GroundTruthThroughTheOutputLayoutIsTheOracle) {
  const scx::sim::World world = scx::sim::generateWorld({});
  const scx::core::ScVolumeOptions volume;
  const scx::core::GroundTruthGrid gt = scx::sim::buildGroundTruth(world, volume.voxel_size);
  const scx::sim::RayScene scene(world);
  const scx::sim::DepthCamera camera(scene, {});
  scx::learning::OraclePredictor oracle(gt, volume);
  // From the start, and from a corner whose volume leaves the world (255 targets, invalid voxels).
  for (const auto& T_W_C : {scx::core::cameraPose(world.start, 0.3, 0.1),
                            scx::core::cameraPose(world.bounds().min() + Eigen::Vector3d(0.5, 0.5, 1.2), -2.4)}) {
    const scx::core::DepthFrame frame = camera.render(T_W_C, 1.5);
    const std::vector<uint8_t> target = scx::learning::volumeTarget(gt, volume, T_W_C);
    const size_t n = volume.voxelCount();
    std::vector<float> planes(n * scx::core::kNumClasses, 0.0f);
    std::vector<uint8_t> valid(n, 0);
    size_t ignored = 0;
    for (size_t i = 0; i < n; ++i) {
      if (target[i] == scx::core::kIgnoreLabel) {
        ++ignored;
        continue;
      }
      planes[target[i] * n + i] = 1.0f;
      valid[i] = 1;
    }
    const scx::core::ScPrediction p = scx::learning::predictionFromClassPlanes(planes, volume, frame, valid);
    const scx::core::ScPrediction o = oracle.predict(frame);
    EXPECT_EQ(p.origin, o.origin);
    EXPECT_EQ(p.dims, o.dims);
    EXPECT_EQ(p.time, o.time);
    EXPECT_EQ(p.valid, o.valid);
    EXPECT_EQ(p.probs, o.probs);
    EXPECT_LT(ignored, n);
  }
}

}  // namespace
