#pragma once
// The scene-completion network's forward pass for inference, outside LibTorch (internal to learning/):
// the same layers as ScNetModule (sc_network_module.h) on channels-last float grids with zero halos
// (padding costs no bounds checks), convolutions that keep a few output voxels' channels in
// registers, and the softmax fused into the last layer. LibTorch's CPU convolutions (im2col + ATLAS
// GEMM) of these tiny channel counts (4-16) run far below the core's arithmetic rate: BM_ScInference/1
// 134 ms CPU with LibTorch, 30 ms with this, in one run on the loaded shared machine.
// tests/learning/test_network_forward.cpp checks it against LibTorch's forward.
#include <vector>

#include <Eigen/Core>

#include "scx/learning/network_input.h"

namespace scx::learning {

// One convolution's parameters in the layout the kernels read: for a convolution, weight
// [kz][ky][kx][in][out] (2D ones have kz = 1); for the transposed one, [in][kz][ky][kx][out].
struct ForwardConv {
  int in = 0, out = 0;
  Eigen::Vector3i kernel{1, 1, 1};  // x, y, z
  int stride = 1, dilation = 1;
  std::vector<float> weight, bias;
};

// Every parameter of ScNetModule, converted once per forward pass (11,652 floats for the default
// network: microseconds).
struct ForwardWeights {
  int depth_channels = 0, trunk_channels = 0;
  bool view_channels = false;
  ForwardConv depth_in, depth_a, depth_b;  // 2D branch, 3 x 3
  ForwardConv reduce;                      // 3 x 3 x 3, stride 2
  struct Block {
    ForwardConv reduce, conv, expand;
  };
  std::vector<Block> blocks;
  ForwardConv fuse;         // 1 x 1 x 1 over the concatenated stages
  ForwardConv up;           // transposed 2 x 2 x 2, stride 2, to the class logits
  std::vector<float> skip;  // [in][class]: the 1 x 1 x 1 skip of the input planes
};

class ScNetworkForward {
 public:
  enum class Output { Logits, Probabilities };

  // Class planes (kNumClasses x voxels, ScPrediction order) of one frame's input: the raw logits, or
  // the softmax after adding `empty_logit_bias` to the empty class's logit. `width` x `height` is the
  // depth image's size, `dims` the volume's. Scratch is kept between calls.
  void run(const ForwardWeights& w, const NetworkInput& input, int width, int height, const Eigen::Vector3i& dims,
           Output output, float empty_logit_bias, std::vector<float>& planes);

  // A channels-last grid with a zero halo around its interior.
  struct Grid {
    Eigen::Vector3i dims = Eigen::Vector3i::Zero(), halo = Eigen::Vector3i::Zero();
    int channels = 0;
    std::vector<float> data;

    void shape(const Eigen::Vector3i& d, const Eigen::Vector3i& h, int c);
    // Floats between neighbours along x, y, z.
    Eigen::Vector3i strides() const {
      const Eigen::Vector3i total = dims + 2 * halo;
      return {channels, channels * total.x(), channels * total.x() * total.y()};
    }
    ptrdiff_t offset(int x, int y, int z) const {
      const Eigen::Vector3i s = strides();
      return static_cast<ptrdiff_t>(x + halo.x()) * s.x() + static_cast<ptrdiff_t>(y + halo.y()) * s.y() +
             static_cast<ptrdiff_t>(z + halo.z()) * s.z();
    }
    float* at(int x, int y, int z) { return data.data() + offset(x, y, z); }
    const float* at(int x, int y, int z) const { return data.data() + offset(x, y, z); }
  };

 private:
  // The 2D branch, the input volume, the trunk's stages side by side (the fuse layer reads them as
  // one concatenation), a block's two half-width grids, the fused features.
  Grid depth_, image_a_, image_b_, image_, volume_, stages_, half_in_, half_out_, fused_;
  std::vector<float> counts_;
};

}  // namespace scx::learning
