#pragma once
// A top-down picture of a ground-truth grid: each column coloured by the class of its highest
// occupied voxel between 0.1 and 2 m above the floor (floor colour where the column holds only
// floor, or geometry below 0.1 m as point-cloud floors do), with the start marked by a red cross.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "scx/core/ground_truth_grid.h"

namespace scx::sim {

// The class shown per column (x fastest, then y; 0 where the column holds nothing), and its colour
// (walls dark grey, floor pale, empty white, others the class colour).
std::vector<uint8_t> topDownLabels(const core::GroundTruthGrid& grid);
std::array<uint8_t, 3> topDownColor(uint8_t label);

void writeTopDownPng(const core::GroundTruthGrid& grid, const std::string& path, int pixels_per_voxel = 4);

}  // namespace scx::sim
