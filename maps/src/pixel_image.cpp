#include "pixel_image.h"

#include <cmath>
#include <thread>

#include "frame_size.h"

namespace scx::maps::internal {
namespace {

// The two halves of a central tangent may bend by at most ~18 deg (a smooth surface; a row of pixels
// on a plane gives a straight line).
constexpr float kMinTangentCosine = 0.95f;

}  // namespace

void PixelImage::prepare(const core::DepthFrame& frame, double max_range, bool normal_correction) {
  requireFrameSize(frame, "TSDF integrator");
  const core::CameraIntrinsics& k = frame.intrinsics;
  frame_ = &frame;
  width_ = k.width;
  height_ = k.height;
  ray_x_.resize(width_);
  ray_y_.resize(height_);
  for (int u = 0; u < width_; ++u) ray_x_[u] = static_cast<float>((u + 0.5 - k.cx) / k.fx);
  for (int v = 0; v < height_; ++v) ray_y_[v] = static_cast<float>((v + 0.5 - k.cy) / k.fy);
  const size_t count = frame.depth.size();
  depth_.resize(count);
  normals_.resize(count);
  const float range2 = static_cast<float>(max_range * max_range);
  for (int v = 0; v < height_; ++v)
    for (int u = 0; u < width_; ++u) {
      const size_t i = static_cast<size_t>(v) * width_ + u;
      const float z = frame.depth[i];
      depth_[i] = (z > 0.0f && point(u, v, z).squaredNorm() <= range2) ? z : 0.0f;
    }
  // Pixels without a return never have a normal.
  state_.resize(count);
  for (size_t i = 0; i < count; ++i)
    state_[i] = normal_correction && depth_[i] > 0.0f ? NormalState::kUnknown : NormalState::kNone;
}

void PixelImage::prepareNeighbourhoods() {
  const size_t count = depth_.size();
  // The 3 x 3 minimum separably, along rows and then along columns, with no return at infinity.
  row_nearest_.resize(count);
  nearest_depth_.resize(count);
  for (int v = 0; v < height_; ++v) {
    const size_t first = static_cast<size_t>(v) * width_, last = first + width_ - 1;
    for (size_t i = first; i <= last; ++i)
      row_nearest_[i] =
          std::min({returnDepth(i > first ? i - 1 : i), returnDepth(i), returnDepth(i < last ? i + 1 : i)});
  }
  const size_t w = static_cast<size_t>(width_);
  for (size_t i = 0; i < count; ++i)
    nearest_depth_[i] =
        std::min({row_nearest_[i >= w ? i - w : i], row_nearest_[i], row_nearest_[i + w < count ? i + w : i]});
  buildDepthLevels();
}

void PixelImage::buildDepthLevels() {
  int levels = 0;
  while ((std::max(width_, height_) >> levels) > 1) ++levels;
  levels_.resize(levels);
  for (int l = 0; l < levels; ++l) {
    // Each cell from the (up to) 2 x 2 pixels or cells below it; no return is infinitely far.
    const bool pixels = l == 0;
    const DepthLevel* under = pixels ? nullptr : &levels_[l - 1];
    const int below_w = pixels ? width_ : under->width, below_h = pixels ? height_ : under->height;
    DepthLevel& level = levels_[l];
    level.width = (below_w + 1) / 2;
    level.height = (below_h + 1) / 2;
    const size_t cells = static_cast<size_t>(level.width) * level.height;
    level.nearest.resize(cells);
    level.pixel.resize(cells);
    level.farthest.resize(cells);
    for (int y = 0; y < level.height; ++y)
      for (int x = 0; x < level.width; ++x) {
        float nearest = INFINITY, farthest = 0.0f;
        uint32_t pixel = kNoPixel;
        for (int by = 2 * y; by < std::min(2 * y + 2, below_h); ++by)
          for (int bx = 2 * x; bx < std::min(2 * x + 2, below_w); ++bx) {
            const size_t i = static_cast<size_t>(by) * below_w + bx;
            const float d = pixels ? returnDepth(static_cast<uint32_t>(i)) : under->nearest[i];
            if (d < nearest) {
              nearest = d;
              pixel = pixels ? static_cast<uint32_t>(i) : under->pixel[i];
            }
            farthest = std::max(farthest, pixels ? d : under->farthest[i]);
          }
        const size_t c = static_cast<size_t>(y) * level.width + x;
        level.nearest[c] = nearest;
        level.pixel[c] = pixel;
        level.farthest[c] = farthest;
      }
  }
}

PixelImage::CellWindow PixelImage::window(float u, float v, float radius) const {
  // The level whose cells are at least the radius: at most 3 x 3 of them cover the square.
  const int l = std::clamp(std::ilogb(std::max(radius, 1.0f)), 0, static_cast<int>(levels_.size()) - 1);
  const DepthLevel& level = levels_[l];
  const float inv_cell = 1.0f / static_cast<float>(2 << l);
  // Truncation is floor here: the bounds are clamped to the image first.
  return {&level, static_cast<int>(std::max(0.0f, u - radius) * inv_cell),
          std::min(level.width - 1, static_cast<int>(std::max(0.0f, u + radius) * inv_cell)),
          static_cast<int>(std::max(0.0f, v - radius) * inv_cell),
          std::min(level.height - 1, static_cast<int>(std::max(0.0f, v + radius) * inv_cell))};
}

float PixelImage::distanceToNearestReturns(const Eigen::Vector3f& p, float u, float v, float radius,
                                           float max_depth) const {
  if (levels_.empty()) return INFINITY;
  const CellWindow w = window(u, v, radius);
  float best2 = INFINITY;
  for (int y = w.y0; y <= w.y1; ++y)
    for (int x = w.x0; x <= w.x1; ++x) {
      const size_t c = static_cast<size_t>(y) * w.level->width + x;
      if (w.level->nearest[c] < max_depth) best2 = std::min(best2, (point(w.level->pixel[c]) - p).squaredNorm());
    }
  return std::sqrt(best2);
}

float PixelImage::farthestDepthIn(float u, float v, float radius) const {
  if (levels_.empty()) return INFINITY;
  const CellWindow w = window(u, v, radius);
  float farthest = 0.0f;
  for (int y = w.y0; y <= w.y1; ++y)
    for (int x = w.x0; x <= w.x1; ++x)
      farthest = std::max(farthest, w.level->farthest[static_cast<size_t>(y) * w.level->width + x]);
  return farthest;
}

void PixelImage::estimateAllNormals(int threads) {
  const auto rows = [&](int first, int stride) {
    for (int v = first; v < height_; v += stride)
      for (uint32_t i = static_cast<uint32_t>(v * width_), end = i + width_; i < end; ++i) normal(i);
  };
  if (threads <= 1) return rows(0, 1);
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t) pool.emplace_back(rows, t, threads);
  for (auto& th : pool) th.join();
}

