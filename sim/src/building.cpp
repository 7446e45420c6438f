#include "scx/sim/building.h"

#include <algorithm>
#include <cmath>

#include "scx/core/error.h"
#include "scx/core/semantic_class.h"

namespace scx::sim {
namespace {

constexpr double kPaneThickness = 0.02;
constexpr double kDoorLeafThickness = 0.04;

uint8_t label(core::SemanticClass c) { return static_cast<uint8_t>(c); }

}  // namespace

void addWall(World& world, const Wall& wall, const std::string& context) {
  const Eigen::Vector2d d = wall.end - wall.start;
  const bool along_x = std::abs(d.y()) < 1e-9;
  if (!along_x && std::abs(d.x()) > 1e-9) throw Error(context + ": walls must be axis-aligned");
  if (d.norm() < 1e-9) throw Error(context + ": wall has zero length");
  if (!(wall.thickness > 0) || !(wall.height > 0)) throw Error(context + ": thickness and height must be positive");
  const int axis = along_x ? 0 : 1;  // the axis the wall runs along
  const int across = 1 - axis;
  const double lo = std::min(wall.start[axis], wall.end[axis]);
  const double length = std::abs(d[axis]);
  const double centre = wall.start[across];
  const double half = 0.5 * wall.thickness;

  // A box spanning [a, b] along the wall, [c0, c1] across it and [z0, z1] in height.
  auto box = [&](double a, double b, double c0, double c1, double z0, double z1, uint8_t cls) {
    if (b - a < 1e-9 || z1 - z0 < 1e-9) return;
    Box out;
    out.min[axis] = lo + a;
    out.max[axis] = lo + b;
    out.min[across] = c0;
    out.max[across] = c1;
    out.min.z() = wall.z_min + z0;
    out.max.z() = wall.z_min + z1;
    out.label = cls;
    world.boxes.push_back(out);
  };

  std::vector<Opening> openings = wall.openings;
  std::sort(openings.begin(), openings.end(), [](const Opening& a, const Opening& b) { return a.from < b.from; });
  // Walls are extended by half their thickness at both ends so that corners close.
  double cursor = -half;
  for (size_t i = 0; i < openings.size(); ++i) {
    const Opening& o = openings[i];
    const std::string where = context + ".openings[" + std::to_string(i) + "]";
    if (!(o.from >= 0 && o.to <= length + 1e-9 && o.from < o.to))
      throw Error(where + ": must lie within the wall (0.." + std::to_string(length) + " m)");
    if (!(o.bottom >= 0 && o.top > o.bottom && o.top <= wall.height + 1e-9))
      throw Error(where + ": needs 0 <= bottom < top <= wall height");
    if (o.from < cursor - 1e-9) throw Error(where + ": overlaps the previous opening");
    box(cursor, o.from, centre - half, centre + half, 0.0, wall.height, label(core::SemanticClass::Wall));
    if (o.bottom > 0) box(o.from, o.to, centre - half, centre + half, 0.0, o.bottom, label(core::SemanticClass::Wall));
    if (o.top < wall.height)
      box(o.from, o.to, centre - half, centre + half, o.top, wall.height, label(core::SemanticClass::Wall));
    if (o.kind == Opening::Kind::Window)
      box(o.from, o.to, centre - 0.5 * kPaneThickness, centre + 0.5 * kPaneThickness, o.bottom, o.top,
          label(core::SemanticClass::Window));
    if (o.kind == Opening::Kind::ClosedDoor)
      box(o.from, o.to, centre - 0.5 * kDoorLeafThickness, centre + 0.5 * kDoorLeafThickness, o.bottom, o.top,
          label(core::SemanticClass::Wall));
    cursor = o.to;
  }
  box(cursor, length + half, centre - half, centre + half, 0.0, wall.height, label(core::SemanticClass::Wall));
}

}  // namespace scx::sim
