#pragma once
// Internal to the TSDF integrators: one depth frame's pixels as they read them — the returns within
// the max range, the nearest return around a pixel and in the cells of a minimum pyramid (for a
// voxel's footprint), and surface normals. Normals are estimated on first use: a projective
// integration of a 640 x 480 frame at 0.08 m samples about a third of the pixels and needs normals
// at only a few percent of them, and estimating all 307,200 cost more than the whole voxel loop.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "scx/core/depth_frame.h"

namespace scx::maps::internal {

// Below this cosine (incidence beyond ~84 deg) a normal estimated from neighbouring pixels, unchecked,
// is too unreliable to shrink the distance along the ray further.
constexpr float kMinIncidenceCosine = 0.1f;

// A surface normal estimated from the returns around a pixel.
struct SurfaceNormal {
  Eigen::Vector3f n;  // unit normal in the camera frame, towards the camera
  float cosine;       // |cos| of the incidence angle (ray vs normal)
};

class PixelImage {
 public:
  static constexpr uint32_t kNoPixel = UINT32_MAX;

  // Reads `frame` (which must outlive every later call until the next prepare): its returns within
  // `max_range`, and, with `normal_correction`, its normals on demand (without, no pixel has one).
  void prepare(const core::DepthFrame& frame, double max_range, bool normal_correction);
  // After prepare, for the neighbourhood queries below (nearestDepthAround to farthestDepthIn),
  // which the projective integrator needs and the merged one does not.
  void prepareNeighbourhoods();
  // Estimates every normal now. Needed before several threads read the image: then no read writes.
  void estimateAllNormals(int threads);

  // [m] z of the return at a pixel within the max range; 0 = none (free space up to the range).
  float depth(uint32_t pixel) const { return depth_[pixel]; }
  // [m] The same with no return infinitely far: the key of the nearest-return queries.
  float returnDepth(uint32_t pixel) const { return depth_[pixel] > 0.0f ? depth_[pixel] : INFINITY; }
  // The measured point of pixel (u, v) at depth z, in the camera frame.
  Eigen::Vector3f point(int u, int v, float z) const { return Eigen::Vector3f(ray_x_[u] * z, ray_y_[v] * z, z); }
  Eigen::Vector3f point(uint32_t pixel) const {
    return point(static_cast<int>(pixel % width_), static_cast<int>(pixel / width_), depth_[pixel]);
  }
  // [m] The depth of the nearest return in the 3 x 3 pixels around `pixel`; infinite where none has one.
  float nearestDepthAround(uint32_t pixel) const { return nearest_depth_[pixel]; }
  // The pixel of that return (the first in row order among equals); kNoPixel where none has one.
  uint32_t nearestAround(uint32_t pixel) const;
  // [m] The distance from p (camera frame) to the nearest return in depth of each cell of 2^L x 2^L
  // pixels around the square of half-width `radius` [px] about (u, v), for the cells whose nearest
  // return lies before `max_depth`; infinite where none does. Any return is a surface point, so this
  // bounds the distance from p to the surface (for the voxel's footprint: how near a corner the rays
  // passing by it came).
  float distanceToNearestReturns(const Eigen::Vector3f& p, float u, float v, float radius, float max_depth) const;
  // [m] The farthest depth over the same cells, infinite where a pixel has no return: everything of
  // the square beyond it (by the truncation) is occluded.
  float farthestDepthIn(float u, float v, float radius) const;
  // The normal at a pixel with a return; null where its neighbours give none.
  const SurfaceNormal* normal(uint32_t pixel) {
    if (state_[pixel] == NormalState::kUnknown) estimateNormal(pixel);
    return state_[pixel] == NormalState::kEstimated ? &normals_[pixel] : nullptr;
  }
  // The factor from the distance along the ray to the distance to the surface: the incidence cosine,
  // at least kMinIncidenceCosine; 1 without a normal.
  float incidenceScale(uint32_t pixel) {
    const SurfaceNormal* s = normal(pixel);
    return s ? std::max(s->cosine, kMinIncidenceCosine) : 1.0f;
  }

 private:
  enum class NormalState : uint8_t { kUnknown, kNone, kEstimated };

  void buildDepthLevels();
  void estimateNormal(uint32_t pixel);

  const core::DepthFrame* frame_ = nullptr;
  int width_ = 0, height_ = 0;
  std::vector<float> depth_;
  std::vector<float> nearest_depth_, row_nearest_;  // the 3 x 3 minimum; its first pass along rows
  // The nearest return (depth, pixel) and the farthest depth of each cell of 2^(i+1) pixels: a
  // pyramid (depth infinite: no return).
  struct DepthLevel {
    int width, height;
    std::vector<float> nearest, farthest;
    std::vector<uint32_t> pixel;
  };
  std::vector<DepthLevel> levels_;
  // The cells of one level that cover a square around a pixel position.
  struct CellWindow {
    const DepthLevel* level;
    int x0, x1, y0, y1;
  };
  CellWindow window(float u, float v, float radius) const;
  std::vector<float> ray_x_, ray_y_;  // pixel ray (x, y) at z = 1, per column and row
  std::vector<SurfaceNormal> normals_;
  std::vector<NormalState> state_;
};

}  // namespace scx::maps::internal
