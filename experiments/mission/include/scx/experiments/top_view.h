#pragma once
// A world seen from above as a figure (gnuplot): the ground truth's top view (sim/top_down_image.h)
// in metres, x right and y up at equal scale with axes, a legend of the classes shown and the
// start, and optionally a flown path over it. Writes <stem>.png, <stem>.pdf, <stem>.gp (relative to
// itself, as plot.h's scripts), <stem>_image.png (the picture it draws on, one pixel per voxel
// column) and <stem>.dat (the path). Throws scx::Error when gnuplot fails.
#include <string>
#include <vector>

#include <Eigen/Core>

#include "scx/core/ground_truth_grid.h"

namespace scx::experiments {

void plotTopView(const std::string& stem, const core::GroundTruthGrid& grid, const std::string& title,
                 const std::vector<Eigen::Vector2d>& path = {});

}  // namespace scx::experiments
