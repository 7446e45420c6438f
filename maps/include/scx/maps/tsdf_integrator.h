#pragma once
// Integration of depth frames into a TSDF layer, by one of several integrators chosen by name:
//   projective  every voxel of the view frustum is projected into the image once (work proportional
//               to the voxels in the frustum, independent of the image resolution)
//   merged      voxblox's merged-ray integrator: points falling into one voxel are merged and one ray
//               per merged point is walked through the grid
// Both share the per-voxel update (weighted running average, truncation, depth weights, the drop-off
// of weights behind the surface, free-space carving) and the per-pixel normal correction below.
// Rays without a return within max_range carve free space up to max_range less the truncation (a
// surface may lie just beyond the range). The projective integrator also trusts, for a voxel within a
// pixel of a silhouette, the nearest surface among the 3 x 3 pixels around its projection, and checks
// the tangent plane of a corrected distance where the foot of the perpendicular projects (see
// surfaceDistance in projective_integrator.cpp).
#include <memory>
#include <string>
#include <vector>

#include "scx/core/config.h"
#include "scx/core/depth_frame.h"
#include "scx/maps/layer.h"
#include "scx/maps/tsdf_voxel.h"

namespace scx::maps {

struct TsdfIntegratorOptions {
  std::string kind = "projective";   // one of tsdfIntegratorKinds()
  double truncation_voxels = 3.0;    // truncation distance in voxels
  std::string weighting = "depth";   // constant (1 per measurement) | depth (1 / z^2, as voxblox)
  bool weight_dropoff = true;        // weights fall quadratically from -1 voxel to -truncation
  double max_weight = 10000.0;
  double max_range = 5.0;            // [m] along the ray; longer rays only carve free space up to it
  bool carve_free_space = true;      // update the voxels between the camera and the truncation band
  // The distance along a ray over-estimates the distance to a surface seen at an angle by
  // 1 / cos(incidence); the surface normal from neighbouring pixels removes that factor.
  bool normal_correction = true;
  int threads = 1;

  void read(core::ConfigNode node);
  void validate(const std::string& path) const;
};

class TsdfIntegrator {
 public:
  virtual ~TsdfIntegrator() = default;
  // Updates the layer and sets `updated` on every block it touched.
  virtual void integrate(const core::DepthFrame& frame, Layer<TsdfVoxel>& layer) = 0;
};

// The registration table of integrators: names in a fixed order, and construction by name.
const std::vector<std::string>& tsdfIntegratorKinds();
std::unique_ptr<TsdfIntegrator> makeTsdfIntegrator(const TsdfIntegratorOptions& options);

}  // namespace scx::maps
