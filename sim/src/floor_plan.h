#pragma once
// The floor plan of a generated world: rooms tiling a rectangular footprint (binary space
// partition, with a corridor for offices and flats), the walls on their boundaries, doorways
// joining every room, and windows on exterior walls. Internal to the generator.
#include <string>
#include <vector>

#include <Eigen/Core>

#include "scx/core/rng.h"
#include "scx/sim/building.h"
#include "scx/sim/world_generator.h"

namespace scx::sim::detail {

struct Rect {
  double x0, y0, x1, y1;
  double width() const { return x1 - x0; }
  double depth() const { return y1 - y0; }
  double area() const { return width() * depth(); }
  bool overlaps(const Rect& o) const { return x0 < o.x1 && o.x0 < x1 && y0 < o.y1 && o.y0 < y1; }
  bool contains(const Rect& o) const { return o.x0 >= x0 && o.x1 <= x1 && o.y0 >= y0 && o.y1 <= y1; }
  Rect grown(double m) const { return {x0 - m, y0 - m, x1 + m, y1 + m}; }
};

enum class RoomType { Living, Bedroom, Kitchen, Bathroom, Office, Meeting, Corridor };

struct Door {
  Eigen::Vector2d centre;  // on the wall line
  int axis;                // the axis the wall runs along
};

struct Room {
  Rect rect;  // between wall centre lines
  RoomType type = RoomType::Living;
};

struct FloorPlan {
  std::vector<Room> rooms;
  std::vector<Wall> walls;
  std::vector<Door> doors;
  double height = 2.6;
  double wall_thickness = 0.15;
};

// Throws scx::Error when no connected plan fits the options.
FloorPlan makeFloorPlan(const GeneratorOptions& options, core::Rng& rng);

}  // namespace scx::sim::detail
