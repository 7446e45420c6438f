#pragma once
// The scene-completion network (Sec. IV-A): a lightweight PALNet. Its LibTorch module lives in
// learning/src; this header is torch-free.
//
//   depth (1 x H x W, metres / depth_scale)
//     -> 2D depth branch: conv 3x3 (1 -> c2), one 2D residual block (c2)            [H x W]
//     -> scattered into the volume through the pixel-to-voxel map (mean of the pixels of a voxel;
//        pixels without a voxel go to a spare index that is dropped)                 [36 x 60 x 60]
//     ++ the two view channels of learning/network_input.h (flipped TSDF, visibility; optional)
//     -> reduction: conv 3x3x3 stride 2 (-> C)                                      [18 x 30 x 30]
//     -> trunk: bottleneck residual blocks (C -> C/2 -> C) with dilations `dilations`
//     -> the stages (reduction and every block) concatenated, conv 1x1 (-> C)
//     -> up: transposed conv 2x2x2 stride 2 (C -> 12 class logits)                   [36 x 60 x 60]
//     +  skip: a 1x1x1 convolution (no bias) of the full-resolution input volume to 12 logits
// Tensors are (batch, channel, z, y, x): flattening z, y, x is the ScPrediction linear order.
//
// Model file (core/binary_io.h framing, magic "SCXSCNET", version 1): the NetworkConfig, the input
// conventions (camera intrinsics, volume, depth scale), the class confidences p(c) with a flag saying
// whether they were calibrated, the empty-logit bias, a free-form training note, then the module's parameters
// (torch::save archive as a byte vector). Truncated, corrupted, foreign or incompatible files are
// refused with an scx::Error naming the file and the problem.
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "scx/core/camera.h"
#include "scx/core/depth_frame.h"
#include "scx/core/options.h"
#include "scx/core/sc_prediction.h"
#include "scx/core/semantic_class.h"
#include "scx/learning/network_input.h"

namespace scx::learning {

struct NetworkConfig : core::Options<NetworkConfig> {
  int depth_channels = 4;   // c2
  int trunk_channels = 16;  // C
  std::vector<int> dilations{1, 2, 2};
  bool view_channels = true;
  uint64_t seed = 0;

  template <class V>
  void fields(V& v) {
    using core::Range;
    v.number("depth_channels", depth_channels, Range::closed(1, 256), "", "channels of the depth branch (c2)");
    v.number("trunk_channels", trunk_channels, Range::closed(2, 256), "", "channels of the trunk (C, even)");
    v.value("dilations", dilations, "", "one residual block per dilation, 1..16 blocks of 1..8");
    v.flag("view_channels", view_channels, "feed the flipped TSDF and visibility planes");
    v.number("seed", seed, Range::nonNegative(), "", "initial weights");
  }
  void check(const std::string& path) const;
  bool operator==(const NetworkConfig& o) const;
};

// What the network was trained on; inputs must match.
struct InputConventions {
  core::CameraIntrinsics intrinsics;
  core::ScVolumeOptions volume;
  double depth_scale = 5.0;  // [m] the depth input is depth / depth_scale
};

// Class-weighted cross-entropy: weight 0.05 for empty, 1 for the others; label 255 ignored;
// voxels observed free weigh 0; every other voxel carries PALNet's position-aware weight.
constexpr float kEmptyClassWeight = 0.05f;

class ScNetwork {
 public:
  ScNetwork(const NetworkConfig& config, const InputConventions& conventions);
  ~ScNetwork();
  ScNetwork(ScNetwork&&) noexcept;
  ScNetwork& operator=(ScNetwork&&) noexcept;

  // Throws scx::Error naming the file: missing, truncated or corrupted, foreign, or incompatible.
  static ScNetwork load(const std::string& path);
  void save(const std::string& path) const;

  const NetworkConfig& config() const;
  const InputConventions& conventions() const;
  size_t parameterCount() const;

  // p(c) of eq:fusion_occupancy per class; uncalibrated models carry maps::FusionOptions' defaults.
  const std::array<double, core::kNumClasses>& classConfidence() const;
  bool calibrated() const;
  void setClassConfidence(const std::array<double, core::kNumClasses>& confidence);
  // Added to the empty class's logit before the softmax: the decision threshold between empty and
  // occupied, chosen by `scx calibrate` (0 = as trained; the class weights of the loss shift the
  // network's raw decision towards occupied).
  double emptyLogitBias() const;
  void setEmptyLogitBias(double bias);
  const std::string& trainingNote() const;
  void setTrainingNote(const std::string& note);

  // Class probabilities, plane after plane (kNumClasses x voxelCount()), for one frame whose
  // intrinsics must equal the conventions' (throws scx::Error otherwise), from the inference forward
  // pass outside LibTorch (one thread).
  std::vector<float> classPlanes(const core::DepthFrame& frame);
  // The raw logits (before the empty-logit bias), in the same layout: from the inference forward
  // pass, and from LibTorch's forward (the graph training runs), which the first is checked against.
  std::vector<float> logits(const core::DepthFrame& frame);
  std::vector<float> torchLogits(const core::DepthFrame& frame);
  // The same as an ScPrediction (every voxel valid).
  core::ScPrediction predict(const core::DepthFrame& frame);

  struct Impl;
  Impl& impl() { return *impl_; }

 private:
  explicit ScNetwork(std::unique_ptr<Impl> impl);
  std::vector<float> runForward(const core::DepthFrame& frame, bool probabilities);
  std::unique_ptr<Impl> impl_;
};

// Sets LibTorch's intra-op thread count (it defaults to one on this VM) and keeps freed blocks of up
// to 32 MB in the process heap instead of returning them to the kernel: otherwise every frame's
// volume-sized tensors are mapped afresh and page-fault in, which costs more than the network itself
// on this machine (process-wide malloc settings; harmless to the rest of scx).
void setTorchThreads(int threads);

}  // namespace scx::learning
