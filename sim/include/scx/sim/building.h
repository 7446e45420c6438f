#pragma once
// The structural vocabulary shared by the procedural generator and declarative YAML worlds: walls
// with openings (doorways, closed doors, windows) turned into solid boxes.
#include <string>
#include <vector>

#include <Eigen/Core>

#include "scx/sim/world.h"

namespace scx::sim {

struct Opening {
  enum class Kind { Doorway, ClosedDoor, Window };
  Kind kind = Kind::Doorway;
  double from = 0.0;  // [m] along the wall, from its start point
  double to = 0.0;
  double bottom = 0.0;  // [m] above the wall's base
  double top = 2.1;
};

// A straight wall of given thickness, centred on the segment start..end (axis-aligned).
struct Wall {
  Eigen::Vector2d start;
  Eigen::Vector2d end;
  double thickness = 0.15;
  double z_min = 0.0;
  double height = 2.6;
  std::vector<Opening> openings;
};

// Appends the wall's solid pieces (class wall), window panes (class window, a thin pane in the
// middle of the wall) and closed door leaves (class wall) to the world. Throws scx::Error naming
// `context` for a diagonal wall or an opening outside it.
void addWall(World& world, const Wall& wall, const std::string& context);

}  // namespace scx::sim
