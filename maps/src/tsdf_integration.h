#pragma once
// Internal to the TSDF integrators: what they share (the per-pixel preparation of a frame and the
// per-voxel update) and the constructors the registration table calls.
#include <algorithm>
#include <cstdint>
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "scx/core/depth_frame.h"
#include "scx/maps/tsdf_integrator.h"

namespace scx::maps::internal {

// Below this cosine (incidence beyond ~84 deg) a normal estimated from neighbouring pixels, unchecked,
// is too unreliable to shrink the distance along the ray further.
constexpr float kMinIncidenceCosine = 0.1f;

// A surface normal estimated from the returns around a pixel.
struct SurfaceNormal {
  Eigen::Vector3f n;  // unit normal in the camera frame, towards the camera
  float cosine;       // |cos| of the incidence angle (ray vs normal); negative: no normal
};

// One pixel of a frame as the integrators use it.
struct PixelSample {
  float depth;  // [m] z of a return within the max range; 0 = no return: carve free space
  uint32_t nearest;  // the pixel of the nearest return in the 3 x 3 pixels around; UINT32_MAX = none
  SurfaceNormal normal;
};

// The prepared pixels of a frame, with the scratch that fills them (kept between frames).
struct PixelImage {
  std::vector<PixelSample> pixels;
  std::vector<float> ray_x, ray_y;  // pixel ray (x, y) at z = 1, per column and row
  std::vector<float> depth_key;
  std::vector<uint32_t> row_min;

  int width() const { return static_cast<int>(ray_x.size()); }
  // The measured point of pixel (u, v) at depth z, in the camera frame.
  Eigen::Vector3f point(int u, int v, float z) const { return Eigen::Vector3f(ray_x[u] * z, ray_y[v] * z, z); }
  Eigen::Vector3f point(uint32_t pixel) const {
    return point(static_cast<int>(pixel % width()), static_cast<int>(pixel / width()), pixels[pixel].depth);
  }
  // The normal at a pixel; null where its neighbours give none.
  const SurfaceNormal* normal(uint32_t pixel) const {
    const SurfaceNormal& s = pixels[pixel].normal;
    return s.cosine >= 0.0f ? &s : nullptr;
  }
  // The factor from the distance along the ray to the distance to the surface: the incidence cosine,
  // at least kMinIncidenceCosine; 1 without a normal.
  float incidenceScale(uint32_t pixel) const {
    const SurfaceNormal* s = normal(pixel);
    return s ? std::max(s->cosine, kMinIncidenceCosine) : 1.0f;
  }
};

void preparePixels(const core::DepthFrame& frame, const TsdfIntegratorOptions& options, PixelImage& image);

// The numbers of the per-voxel update for one frame.
struct TsdfUpdate {
  float truncation;   // [m]
  float voxel_size;   // [m]
  float max_weight;
  float max_range;    // [m]
  bool constant_weight;
  bool dropoff;
  bool carve;

  TsdfUpdate(const TsdfIntegratorOptions& options, double voxel);

  // How far a ray without a return carves: a surface may lie just beyond the max range, so only the
  // voxels at least one truncation distance before it are known to be free of it.
  float carveRange() const { return std::max(0.0f, max_range - truncation); }

  // Weight of one measurement at depth z (for carving rays: at the max range).
  float measurementWeight(float z) const { return constant_weight ? 1.0f : 1.0f / (z * z); }

  // The running weighted average of voxblox, for a voxel `ray_sdf` in front of the measured point
  // along the ray whose distance to the surface is estimated as `sdf`. The band behind the surface
  // and its weight drop-off are measured along the ray: deeper voxels are as often free space
  // occluded by the surface (past an edge) as the inside of an object, and an incidence correction
  // must neither pull them into the band nor give them the full weight. The weight falls
  // quadratically, not linearly as in voxblox: past the edges of boxes seen at grazing angles the
  // deeper voxels are free space and otherwise outweigh the views that saw them free (1.26 voxels of
  // ESDF error in front of the analytic world's box B). Returns false outside the band.
  bool apply(TsdfVoxel& voxel, float ray_sdf, float sdf, float weight) const {
    if (ray_sdf < -truncation) return false;
    if (sdf > truncation) {
      if (!carve) return false;
      sdf = truncation;
    }
    if (dropoff && ray_sdf < -voxel_size) {
      const float falloff = (truncation + ray_sdf) / (truncation - voxel_size);
      weight *= falloff * falloff;
    }
    if (weight <= 0.0f) return false;
    const float total = voxel.weight + weight;
    voxel.distance = (voxel.distance * voxel.weight + sdf * weight) / total;
    voxel.weight = std::min(total, max_weight);
    return true;
  }
};

std::unique_ptr<TsdfIntegrator> makeProjectiveIntegrator(const TsdfIntegratorOptions& options);
std::unique_ptr<TsdfIntegrator> makeMergedIntegrator(const TsdfIntegratorOptions& options);

}  // namespace scx::maps::internal
