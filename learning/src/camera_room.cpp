#include "scx/learning/camera_room.h"

#include <cmath>
#include <deque>

namespace scx::learning {

std::vector<uint8_t> cameraRoomMask(const core::GroundTruthGrid& gt, const core::ScVolumeOptions& volume,
                                    const Eigen::Isometry3d& T_W_C, const CameraRoomOptions& options) {
  const core::VoxelIndex camera = core::voxelIndex(T_W_C.translation(), gt.voxelSize());
  const int layer = static_cast<int>(std::floor(options.layer_height / gt.voxelSize()));
  const Eigen::Vector3i& dims = gt.dims();
  const core::VoxelIndex& o = gt.origin();
  auto cell = [&](int x, int y) { return core::VoxelIndex(x, y, layer); };
  // Room cells over the grid's footprint, indexed x + dims.x * y (grid-relative).
  std::vector<uint8_t> room(static_cast<size_t>(dims.x()) * dims.y(), 0);
  auto slot = [&](int x, int y) {
    return static_cast<size_t>(x - o.x()) + static_cast<size_t>(dims.x()) * (y - o.y());
  };
  auto inside = [&](int x, int y) { return gt.contains(cell(x, y)); };

  std::vector<uint8_t> mask(volume.voxelCount(), 1);
  if (!inside(camera.x(), camera.y()) || gt.occupied(cell(camera.x(), camera.y()))) return mask;

  // Free space of the layer, then `wall_cells` rings of occupied cells (8-connected: wall corners).
  std::deque<Eigen::Vector2i> frontier{Eigen::Vector2i(camera.x(), camera.y())};
  room[slot(camera.x(), camera.y())] = 1;
  std::vector<Eigen::Vector2i> walls;
  while (!frontier.empty()) {
    const Eigen::Vector2i c = frontier.front();
    frontier.pop_front();
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const int x = c.x() + dx, y = c.y() + dy;
        if ((dx == 0 && dy == 0) || !inside(x, y) || room[slot(x, y)]) continue;
        if (gt.occupied(cell(x, y))) {
          room[slot(x, y)] = 1;
          walls.emplace_back(x, y);
        } else if (dx == 0 || dy == 0) {
          room[slot(x, y)] = 1;
          frontier.emplace_back(x, y);
        }
      }
  }
  for (int ring = 1; ring < options.wall_cells; ++ring) {
    std::vector<Eigen::Vector2i> next;
    for (const Eigen::Vector2i& c : walls)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const int x = c.x() + dx, y = c.y() + dy;
          if (!inside(x, y) || room[slot(x, y)] || !gt.occupied(cell(x, y))) continue;
          room[slot(x, y)] = 1;
          next.emplace_back(x, y);
        }
    walls = std::move(next);
  }

  const core::VoxelIndex origin = volume.origin(T_W_C);
  size_t i = 0;
  for (int z = 0; z < volume.dims.z(); ++z)
    for (int y = 0; y < volume.dims.y(); ++y)
      for (int x = 0; x < volume.dims.x(); ++x, ++i) {
        const int wx = origin.x() + x, wy = origin.y() + y;
        mask[i] = inside(wx, wy) && room[slot(wx, wy)];
      }
  return mask;
}

}  // namespace scx::learning
