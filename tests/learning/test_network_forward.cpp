// The inference forward pass (outside LibTorch) against LibTorch's forward of the same model: the
// shipped model on test-split views (max |logit difference| <= 1e-4, the same argmax on at least
// 99.9 % of the voxels), and a small untrained network of other channel counts and odd volume sizes
// (the kernels' generic paths and remainders). classPlanes is the softmax of the logits plus the bias.
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "scx/learning/dataset.h"
#include "scx/learning/sc_network.h"

namespace {

using scx::learning::ScNetwork;

struct Agreement {
  double max_diff = 0.0;
  size_t voxels = 0, same_argmax = 0;
};

Agreement compare(ScNetwork& net, const scx::core::DepthFrame& frame) {
  const std::vector<float> direct = net.logits(frame), torch = net.torchLogits(frame);
  EXPECT_EQ(direct.size(), torch.size());
  Agreement a;
  a.voxels = net.conventions().volume.voxelCount();
  for (size_t i = 0; i < direct.size(); ++i) a.max_diff = std::max(a.max_diff, std::abs(double(direct[i]) - torch[i]));
  for (size_t v = 0; v < a.voxels; ++v) {
    int best_d = 0, best_t = 0;
    for (int k = 1; k < scx::core::kNumClasses; ++k) {
      if (direct[k * a.voxels + v] > direct[best_d * a.voxels + v]) best_d = k;
      if (torch[k * a.voxels + v] > torch[best_t * a.voxels + v]) best_t = k;
    }
    a.same_argmax += best_d == best_t;
  }
  return a;
}

TEST(NetworkForward, ShippedModelMatchesLibTorchOnTestViews) {
  ScNetwork net = ScNetwork::load(std::string(SCX_SOURCE_DIR) + "/learning/models/scx_sc_net.scxnet");
  scx::learning::DatasetOptions options;
  options.views = 4;
  options.camera.width = net.conventions().intrinsics.width;
  options.camera.height = net.conventions().intrinsics.height;
  options.volume = net.conventions().volume;
  size_t voxels = 0, same = 0;
  double max_diff = 0.0;
  for (const auto& sample : scx::learning::synthesizeWorld(options, 3000)) {  // the test split's first world
    const Agreement a = compare(net, sample.frame);
    max_diff = std::max(max_diff, a.max_diff);
    voxels += a.voxels;
    same += a.same_argmax;
  }
  EXPECT_LE(max_diff, 1e-4);
  EXPECT_GE(static_cast<double>(same), 0.999 * static_cast<double>(voxels));
}

TEST(NetworkForward, OtherShapesMatchLibTorch) {
  scx::learning::DatasetOptions options;
  options.views = 2;
  options.camera.width = 34;
  options.camera.height = 26;
  options.volume.dims = {21, 19, 13};  // odd: the transposed convolution is cropped
  options.volume.ahead = 0.8;
  scx::learning::NetworkConfig config;
  config.depth_channels = 3;
  config.trunk_channels = 6;  // no specialised kernel
  config.dilations = {1, 3};
  config.seed = 11;
  ScNetwork net(config, {options.camera.intrinsics(), options.volume, 5.0});
  net.setEmptyLogitBias(1.5);
  for (const auto& sample : scx::learning::synthesizeWorld(options, 1001)) {
    const Agreement a = compare(net, sample.frame);
    EXPECT_LE(a.max_diff, 1e-5);
    EXPECT_EQ(a.same_argmax, a.voxels);
    // The probabilities are the softmax of the logits with the empty class's bias.
    const std::vector<float> logits = net.logits(sample.frame), probs = net.classPlanes(sample.frame);
    const size_t n = a.voxels;
    for (size_t v = 0; v < n; v += 7) {
      double z = 0.0;
      for (int k = 0; k < scx::core::kNumClasses; ++k) z += std::exp(logits[k * n + v] + (k == 0 ? 1.5 : 0.0));
      for (int k = 0; k < scx::core::kNumClasses; ++k)
        ASSERT_NEAR(probs[k * n + v], std::exp(logits[k * n + v] + (k == 0 ? 1.5 : 0.0)) / z, 1e-6);
    }
  }
}

}  // namespace
