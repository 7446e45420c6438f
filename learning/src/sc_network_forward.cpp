#include "sc_network_forward.h"

#include <algorithm>
#include <cstdint>
#include <cstring>

#include "scx/core/error.h"
#include "scx/core/sc_prediction.h"

// The convolutions run in an AVX2/FMA clone where the core has them (every machine of this project
// does) and in the baseline SSE2 build elsewhere; the kernels below are inlined into both. Products
// and sums fuse into FMAs (one rounding instead of two); clang (the sanitizer build) spells it its own way.
#if defined(__clang__)
#pragma clang fp contract(fast)
#else
#pragma GCC optimize("fp-contract=fast")
#endif
// Vectors are passed only between always-inlined helpers, never across an ABI boundary.
#pragma GCC diagnostic ignored "-Wpsabi"
#define SCX_FORWARD_CLONES __attribute__((target_clones("arch=x86-64-v3", "default")))
#define SCX_FORWARD_INLINE inline __attribute__((always_inline))

namespace scx::learning {
namespace {

constexpr int kClasses = core::kNumClasses;
// Output voxels along x that share each weight load; their accumulators are independent chains.
constexpr int kBlock = 4;
// Output channels of the generic (scalar) kernel, at most.
constexpr int kMaxChannels = 256;

// Vectors of output channels (GCC's vector extensions: AVX registers in the AVX2 clone, pairs of SSE
// registers in the baseline), loaded and stored unaligned.
typedef float Float8 __attribute__((vector_size(32)));
typedef float Float4 __attribute__((vector_size(16)));
template <class V>
constexpr int kLanes = sizeof(V) / sizeof(float);

template <class V>
SCX_FORWARD_INLINE V load(const float* p) {
  V v;
  std::memcpy(&v, p, sizeof(V));
  return v;
}
template <class V>
SCX_FORWARD_INLINE void store(float* p, V v) {
  std::memcpy(p, &v, sizeof(V));
}
SCX_FORWARD_INLINE float relu(float v) { return std::max(v, 0.0f); }
template <class V>
SCX_FORWARD_INLINE V relu(V v) {
  return v > V{} ? v : V{};
}

struct Slice {  // a run of channels of a grid
  int offset = 0, count = 0;
};

// kVoxels output voxels along x of a convolution, their channels in vectors V (float: the generic
// kernel, `cout` channels): `in` points at the first voxel's first tap, `step` floats apart between
// the voxels' inputs; taps are offsets from there.
template <class V, int kOut, int kVoxels>
SCX_FORWARD_INLINE void convolveVoxels(const float* in, ptrdiff_t step, const std::vector<ptrdiff_t>& taps,
                                       const float* weight, const float* bias, int cin, int cout, float* out,
                                       ptrdiff_t out_step, const float* residual, ptrdiff_t residual_step,
                                       bool relu_out) {
  constexpr int lanes = kLanes<V>;
  constexpr int kVectors = kOut ? kOut / lanes : kMaxChannels;
  const int vectors = kOut ? kVectors : cout;
  V acc[kVoxels][kVectors];
  for (int b = 0; b < kVoxels; ++b)
    for (int j = 0; j < vectors; ++j) acc[b][j] = load<V>(bias + j * lanes);
  const float* w = weight;
  for (const ptrdiff_t tap : taps) {
    const float* x = in + tap;
    for (int ci = 0; ci < cin; ++ci, w += vectors * lanes) {
      V wv[kVectors];
      for (int j = 0; j < vectors; ++j) wv[j] = load<V>(w + j * lanes);
      for (int b = 0; b < kVoxels; ++b) {
        const float xv = x[b * step + ci];
        for (int j = 0; j < vectors; ++j) acc[b][j] += wv[j] * xv;
      }
    }
  }
  for (int b = 0; b < kVoxels; ++b)
    for (int j = 0; j < vectors; ++j) {
      V v = acc[b][j];
      if (residual) v += load<V>(residual + b * residual_step + j * lanes);
      store<V>(out + b * out_step + j * lanes, relu_out ? relu(v) : v);
    }
}

template <class V, int kOut>
SCX_FORWARD_INLINE void convolveGrid(const ForwardConv& c, const ScNetworkForward::Grid& in, Slice from,
                                     ScNetworkForward::Grid& out, int out_offset,
                                     const ScNetworkForward::Grid* residual, int residual_offset, bool relu) {
  const Eigen::Vector3i pad = (c.kernel / 2) * c.dilation;
  const Eigen::Vector3i s = in.strides();
  std::vector<ptrdiff_t> taps;
  for (int kz = 0; kz < c.kernel.z(); ++kz)
    for (int ky = 0; ky < c.kernel.y(); ++ky)
      for (int kx = 0; kx < c.kernel.x(); ++kx)
        taps.push_back(c.dilation *
                       (static_cast<ptrdiff_t>(kz) * s.z() + static_cast<ptrdiff_t>(ky) * s.y() + kx * s.x()));
  const ptrdiff_t step = static_cast<ptrdiff_t>(c.stride) * s.x();
  const ptrdiff_t out_step = out.strides().x(), residual_step = residual ? residual->strides().x() : 0;
  for (int z = 0; z < out.dims.z(); ++z)
    for (int y = 0; y < out.dims.y(); ++y) {
      const float* row_in = in.at(-pad.x(), y * c.stride - pad.y(), z * c.stride - pad.z()) + from.offset;
      float* row_out = out.at(0, y, z) + out_offset;
      const float* row_res = residual ? residual->at(0, y, z) + residual_offset : nullptr;
      int x = 0;
      for (; x + kBlock <= out.dims.x(); x += kBlock)
        convolveVoxels<V, kOut, kBlock>(row_in + x * step, step, taps, c.weight.data(), c.bias.data(), from.count,
                                        c.out, row_out + x * out_step, out_step,
                                        row_res ? row_res + x * residual_step : nullptr, residual_step, relu);
      for (; x < out.dims.x(); ++x)
        convolveVoxels<V, kOut, 1>(row_in + x * step, step, taps, c.weight.data(), c.bias.data(), from.count, c.out,
                                   row_out + x * out_step, out_step, row_res ? row_res + x * residual_step : nullptr,
                                   residual_step, relu);
    }
}

// out (its interior) = [relu](conv(in's channels `from`) [+ residual]); in's halo holds the padding.
SCX_FORWARD_CLONES void convolve(const ForwardConv& c, const ScNetworkForward::Grid& in, Slice from,
                                 ScNetworkForward::Grid& out, int out_offset, const ScNetworkForward::Grid* residual,
                                 int residual_offset, bool relu) {
  switch (c.out) {
    case 4:
      return convolveGrid<Float4, 4>(c, in, from, out, out_offset, residual, residual_offset, relu);
    case 8:
      return convolveGrid<Float8, 8>(c, in, from, out, out_offset, residual, residual_offset, relu);
    case 16:
      return convolveGrid<Float8, 16>(c, in, from, out, out_offset, residual, residual_offset, relu);
    case 32:
      return convolveGrid<Float8, 32>(c, in, from, out, out_offset, residual, residual_offset, relu);
    default:
      return convolveGrid<float, 0>(c, in, from, out, out_offset, residual, residual_offset, relu);
  }
}

// exp(x) for x <= 0 (Cephes' expf: relative error below 2e-7), on a vector of voxels.
typedef int32_t Int8 __attribute__((vector_size(32)));
SCX_FORWARD_INLINE Float8 expNonPositive(Float8 x) {
  const Float8 lowest = Float8{} - 87.0f;
  x = x < lowest ? lowest : x;
  const Float8 n = (x * 1.44269504f + 12582912.0f) - 12582912.0f;  // round(x / ln 2)
  const Float8 r = (x - n * 0.693359375f) + n * 2.12194440e-4f;
  const Float8 p = ((((((1.9875691500e-4f * r + 1.3981999507e-3f) * r + 8.3334519073e-3f) * r + 4.1665795894e-2f) * r +
                      1.6666665459e-1f) *
                         r +
                     5.0000001201e-1f) *
                    r * r) +
                   r + 1.0f;
  const Int8 bits = (__builtin_convertvector(n, Int8) + 127) << 23;
  return p * (Float8)bits;  // the bits reinterpreted: 2^n
}

// The softmax over the classes of the eight voxels at `logits`, whose class-major rows are `stride` apart.
SCX_FORWARD_INLINE void softmaxVoxels(float* logits, int stride, float empty_logit_bias) {
  Float8 l[kClasses];
  for (int k = 0; k < kClasses; ++k) l[k] = load<Float8>(logits + k * stride);
  l[0] += empty_logit_bias;
  Float8 top = l[0];
  for (int k = 1; k < kClasses; ++k) top = top < l[k] ? l[k] : top;
  Float8 sum{};
  for (int k = 0; k < kClasses; ++k) {
    l[k] = expNonPositive(l[k] - top);
    sum += l[k];
  }
  const Float8 inverse = 1.0f / sum;
  for (int k = 0; k < kClasses; ++k) store<Float8>(logits + k * stride, l[k] * inverse);
}

// The softmax over the classes of `count` voxels (a multiple of the vector width) whose logits are
// class-major rows `count` apart.
SCX_FORWARD_CLONES void softmaxRow(float* logits, int count, float empty_logit_bias) {
  for (int i = 0; i < count; i += kLanes<Float8>) softmaxVoxels(logits + i, count, empty_logit_bias);
}

// The last layer's parameters with the classes padded to 16 (two vectors): the transposed
// convolution's [in][kz][ky][kx][16], the skip's [in][16], the bias.
struct PaddedLogitWeights {
  static constexpr int kPadded = 16;
  std::vector<float> up, skip, bias;

