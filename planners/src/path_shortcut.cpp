#include "path_shortcut.h"

namespace scx::planners {

std::vector<dynamics::Waypoint> shortcutPath(const std::vector<dynamics::Waypoint>& path,
                                             const CollisionChecker& checker) {
  if (path.size() < 3) return path;
  std::vector<dynamics::Waypoint> kept{path.front()};
  size_t i = 0;
  while (i + 1 < path.size()) {
    size_t j = path.size() - 1;
    while (j > i + 1 && !checker.isMotionValid(path[i].position, path[j].position)) --j;
    kept.push_back(path[j]);
    i = j;
  }
  return kept;
}

}  // namespace scx::planners
