#include <malloc.h>

#include <cmath>
#include <sstream>

#include "model_file.h"
#include "sc_network_module.h"
#include "scx/core/config.h"
#include "scx/core/error.h"
#include "scx/maps/fusion_strategy.h"

namespace scx::learning {
namespace {

torch::nn::Conv3dOptions conv3(int in, int out, int kernel, int dilation = 1, int stride = 1) {
  return torch::nn::Conv3dOptions(in, out, kernel).stride(stride).padding(dilation * (kernel / 2)).dilation(dilation);
}
torch::nn::Conv2dOptions conv2(int in, int out, int kernel) {
  return torch::nn::Conv2dOptions(in, out, kernel).padding(kernel / 2);
}

// A convolution's parameters as ForwardConv lays them out: [kz][ky][kx][in][out] (2D: [ky][kx][in][out]).
template <class Conv>
ForwardConv forwardConv(const Conv& conv) {
  const auto& o = conv->options;
  const torch::Tensor w = conv->weight.detach();
  ForwardConv f;
  f.out = static_cast<int>(w.size(0));
  f.in = static_cast<int>(w.size(1));
  const int dims = static_cast<int>(w.dim()) - 2;
  for (int i = 0; i < dims; ++i) f.kernel[i] = static_cast<int>(w.size(w.dim() - 1 - i));  // torch: (z,) y, x
  f.stride = static_cast<int>(o.stride()->front());
  f.dilation = static_cast<int>(o.dilation()->front());
  const torch::Tensor laid = (dims == 3 ? w.permute({2, 3, 4, 1, 0}) : w.permute({2, 3, 1, 0})).contiguous();
  f.weight.assign(laid.data_ptr<float>(), laid.data_ptr<float>() + laid.numel());
  const torch::Tensor b = conv->bias.detach().contiguous();
  f.bias.assign(b.data_ptr<float>(), b.data_ptr<float>() + b.numel());
  return f;
}

bool sameIntrinsics(const core::CameraIntrinsics& a, const core::CameraIntrinsics& b) {
  return a.width == b.width && a.height == b.height && std::abs(a.fx - b.fx) < 1e-9 && std::abs(a.fy - b.fy) < 1e-9 &&
         std::abs(a.cx - b.cx) < 1e-9 && std::abs(a.cy - b.cy) < 1e-9 && std::abs(a.max_range - b.max_range) < 1e-9;
}

std::string describe(const core::CameraIntrinsics& k) {
  std::ostringstream s;
  s << k.width << "x" << k.height << " fx " << k.fx << " fy " << k.fy << " range " << k.max_range;
  return s.str();
}

}  // namespace

BottleneckBlockImpl::BottleneckBlockImpl(int channels, int dilation) {
  const int half = channels / 2;
  reduce_ = register_module("reduce", torch::nn::Conv3d(conv3(channels, half, 1)));
  conv_ = register_module("conv", torch::nn::Conv3d(conv3(half, half, 3, dilation)));
  expand_ = register_module("expand", torch::nn::Conv3d(conv3(half, channels, 1)));
}

torch::Tensor BottleneckBlockImpl::forward(const torch::Tensor& x) {
  torch::Tensor y = torch::relu(reduce_->forward(x));
  y = torch::relu(conv_->forward(y));
  return torch::relu(x + expand_->forward(y));
}

ForwardWeights::Block BottleneckBlockImpl::forwardWeights() const {
  return {forwardConv(reduce_), forwardConv(conv_), forwardConv(expand_)};
}

ScNetModuleImpl::ScNetModuleImpl(const NetworkConfig& config, const core::ScVolumeOptions& volume)
    : config_(config), dims_(volume.dims) {
  const int c2 = config.depth_channels, c = config.trunk_channels;
  const int in3 = c2 + (config.view_channels ? NetworkInput::kVolumeChannels : 0);
  depth_in_ = register_module("depth_in", torch::nn::Conv2d(conv2(1, c2, 3)));
  depth_a_ = register_module("depth_a", torch::nn::Conv2d(conv2(c2, c2, 3)));
  depth_b_ = register_module("depth_b", torch::nn::Conv2d(conv2(c2, c2, 3)));
  reduce_ = register_module("reduce", torch::nn::Conv3d(conv3(in3, c, 3, 1, 2)));
  for (size_t b = 0; b < config.dilations.size(); ++b)
    blocks_.push_back(register_module("block" + std::to_string(b), BottleneckBlock(c, config.dilations[b])));
  fuse_ = register_module("fuse", torch::nn::Conv3d(conv3(c * static_cast<int>(1 + blocks_.size()), c, 1)));
  up_ = register_module(
      "up", torch::nn::ConvTranspose3d(torch::nn::ConvTranspose3dOptions(c, core::kNumClasses, 2).stride(2)));
  skip_ = register_module("skip", torch::nn::Linear(torch::nn::LinearOptions(in3, core::kNumClasses).bias(false)));
}

torch::Tensor ScNetModuleImpl::forward(const InputBatch& input) {
  const int64_t batch = input.depth.size(0);
  const int64_t voxels = static_cast<int64_t>(dims_.x()) * dims_.y() * dims_.z();
  torch::Tensor f = torch::relu(depth_in_->forward(input.depth));
  f = torch::relu(f + depth_b_->forward(torch::relu(depth_a_->forward(f))));

  // Scatter (mean) the pixel features into the volume plus one spare voxel, then drop the spare.
  const int64_t c2 = f.size(1);
  const torch::Tensor index = input.pixel_voxel.unsqueeze(1);  // (B, 1, HW)
  torch::Tensor sums = torch::zeros({batch, c2, voxels + 1}, f.options())
                           .scatter_add(2, index.expand({batch, c2, index.size(2)}), f.flatten(2));
  torch::Tensor counts = torch::zeros({batch, 1, voxels + 1}, f.options())
                             .scatter_add(2, index, torch::ones({batch, 1, index.size(2)}, f.options()));
  torch::Tensor volume =
      (sums / counts.clamp_min(1.0)).narrow(2, 0, voxels).view({batch, c2, dims_.z(), dims_.y(), dims_.x()});
  if (config_.view_channels) volume = torch::cat({volume, input.volume}, 1);

  torch::Tensor x = torch::relu(reduce_->forward(volume));
  std::vector<torch::Tensor> stages{x};
  for (auto& block : blocks_) stages.push_back(x = block->forward(x));
  x = torch::relu(fuse_->forward(torch::cat(stages, 1)));
  // Odd output dims: the transposed convolution overshoots by one; crop to the volume.
  x = up_->forward(x).narrow(2, 0, dims_.z()).narrow(3, 0, dims_.y()).narrow(4, 0, dims_.x());
  // (12 x in) @ (B, in, V): the skip as one matrix product, several times faster than a 1x1x1 Conv3d here.
  const torch::Tensor skip = torch::matmul(skip_->weight, volume.flatten(2)).view_as(x);
  return x + skip;
}

ForwardWeights ScNetModuleImpl::forwardWeights() const {
  ForwardWeights w;
  w.depth_channels = config_.depth_channels;
  w.trunk_channels = config_.trunk_channels;
  w.view_channels = config_.view_channels;
  w.depth_in = forwardConv(depth_in_);
  w.depth_a = forwardConv(depth_a_);
  w.depth_b = forwardConv(depth_b_);
  w.reduce = forwardConv(reduce_);
  for (const auto& block : blocks_) w.blocks.push_back(block->forwardWeights());
  w.fuse = forwardConv(fuse_);
  // The transposed convolution's weight is (in, out, kz, ky, kx): [in][kz][ky][kx][out].
  const torch::Tensor up = up_->weight.detach().permute({0, 2, 3, 4, 1}).contiguous();
  w.up.in = static_cast<int>(up_->weight.size(0));
  w.up.out = static_cast<int>(up_->weight.size(1));
  w.up.kernel = Eigen::Vector3i::Constant(2);
  w.up.stride = 2;
  w.up.weight.assign(up.data_ptr<float>(), up.data_ptr<float>() + up.numel());
  const torch::Tensor up_bias = up_->bias.detach().contiguous();
  w.up.bias.assign(up_bias.data_ptr<float>(), up_bias.data_ptr<float>() + up_bias.numel());
  const torch::Tensor skip = skip_->weight.detach().t().contiguous();
  w.skip.assign(skip.data_ptr<float>(), skip.data_ptr<float>() + skip.numel());
  return w;
}

NetworkInput networkInputFor(const core::DepthFrame& frame, const ScNetwork::Impl& net) {
  if (!sameIntrinsics(frame.intrinsics, net.conventions.intrinsics))
    throw Error("network: the frame's camera (" + describe(frame.intrinsics) + ") differs from the model's (" +
                describe(net.conventions.intrinsics) + ")");
  if (frame.depth.size() != static_cast<size_t>(frame.intrinsics.width) * frame.intrinsics.height)
    throw Error("network: the frame's depth image does not match its intrinsics");
  return makeNetworkInput(frame, net.conventions.volume, net.conventions.depth_scale);
}

InputBatch makeInputBatch(const std::vector<const NetworkInput*>& inputs, const ScNetwork::Impl& net) {
  const auto& k = net.conventions.intrinsics;
  const auto& dims = net.conventions.volume.dims;
  const int64_t b = static_cast<int64_t>(inputs.size()), pixels = static_cast<int64_t>(k.width) * k.height;
  const int64_t voxels = static_cast<int64_t>(net.conventions.volume.voxelCount());
  InputBatch batch;
  batch.depth = torch::empty({b, 1, k.height, k.width});
  batch.pixel_voxel = torch::empty({b, pixels}, torch::kInt64);
  if (net.config.view_channels)
    batch.volume = torch::empty({b, NetworkInput::kVolumeChannels, dims.z(), dims.y(), dims.x()});
  for (int64_t i = 0; i < b; ++i) {
    const NetworkInput& in = *inputs[i];
    std::memcpy(batch.depth[i].data_ptr<float>(), in.depth.data(), sizeof(float) * pixels);
    std::memcpy(batch.pixel_voxel[i].data_ptr<int64_t>(), in.pixel_voxel.data(), sizeof(int64_t) * pixels);
    if (net.config.view_channels)
      std::memcpy(batch.volume[i].data_ptr<float>(), in.channels.data(),
                  sizeof(float) * NetworkInput::kVolumeChannels * voxels);
  }
  return batch;
}

ScNetwork::ScNetwork(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

ScNetwork::ScNetwork(const NetworkConfig& config, const InputConventions& conventions)
    : impl_(std::make_unique<Impl>()) {
  config.validate("network");
  conventions.intrinsics.validate("network.intrinsics");
  conventions.volume.validate("network.volume");
  core::require(conventions.depth_scale > 0, "network.depth_scale", "must be positive");
  impl_->config = config;
  impl_->conventions = conventions;
  impl_->class_confidence = maps::FusionOptions{}.class_confidence;
  torch::manual_seed(config.seed);
  impl_->module = ScNetModule(config, conventions.volume);
}

ScNetwork::~ScNetwork() = default;
ScNetwork::ScNetwork(ScNetwork&&) noexcept = default;
ScNetwork& ScNetwork::operator=(ScNetwork&&) noexcept = default;

const NetworkConfig& ScNetwork::config() const { return impl_->config; }
const InputConventions& ScNetwork::conventions() const { return impl_->conventions; }
const std::array<double, core::kNumClasses>& ScNetwork::classConfidence() const { return impl_->class_confidence; }
bool ScNetwork::calibrated() const { return impl_->calibrated; }
void ScNetwork::setClassConfidence(const std::array<double, core::kNumClasses>& confidence) {
  impl_->class_confidence = confidence;
  impl_->calibrated = true;
}
double ScNetwork::emptyLogitBias() const { return impl_->empty_logit_bias; }
void ScNetwork::setEmptyLogitBias(double bias) {
  core::require(std::isfinite(bias), "network.empty_logit_bias", "must be finite");
  impl_->empty_logit_bias = bias;
}
const std::string& ScNetwork::trainingNote() const { return impl_->training_note; }
void ScNetwork::setTrainingNote(const std::string& note) { impl_->training_note = note; }

size_t ScNetwork::parameterCount() const {
  size_t n = 0;
  for (const auto& p : impl_->module->parameters()) n += static_cast<size_t>(p.numel());
  return n;
}

void ScNetwork::save(const std::string& path) const {
  ModelFile m;
  m.config = impl_->config;
  m.conventions = impl_->conventions;
  m.calibrated = impl_->calibrated;
  m.class_confidence = impl_->class_confidence;
  m.empty_logit_bias = impl_->empty_logit_bias;
  m.training_note = impl_->training_note;
  std::ostringstream archive;
  torch::serialize::OutputArchive torch_archive;
  impl_->module->save(torch_archive);
  torch_archive.save_to(archive);
  const std::string bytes = archive.str();
  m.parameters.assign(bytes.begin(), bytes.end());
  writeModelFile(m, path);
}

ScNetwork ScNetwork::load(const std::string& path) {
  const ModelFile m = readModelFile(path);
  try {
    ScNetwork net(m.config, m.conventions);
    net.impl_->calibrated = m.calibrated;
    net.impl_->class_confidence = m.class_confidence;
    net.impl_->training_note = m.training_note;
    net.impl_->empty_logit_bias = m.empty_logit_bias;
    // Loading replaces each parameter, shape included: the declared architecture must fit them.
    std::vector<std::pair<std::string, std::vector<int64_t>>> declared;
    for (const auto& p : net.impl_->module->named_parameters()) declared.emplace_back(p.key(), p.value().sizes().vec());
    torch::serialize::InputArchive torch_archive;
    torch_archive.load_from(reinterpret_cast<const char*>(m.parameters.data()), m.parameters.size());
    net.impl_->module->load(torch_archive);
    const auto loaded = net.impl_->module->named_parameters();
    for (const auto& [name, sizes] : declared)
      if (loaded[name].sizes().vec() != sizes)
        throw Error("parameter '" + name + "' has shape " + c10::str(loaded[name].sizes()) +
                    ", the architecture the file declares needs " + c10::str(c10::IntArrayRef(sizes)));
    return net;
  } catch (const scx::Error& e) {
    throw Error(path + ": incompatible model: " + e.what());
  } catch (const c10::Error& e) {
    throw Error(path + ": incompatible model: its parameters do not fit the architecture it declares (" +
                std::string(e.what_without_backtrace()).substr(0, 160) + ")");
  }
}

std::vector<float> ScNetwork::runForward(const core::DepthFrame& frame, bool probabilities) {
  const NetworkInput input = networkInputFor(frame, *impl_);
  const auto& k = impl_->conventions.intrinsics;
  std::vector<float> planes;
  torch::NoGradGuard no_grad;
  impl_->forward.run(impl_->module->forwardWeights(), input, k.width, k.height, impl_->conventions.volume.dims,
                     probabilities ? ScNetworkForward::Output::Probabilities : ScNetworkForward::Output::Logits,
                     static_cast<float>(impl_->empty_logit_bias), planes);
  return planes;
}

std::vector<float> ScNetwork::classPlanes(const core::DepthFrame& frame) { return runForward(frame, true); }

std::vector<float> ScNetwork::logits(const core::DepthFrame& frame) { return runForward(frame, false); }

std::vector<float> ScNetwork::torchLogits(const core::DepthFrame& frame) {
  const NetworkInput input = networkInputFor(frame, *impl_);
  torch::InferenceMode guard;
  impl_->module->eval();
  const torch::Tensor logits = impl_->module->forward(makeInputBatch({&input}, *impl_)).contiguous();
  const float* p = logits.data_ptr<float>();
  return std::vector<float>(p, p + logits.numel());
}

core::ScPrediction ScNetwork::predict(const core::DepthFrame& frame) {
  return predictionFromClassPlanes(classPlanes(frame), impl_->conventions.volume, frame, {});
}

void setTorchThreads(int threads) {
  core::require(threads >= 1, "threads", "must be at least 1");
  torch::set_num_threads(threads);
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, 512 << 20);
  mallopt(M_TOP_PAD, 64 << 20);
}

}  // namespace scx::learning
