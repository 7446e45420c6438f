#pragma once
// Internal to the TSDF integrators: what they share (the prepared pixels of a frame, the per-voxel
// update) and the constructors the registration table calls.
#include <algorithm>
#include <memory>

#include "pixel_image.h"
#include "scx/maps/tsdf_integrator.h"

namespace scx::maps::internal {

// The numbers of the per-voxel update for one frame.
struct TsdfUpdate {
  float truncation;  // [m]
  float voxel_size;  // [m]
  float max_weight;
  float max_range;  // [m]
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
