#pragma once
// The ground-truth grid of a world (core::GroundTruthGrid): a voxel is occupied when its half-open
// cube [i v, (i+1) v)^3 intersects the world's geometry; observable space is computed from the start.
#include "scx/core/ground_truth_grid.h"
#include "scx/sim/world.h"

namespace scx::sim {

// The grid spans the world's bounds and its start, plus one voxel on every side. Later geometry overwrites the class
// of earlier geometry (structure first, then furniture, then objects).
core::GroundTruthGrid buildGroundTruth(const World& world, double voxel_size);

}  // namespace scx::sim