  explicit PaddedLogitWeights(const ForwardWeights& w)
      : up(static_cast<size_t>(w.up.in) * 8 * kPadded, 0.0f),
        skip(w.skip.size() / kClasses * kPadded, 0.0f),
        bias(kPadded, 0.0f) {
    for (size_t i = 0; i < w.up.weight.size(); ++i) up[i / kClasses * kPadded + i % kClasses] = w.up.weight[i];
    for (size_t i = 0; i < w.skip.size(); ++i) skip[i / kClasses * kPadded + i % kClasses] = w.skip[i];
    std::copy(w.up.bias.begin(), w.up.bias.end(), bias.begin());
  }
};

// The logits of kVoxels output voxels along x from x0 on: the transposed convolution of the fused
// features plus the skip of the input planes, voxel after voxel into `row` (16 floats each).
template <int kVoxels>
SCX_FORWARD_INLINE void logitVoxels(const PaddedLogitWeights& w, const ScNetworkForward::Grid& fused,
                                    const ScNetworkForward::Grid& volume, int x0, int y, int z, float* row) {
  constexpr int kP = PaddedLogitWeights::kPadded;
  Float8 acc[kVoxels][2];
  const int cin = fused.channels, in3 = volume.channels;
  const float* f[kVoxels];
  const float* v[kVoxels];
  const float* wt[kVoxels];
  for (int b = 0; b < kVoxels; ++b) {
    acc[b][0] = load<Float8>(w.bias.data());
    acc[b][1] = load<Float8>(w.bias.data() + 8);
    const int x = x0 + b;
    f[b] = fused.at(x / 2, y / 2, z / 2);
    v[b] = volume.at(x, y, z);
    wt[b] = w.up.data() + (((z & 1) * 2 + (y & 1)) * 2 + (x & 1)) * kP;
  }
  for (int ci = 0; ci < cin; ++ci)
    for (int b = 0; b < kVoxels; ++b) {
      const float* wc = wt[b] + ci * 8 * kP;
      acc[b][0] += load<Float8>(wc) * f[b][ci];
      acc[b][1] += load<Float8>(wc + 8) * f[b][ci];
    }
  for (int j = 0; j < in3; ++j) {
    const Float8 s0 = load<Float8>(w.skip.data() + j * kP), s1 = load<Float8>(w.skip.data() + j * kP + 8);
    for (int b = 0; b < kVoxels; ++b) {
      acc[b][0] += s0 * v[b][j];
      acc[b][1] += s1 * v[b][j];
    }
  }
  for (int b = 0; b < kVoxels; ++b) {
    store<Float8>(row + (x0 + b) * kP, acc[b][0]);
    store<Float8>(row + (x0 + b) * kP + 8, acc[b][1]);
  }
}

SCX_FORWARD_CLONES void logitsAndSoftmax(const ForwardWeights& weights, const ScNetworkForward::Grid& fused,
                                         const ScNetworkForward::Grid& volume, ScNetworkForward::Output output,
                                         float empty_logit_bias, std::vector<float>& planes) {
  constexpr int kP = PaddedLogitWeights::kPadded;
  const PaddedLogitWeights w(weights);
  const Eigen::Vector3i& d = volume.dims;
  const size_t n = static_cast<size_t>(d.x()) * d.y() * d.z();
  planes.resize(n * kClasses);
  // A row's classes, class-major, each padded to whole vectors (the padding's softmax is discarded).
  const int row = (d.x() + kLanes<Float8> - 1) / kLanes<Float8> * kLanes<Float8>;
  std::vector<float> voxels(static_cast<size_t>(kP) * d.x()), classes(static_cast<size_t>(kClasses) * row, 0.0f);
  for (int z = 0; z < d.z(); ++z)
    for (int y = 0; y < d.y(); ++y) {
      int x = 0;
      for (; x + kBlock <= d.x(); x += kBlock) logitVoxels<kBlock>(w, fused, volume, x, y, z, voxels.data());
      for (; x < d.x(); ++x) logitVoxels<1>(w, fused, volume, x, y, z, voxels.data());
      for (int i = 0; i < d.x(); ++i)
        for (int k = 0; k < kClasses; ++k) classes[k * row + i] = voxels[i * kP + k];
      if (output == ScNetworkForward::Output::Probabilities) softmaxRow(classes.data(), row, empty_logit_bias);
      const size_t first = (static_cast<size_t>(z) * d.y() + y) * d.x();
      for (int k = 0; k < kClasses; ++k)
        std::copy_n(classes.data() + static_cast<size_t>(k) * row, d.x(), planes.data() + k * n + first);
    }
}

}  // namespace

void ScNetworkForward::Grid::shape(const Eigen::Vector3i& d, const Eigen::Vector3i& h, int c) {
  dims = d;
  halo = h;
  channels = c;
  const Eigen::Vector3i total = d + 2 * h;
  data.assign(static_cast<size_t>(total.x()) * total.y() * total.z() * c, 0.0f);
}

void ScNetworkForward::run(const ForwardWeights& w, const NetworkInput& input, int width, int height,
                           const Eigen::Vector3i& dims, Output output, float empty_logit_bias,
                           std::vector<float>& planes) {
  const size_t pixels = static_cast<size_t>(width) * height;
  const size_t voxels = static_cast<size_t>(dims.x()) * dims.y() * dims.z();
  if (input.depth.size() != pixels || input.pixel_voxel.size() != pixels ||
      (w.view_channels && input.channels.size() != NetworkInput::kVolumeChannels * voxels))
    throw Error("network: the input does not match the image and volume sizes");
  const int c2 = w.depth_channels, c = w.trunk_channels, half = c / 2;
  const int in3 = c2 + (w.view_channels ? NetworkInput::kVolumeChannels : 0);
  const int stages = 1 + static_cast<int>(w.blocks.size());
  int dilation = 1;
  for (const auto& b : w.blocks) dilation = std::max(dilation, b.conv.dilation);
  // Grids are (re)shaped, which zeroes their halos, only when a size changes; every later call
  // overwrites their interiors alone.
  const auto ensure = [](Grid& g, const Eigen::Vector3i& d, const Eigen::Vector3i& h, int ch) {
    if (g.dims != d || g.halo != h || g.channels != ch) g.shape(d, h, ch);
  };
  const Eigen::Vector3i image_dims(width, height, 1), image_halo(1, 1, 0), none = Eigen::Vector3i::Zero();
  const Eigen::Vector3i trunk_dims = (dims - Eigen::Vector3i::Ones()) / 2 + Eigen::Vector3i::Ones();
  ensure(depth_, image_dims, image_halo, 1);
  ensure(image_a_, image_dims, image_halo, c2);
  ensure(image_b_, image_dims, image_halo, c2);
  ensure(image_, image_dims, none, c2);
  ensure(volume_, dims, Eigen::Vector3i::Ones(), in3);
  ensure(stages_, trunk_dims, none, c * stages);
  ensure(half_in_, trunk_dims, Eigen::Vector3i::Constant(dilation), half);
  ensure(half_out_, trunk_dims, none, half);
  ensure(fused_, trunk_dims, none, c);

  // The 2D branch.
  for (int v = 0; v < height; ++v)
    std::copy_n(input.depth.data() + static_cast<size_t>(v) * width, width, depth_.at(0, v, 0));
  convolve(w.depth_in, depth_, {0, 1}, image_a_, 0, nullptr, 0, true);
  convolve(w.depth_a, image_a_, {0, c2}, image_b_, 0, nullptr, 0, true);
  convolve(w.depth_b, image_b_, {0, c2}, image_, 0, &image_a_, 0, true);

  // The mean of the pixel features per voxel, then the view planes.
  for (int z = 0; z < dims.z(); ++z)
    for (int y = 0; y < dims.y(); ++y) std::fill_n(volume_.at(0, y, z), static_cast<size_t>(dims.x()) * in3, 0.0f);
  counts_.assign(voxels, 0.0f);
  const auto voxelOf = [&](size_t i) {
    return volume_.at(static_cast<int>(i % dims.x()), static_cast<int>(i / dims.x() % dims.y()),
                      static_cast<int>(i / (static_cast<size_t>(dims.x()) * dims.y())));
  };
  for (size_t p = 0; p < pixels; ++p) {
    const auto i = static_cast<size_t>(input.pixel_voxel[p]);
    if (i >= voxels) continue;
    float* sum = voxelOf(i);
    const float* f = image_.at(static_cast<int>(p % width), static_cast<int>(p / width), 0);
    for (int k = 0; k < c2; ++k) sum[k] += f[k];
    counts_[i] += 1.0f;
  }
  for (size_t p = 0; p < pixels; ++p) {
    const auto i = static_cast<size_t>(input.pixel_voxel[p]);
    if (i >= voxels || counts_[i] == 0.0f) continue;
    float* sum = voxelOf(i);
    for (int k = 0; k < c2; ++k) sum[k] /= counts_[i];
    counts_[i] = 0.0f;  // divided once
  }
  if (w.view_channels)
    for (size_t i = 0; i < voxels; ++i) {
      float* v = voxelOf(i) + c2;
      v[0] = input.channels[i];
      v[1] = input.channels[voxels + i];
    }

  // The trunk.
  convolve(w.reduce, volume_, {0, in3}, stages_, 0, nullptr, 0, true);
  for (int b = 0; b < stages - 1; ++b) {
    const ForwardWeights::Block& block = w.blocks[b];
    convolve(block.reduce, stages_, {b * c, c}, half_in_, 0, nullptr, 0, true);
    convolve(block.conv, half_in_, {0, half}, half_out_, 0, nullptr, 0, true);
    convolve(block.expand, half_out_, {0, half}, stages_, (b + 1) * c, &stages_, b * c, true);
  }
  convolve(w.fuse, stages_, {0, c * stages}, fused_, 0, nullptr, 0, true);
  logitsAndSoftmax(w, fused_, volume_, output, empty_logit_bias, planes);
}

}  // namespace scx::learning
