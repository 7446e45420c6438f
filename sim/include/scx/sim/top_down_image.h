#pragma once
// A top-down picture of a ground-truth grid: each column coloured by the class of its highest
// occupied voxel between the floor and 2 m (floor colour where the column is empty inside the
// building), with the start marked by a red cross.
#include <string>

#include "scx/core/ground_truth_grid.h"

namespace scx::sim {

void writeTopDownPng(const core::GroundTruthGrid& grid, const std::string& path, int pixels_per_voxel = 4);

}  // namespace scx::sim
