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

#include "scx/core/depth_frame.h"
#include "scx/core/options.h"
#include "scx/core/shared_defaults.h"
#include "scx/maps/layer.h"
#include "scx/maps/tsdf_voxel.h"

namespace scx::maps {

// The names of the integrators' registration table, in table order.
const std::vector<std::string>& tsdfIntegratorKinds();

struct TsdfIntegratorOptions : core::Options<TsdfIntegratorOptions> {
  std::string kind = "projective";
  double truncation_voxels = 3.0;
  std::string weighting = "depth";
  bool weight_dropoff = true;
  double max_weight = 10000.0;
  double max_range = core::kSensorRange;
  bool carve_free_space = true;
  // The distance along a ray over-estimates the distance to a surface seen at an angle by
  // 1 / cos(incidence); the surface normal from neighbouring pixels removes that factor.
  bool normal_correction = true;
  int threads = 1;

  static const std::vector<std::string>& weightings();
  template <class V>
  void fields(V& v) {
    using core::Range;
    v.choice("kind", kind, tsdfIntegratorKinds(), "the integrator");
    v.number("truncation_voxels", truncation_voxels, Range::atLeast(1), "voxels", "truncation distance");
    v.choice("weighting", weighting, weightings(), "constant (1 per measurement) or depth (1 / z^2, as voxblox)");
    v.flag("weight_dropoff", weight_dropoff, "weights fall quadratically from -1 voxel to -truncation");
    v.number("max_weight", max_weight, Range::positive(), "", "a voxel's weight is capped here");
    v.number("max_range", max_range, Range::positive(), "m",
             "along the ray; longer rays only carve free space up to it");
    v.flag("carve_free_space", carve_free_space, "update the voxels between the camera and the truncation band");
    v.flag("normal_correction", normal_correction, "divide out 1 / cos(incidence) with the pixels' normals");
    v.number("threads", threads, Range::closed(1, 256), "", "of the integration");
  }
  void check(const std::string& path) const;
};

class TsdfIntegrator {
 public:
  virtual ~TsdfIntegrator() = default;
  // Updates the layer and sets `updated` on every block it touched.
  virtual void integrate(const core::DepthFrame& frame, Layer<TsdfVoxel>& layer) = 0;
};

// Construction by name from the registration table (tsdf_integrator.cpp).
std::unique_ptr<TsdfIntegrator> makeTsdfIntegrator(const TsdfIntegratorOptions& options);

}  // namespace scx::maps
