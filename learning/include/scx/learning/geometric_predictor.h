#pragma once
// A geometric baseline: the observed floor, ceiling and wall planes extended into the
// unseen volume, with no learning. Indoor worlds are gravity-aligned and (in scx's generator)
// Manhattan, so the planes are searched as axis-aligned voxel slabs of the world-aligned volume:
//   floor    the z layer below max_floor_height holding the most observed surface voxels (at least
//            min_plane_voxels); it and every layer below it are floor;
//   ceiling  likewise above min_ceiling_height; it and every layer above it are ceiling;
//   walls    x (or y) slabs whose observed surface voxels between floor and ceiling number at least
//            min_plane_voxels, span at least min_wall_height and are a local maximum over the
//            neighbouring slabs; the whole slab between floor and ceiling is wall.
// Voxels the frame saw free stay free; other observed surface voxels are objects; the rest is empty.
#include <string>

#include "scx/core/options.h"
#include "scx/core/sc_prediction.h"
#include "scx/learning/sc_predictor.h"

namespace scx::learning {

struct GeometricOptions : core::Options<GeometricOptions> {
  int min_plane_voxels = 30;
  double min_wall_height = 1.2;
  double max_floor_height = 0.3;
  double min_ceiling_height = 1.8;

  template <class V>
  void fields(V& v) {
    using core::Range;
    v.number("min_plane_voxels", min_plane_voxels, Range::atLeast(1), "", "observed voxels that make a plane");
    v.number("min_wall_height", min_wall_height, Range::positive(), "m", "a wall is at least this high");
    v.number("max_floor_height", max_floor_height, Range::any(), "m", "the floor is searched below");
    v.number("min_ceiling_height", min_ceiling_height, Range::any(), "m",
             "the ceiling is searched above (above the floor's)");
  }
  void check(const std::string& path) const;
};

class GeometricPredictor : public ScPredictor {
 public:
  GeometricPredictor(const core::ScVolumeOptions& volume, const GeometricOptions& options = {});

  std::string kind() const override { return "geometric"; }
  core::ScPrediction predict(const core::DepthFrame& frame) override;

 private:
  core::ScVolumeOptions volume_;
  GeometricOptions options_;
};

}  // namespace scx::learning
