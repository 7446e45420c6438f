#pragma once
// LibTorch side of learning/sc_network.h, shared by sc_network.cpp and training.cpp only.
#include <torch/torch.h>

#include "sc_network_forward.h"
#include "scx/learning/sc_network.h"

namespace scx::learning {

// The network's input for a batch, as tensors.
struct InputBatch {
  torch::Tensor depth;        // (B, 1, H, W) float
  torch::Tensor pixel_voxel;  // (B, H * W) int64, voxelCount() = spare
  torch::Tensor volume;       // (B, 2, Z, Y, X) float (empty when the config has no view channels)
};

// A bottleneck residual block (PALNet's): 1x1 down to half the channels, dilated 3x3x3, 1x1 up.
class BottleneckBlockImpl : public torch::nn::Module {
 public:
  BottleneckBlockImpl(int channels, int dilation);
  torch::Tensor forward(const torch::Tensor& x);
  ForwardWeights::Block forwardWeights() const;

 private:
  torch::nn::Conv3d reduce_{nullptr}, conv_{nullptr}, expand_{nullptr};
};
TORCH_MODULE(BottleneckBlock);

class ScNetModuleImpl : public torch::nn::Module {
 public:
  ScNetModuleImpl(const NetworkConfig& config, const core::ScVolumeOptions& volume);
  // Logits (B, 12, Z, Y, X).
  torch::Tensor forward(const InputBatch& input);
  // The parameters in the layout of the inference forward pass (sc_network_forward.h).
  ForwardWeights forwardWeights() const;

 private:
  NetworkConfig config_;
  Eigen::Vector3i dims_;
  torch::nn::Conv2d depth_in_{nullptr}, depth_a_{nullptr}, depth_b_{nullptr};
  torch::nn::Conv3d reduce_{nullptr}, fuse_{nullptr};
  torch::nn::ConvTranspose3d up_{nullptr};
  torch::nn::Linear skip_{nullptr};  // a 1x1x1 convolution of the full-resolution input, as a matmul
  std::vector<BottleneckBlock> blocks_;
};
TORCH_MODULE(ScNetModule);

struct ScNetwork::Impl {
  NetworkConfig config;
  InputConventions conventions;
  std::array<double, core::kNumClasses> class_confidence{};
  bool calibrated = false;
  double empty_logit_bias = 0.0;
  std::string training_note;
  ScNetModule module{nullptr};
  ScNetworkForward forward;  // the inference forward pass and its scratch
};

// Stacks the inputs of several frames (their intrinsics must equal the conventions').
InputBatch makeInputBatch(const std::vector<const NetworkInput*>& inputs, const ScNetwork::Impl& net);
// The network input of one frame under the model's conventions (throws scx::Error on mismatch).
NetworkInput networkInputFor(const core::DepthFrame& frame, const ScNetwork::Impl& net);

}  // namespace scx::learning