uint32_t PixelImage::nearestAround(uint32_t pixel) const {
  const int u = static_cast<int>(pixel % width_), v = static_cast<int>(pixel / width_);
  const int u0 = std::max(u - 1, 0), u1 = std::min(u + 1, width_ - 1);
  const int v0 = std::max(v - 1, 0), v1 = std::min(v + 1, height_ - 1);
  uint32_t nearest = kNoPixel;
  float nearest_depth = INFINITY;
  for (int y = v0; y <= v1; ++y)
    for (int x = u0; x <= u1; ++x) {
      const uint32_t i = static_cast<uint32_t>(y * width_ + x);
      if (returnDepth(i) < nearest_depth) {
        nearest = i;
        nearest_depth = returnDepth(i);
      }
    }
  return nearest;
}

// The normal at a pixel from the frame's returns around it (any depth, also beyond the max range: a
// surface leaving the range is still a surface): central tangents where the surface runs on
// smoothly through both neighbours on an image axis (at depth edges and silhouettes the normal would
// be made up); one-sided where one neighbour has no return or lies outside the image.
void PixelImage::estimateNormal(uint32_t pixel) {
  const core::DepthFrame& frame = *frame_;
  const int u = static_cast<int>(pixel % width_), v = static_cast<int>(pixel / width_);
  const Eigen::Vector3f p = point(u, v, frame.at(u, v));
  constexpr float kTangentCosine2 = kMinTangentCosine * kMinTangentCosine;
  const auto tangent = [&](int du, int dv, Eigen::Vector3f& t) {
    const int u0 = u - du, v0 = v - dv, u1 = u + du, v1 = v + dv;
    const float z0 = u0 >= 0 && v0 >= 0 ? frame.at(u0, v0) : 0.0f;
    const float z1 = u1 < width_ && v1 < height_ ? frame.at(u1, v1) : 0.0f;
    const Eigen::Vector3f a = z0 > 0.0f ? Eigen::Vector3f(p - point(u0, v0, z0)) : Eigen::Vector3f::Zero();
    const Eigen::Vector3f b = z1 > 0.0f ? Eigen::Vector3f(point(u1, v1, z1) - p) : Eigen::Vector3f::Zero();
    t = a + b;
    if (z0 <= 0.0f || z1 <= 0.0f) return z0 > 0.0f || z1 > 0.0f;
    const float ab = a.dot(b);
    return ab > 0.0f && ab * ab >= kTangentCosine2 * a.squaredNorm() * b.squaredNorm();
  };
  state_[pixel] = NormalState::kNone;
  Eigen::Vector3f tu, tv;
  if (!tangent(1, 0, tu) || !tangent(0, 1, tv)) return;
  const Eigen::Vector3f n = tu.cross(tv);
  const float n2 = n.squaredNorm();
  if (n2 <= 0.0f) return;
  const float inv = 1.0f / std::sqrt(n2);
  const float cosine = n.dot(p) * inv / p.norm();
  normals_[pixel] = {n * (cosine > 0.0f ? -inv : inv), std::abs(cosine)};
  state_[pixel] = NormalState::kEstimated;
}

}  // namespace scx::maps::internal
