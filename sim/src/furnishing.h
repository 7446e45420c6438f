#pragma once
// Furniture of the NYU classes, built from boxes and cylinders and placed in the rooms of a floor plan
// with the clearances of real rooms (walkways, door swing areas kept free), plus small objects on
// surfaces. Internal to the generator.
#include <vector>

#include "floor_plan.h"
#include "scx/core/rng.h"
#include "scx/sim/world.h"

namespace scx::sim::detail {

// Appends furniture to the world and returns the footprints it occupies (for choosing the start).
std::vector<Rect> furnish(const FloorPlan& plan, double density, core::Rng& rng, World& world);

}  // namespace scx::sim::detail
