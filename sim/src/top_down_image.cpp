#include "scx/sim/top_down_image.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "scx/core/image_io.h"
#include "scx/core/semantic_class.h"

namespace scx::sim {
namespace {
constexpr double kSliceHeight = 2.0;  // [m]
// [m] Geometry below this height is floor (z = 0 is the floor in every world): point-cloud floors
// have no class of their own.
constexpr double kSliceBottom = 0.1;
}  // namespace

std::vector<uint8_t> topDownLabels(const core::GroundTruthGrid& grid) {
  const Eigen::Vector3i d = grid.dims();
  std::vector<uint8_t> labels(static_cast<size_t>(d.x()) * d.y(), 0);
  const uint8_t floor = static_cast<uint8_t>(core::SemanticClass::Floor);
  const uint8_t ceiling = static_cast<uint8_t>(core::SemanticClass::Ceiling);
  // Columns are read between 0.1 and 2 m, so doorways show as gaps under their lintels.
  const int slice_top = static_cast<int>(std::floor(kSliceHeight / grid.voxelSize())) - grid.origin().z();
  const int slice_bottom = static_cast<int>(std::floor(kSliceBottom / grid.voxelSize())) - grid.origin().z();
  for (int y = 0; y < d.y(); ++y)
    for (int x = 0; x < d.x(); ++x) {
      // The highest voxel of the slice that is neither floor nor ceiling, else floor if the column
      // holds floor or anything below the slice.
      uint8_t& label = labels[static_cast<size_t>(y) * d.x() + x];
      for (int z = std::min(d.z(), slice_top) - 1; z >= 0; --z) {
        const uint8_t l = grid.label(grid.origin() + core::VoxelIndex(x, y, z));
        if (l == floor || (l != 0 && l != ceiling && z < slice_bottom))
          label = floor;
        else if (l != 0 && l != ceiling) {
          label = l;
          break;
        }
      }
    }
  return labels;
}

std::array<uint8_t, 3> topDownColor(uint8_t label) {
  if (label == 0) return {255, 255, 255};
  if (label == static_cast<uint8_t>(core::SemanticClass::Floor)) return {235, 235, 225};
  if (label == static_cast<uint8_t>(core::SemanticClass::Wall)) return {60, 60, 60};
  return core::classColor(label);
}

void writeTopDownPng(const core::GroundTruthGrid& grid, const std::string& path, int pixels_per_voxel) {
  const Eigen::Vector3i d = grid.dims();
  const int s = std::max(1, pixels_per_voxel);
  const int width = d.x() * s, height = d.y() * s;
  std::vector<uint8_t> rgb(static_cast<size_t>(width) * height * 3, 255);
  const std::vector<uint8_t> labels = topDownLabels(grid);
  for (int y = 0; y < d.y(); ++y)
    for (int x = 0; x < d.x(); ++x) {
      const std::array<uint8_t, 3> c = topDownColor(labels[static_cast<size_t>(y) * d.x() + x]);
      for (int py = 0; py < s; ++py)
        for (int px = 0; px < s; ++px) {
          // Image rows go down; world y goes up.
          const size_t i = (static_cast<size_t>(height - 1 - (y * s + py)) * width + x * s + px) * 3;
          std::copy(c.begin(), c.end(), rgb.begin() + i);
        }
    }
  const core::VoxelIndex start = core::voxelIndex(grid.start(), grid.voxelSize()) - grid.origin();
  const int cx = start.x() * s + s / 2, cy = height - 1 - (start.y() * s + s / 2);
  for (int k = -3 * s; k <= 3 * s; ++k)
    for (int t = -1; t <= 1; ++t)
      for (const auto& [px, py] : {std::pair{cx + k, cy + t}, std::pair{cx + t, cy + k}})
        if (px >= 0 && py >= 0 && px < width && py < height) {
          const size_t i = (static_cast<size_t>(py) * width + px) * 3;
          rgb[i] = 220, rgb[i + 1] = 20, rgb[i + 2] = 20;
        }
  core::writePngRgb(path, width, height, rgb);
}

}  // namespace scx::sim
