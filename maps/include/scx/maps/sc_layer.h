#pragma once
// The SC layer (Sec. IV-C): scene-completion predictions fused over time, on the same grid as the
// measured layer so that a voxel and its block correspond one to one between the two layers.
#include <cmath>
#include <cstdint>

#include "scx/maps/layer.h"

namespace scx::maps {

struct ScVoxel {
  // Fused occupancy log-odds l_t(v) of eq:fusion_logodds; 0 is the prior p_0 = 0.5.
  float log_odds = 0.0f;
  // Predictions fused into the voxel (saturating). 0 = never predicted: such a voxel has no SC
  // information, although its l = 0 would read as occupied at tau_c = 0.
  uint16_t predictions = 0;
  // Of those, the ones that predicted an occupied class (the `counting` strategy's numerator).
  uint16_t occupied = 0;

  bool predicted() const { return predictions != 0; }
};
static_assert(sizeof(ScVoxel) == 8, "the SC voxel's size is reported against the TSDF voxel's");

using ScLayer = Layer<ScVoxel>;

inline float logOdds(double probability) { return static_cast<float>(std::log(probability / (1.0 - probability))); }
inline float probabilityOf(float log_odds) { return 1.0f / (1.0f + std::exp(-log_odds)); }

}  // namespace scx::maps
