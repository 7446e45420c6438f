#include "floor_plan.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "scx/core/error.h"

namespace scx::sim::detail {
namespace {

constexpr double kDoorMargin = 0.15;    // [m] wall left on each side of a doorway
constexpr double kCorridorWidth = 1.8;  // [m] corridor of offices and flats
constexpr int kPlanAttempts = 64;

struct Segment {
  int axis;         // runs along x (0) or y (1)
  double coord;     // position across
  double from, to;  // extent along
  bool exterior;
};

// Splits rects until the count is reached and no side exceeds max_side.
std::vector<Rect> partition(Rect root, int count, const GeneratorOptions& o, core::Rng& rng,
                            std::vector<Segment>& splits) {
  std::vector<Rect> rects{root};
  while (true) {
    // The largest splittable rect; oversized ones are split even beyond the count.
    int pick = -1;
    bool oversized = false;
    for (size_t i = 0; i < rects.size(); ++i) {
      const Rect& r = rects[i];
      const bool can = std::max(r.width(), r.depth()) >= 2 * o.min_room_side;
      const bool big = std::max(r.width(), r.depth()) > o.max_room_side;
      if (!can) continue;
      if (big && !oversized) {
        pick = static_cast<int>(i);
        oversized = true;
      } else if (big == oversized && (pick < 0 || r.area() > rects[pick].area())) {
        pick = static_cast<int>(i);
      }
    }
    if (pick < 0 || (!oversized && static_cast<int>(rects.size()) >= count)) break;
    const Rect r = rects[pick];
    const bool split_x = r.width() >= r.depth();  // cut across the longer side
    const double length = split_x ? r.width() : r.depth();
    const double at = rng.uniform(o.min_room_side, length - o.min_room_side);
    Rect a = r, b = r;
    if (split_x) {
      a.x1 = b.x0 = r.x0 + at;
      splits.push_back({1, r.x0 + at, r.y0, r.y1, false});
    } else {
      a.y1 = b.y0 = r.y0 + at;
      splits.push_back({0, r.y0 + at, r.x0, r.x1, false});
    }
    rects[pick] = a;
    rects.push_back(b);
  }
  return rects;
}

// Interval shared by two rooms across a wall line, if they touch along one.
bool sharedBoundary(const Rect& a, const Rect& b, int& axis, double& coord, double& from, double& to) {
  constexpr double eps = 1e-6;
  if (std::abs(a.x1 - b.x0) < eps || std::abs(b.x1 - a.x0) < eps) {
    axis = 1;
    coord = std::abs(a.x1 - b.x0) < eps ? a.x1 : a.x0;
    from = std::max(a.y0, b.y0);
    to = std::min(a.y1, b.y1);
    return to > from;
  }
  if (std::abs(a.y1 - b.y0) < eps || std::abs(b.y1 - a.y0) < eps) {
    axis = 0;
    coord = std::abs(a.y1 - b.y0) < eps ? a.y1 : a.y0;
    from = std::max(a.x0, b.x0);
    to = std::min(a.x1, b.x1);
    return to > from;
  }
  return false;
}

int findRoot(std::vector<int>& parent, int i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}

struct PlannedOpening {
  Segment on;
  Opening opening;  // from/to in world coordinates along the segment axis
};

void assignRoomTypes(std::vector<Room>& rooms, const GeneratorOptions& o, core::Rng& rng) {
  std::vector<size_t> order(rooms.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t a, size_t b) { return rooms[a].rect.area() > rooms[b].rect.area(); });
  for (size_t k = 0; k < order.size(); ++k) {
    Room& room = rooms[order[k]];
    if (room.type == RoomType::Corridor) continue;
    if (o.style == "office") {
      room.type = (k == 0 || rng.bernoulli(0.25)) ? RoomType::Meeting : RoomType::Office;
    } else if (k == 0) {
      room.type = RoomType::Living;
    } else if (k + 1 == order.size() && room.rect.area() < 9.0 && order.size() > 2) {
      room.type = RoomType::Bathroom;
    } else if (k == 1 && order.size() > 3) {
      room.type = RoomType::Kitchen;
    } else {
      room.type = RoomType::Bedroom;
    }
  }
}

bool tryPlan(const GeneratorOptions& o, core::Rng& rng, FloorPlan& plan) {
  plan = FloorPlan{};
  plan.height = rng.uniform(o.ceiling_height.x(), o.ceiling_height.y());
  plan.wall_thickness = rng.uniform(o.wall_thickness.x(), o.wall_thickness.y());
  const int count = o.min_rooms + rng.uniformInt(0, o.max_rooms - o.min_rooms);
  const Rect footprint{0.0, 0.0, o.size.x(), o.size.y()};

  std::vector<Segment> segments = {{0, 0.0, 0.0, o.size.x(), true},
                                   {0, o.size.y(), 0.0, o.size.x(), true},
                                   {1, 0.0, 0.0, o.size.y(), true},
                                   {1, o.size.x(), 0.0, o.size.y(), true}};
  std::vector<Rect> rects;
  const bool corridor =
      o.style != "apartment" && count >= 3 && std::min(o.size.x(), o.size.y()) >= 2 * o.min_room_side + kCorridorWidth;
  if (corridor) {
    // A corridor along the longer axis, rooms on both sides.
    const bool along_x = o.size.x() >= o.size.y();
    const double across = along_x ? o.size.y() : o.size.x();
    const double c0 = rng.uniform(o.min_room_side, across - o.min_room_side - kCorridorWidth);
    const double c1 = c0 + kCorridorWidth;
    Rect side_a = footprint, hall = footprint, side_b = footprint;
    if (along_x) {
      side_a.y1 = hall.y0 = c0;
      hall.y1 = side_b.y0 = c1;
    } else {
      side_a.x1 = hall.x0 = c0;
      hall.x1 = side_b.x0 = c1;
    }
    const int axis = along_x ? 0 : 1;
    const double length = along_x ? o.size.x() : o.size.y();
    segments.push_back({axis, c0, 0.0, length, false});
    segments.push_back({axis, c1, 0.0, length, false});
    const int rooms_a = (count - 1) / 2, rooms_b = count - 1 - rooms_a;
    for (const Rect& r : partition(side_a, rooms_a, o, rng, segments)) rects.push_back(r);
    for (const Rect& r : partition(side_b, rooms_b, o, rng, segments)) rects.push_back(r);
    plan.rooms.push_back({hall, RoomType::Corridor});
  } else {
    rects = partition(footprint, count, o, rng, segments);
  }
  for (const Rect& r : rects) plan.rooms.push_back({r, RoomType::Living});
  assignRoomTypes(plan.rooms, o, rng);

  // Doorways: a random spanning tree over rooms that share enough wall, plus a few extra loops.
  const double need = o.door_width + 2 * kDoorMargin;
  struct Candidate {
    int a, b, axis;
    double coord, from, to;
  };
  std::vector<Candidate> candidates;
  for (int a = 0; a < static_cast<int>(plan.rooms.size()); ++a)
    for (int b = a + 1; b < static_cast<int>(plan.rooms.size()); ++b) {
      Candidate c{a, b, 0, 0, 0, 0};
      if (sharedBoundary(plan.rooms[a].rect, plan.rooms[b].rect, c.axis, c.coord, c.from, c.to) &&
          c.to - c.from >= need)
        candidates.push_back(c);
    }
  for (size_t i = candidates.size(); i > 1; --i)
    std::swap(candidates[i - 1], candidates[rng.uniformInt(0, static_cast<int>(i) - 1)]);
  std::vector<int> parent(plan.rooms.size());
  std::iota(parent.begin(), parent.end(), 0);
  std::vector<PlannedOpening> openings;
  for (const Candidate& c : candidates) {
    const int ra = findRoot(parent, c.a), rb = findRoot(parent, c.b);
    if (ra == rb && !rng.bernoulli(0.25)) continue;
    parent[ra] = rb;
    const double centre =
        rng.uniform(c.from + kDoorMargin + 0.5 * o.door_width, c.to - kDoorMargin - 0.5 * o.door_width);
    Opening door{Opening::Kind::Doorway, centre - 0.5 * o.door_width, centre + 0.5 * o.door_width, 0.0,
                 std::min(o.door_height, plan.height - 0.1)};
    openings.push_back({{c.axis, c.coord, c.from, c.to, false}, door});
    Eigen::Vector2d p = c.axis == 0 ? Eigen::Vector2d(centre, c.coord) : Eigen::Vector2d(c.coord, centre);
    plan.doors.push_back({p, c.axis});
  }
  for (size_t i = 0; i < plan.rooms.size(); ++i)
    if (findRoot(parent, static_cast<int>(i)) != findRoot(parent, 0)) return false;

  // Windows on exterior sides of rooms (not of corridors).
  for (const Room& room : plan.rooms) {
    if (room.type == RoomType::Corridor) continue;
    const Rect& r = room.rect;
    const Segment sides[4] = {{0, r.y0, r.x0, r.x1, r.y0 == 0.0},
                              {0, r.y1, r.x0, r.x1, r.y1 == o.size.y()},
                              {1, r.x0, r.y0, r.y1, r.x0 == 0.0},
                              {1, r.x1, r.y0, r.y1, r.x1 == o.size.x()}};
    for (const Segment& s : sides) {
      if (!s.exterior || !rng.bernoulli(o.window_probability)) continue;
      const double length = s.to - s.from;
      const double width = std::min(rng.uniform(0.8, 1.6), length - 1.0);
      if (width < 0.6) continue;
      const double centre = rng.uniform(s.from + 0.5 + 0.5 * width, s.to - 0.5 - 0.5 * width);
      const double sill = rng.uniform(0.8, 1.0);
      const double top = std::min(rng.uniform(2.0, 2.2), plan.height - 0.2);
      openings.push_back({s, {Opening::Kind::Window, centre - 0.5 * width, centre + 0.5 * width, sill, top}});
    }
  }

  // Each wall segment with the openings that lie on it.
  for (const Segment& s : segments) {
    Wall wall;
    wall.start = s.axis == 0 ? Eigen::Vector2d(s.from, s.coord) : Eigen::Vector2d(s.coord, s.from);
    wall.end = s.axis == 0 ? Eigen::Vector2d(s.to, s.coord) : Eigen::Vector2d(s.coord, s.to);
    wall.thickness = plan.wall_thickness;
    wall.height = plan.height;
    for (const PlannedOpening& p : openings)
      if (p.on.axis == s.axis && std::abs(p.on.coord - s.coord) < 1e-6 && p.opening.from >= s.from - 1e-6 &&
          p.opening.to <= s.to + 1e-6) {
        Opening local = p.opening;
        local.from -= s.from;
        local.to -= s.from;
        wall.openings.push_back(local);
      }
    plan.walls.push_back(wall);
  }
  return true;
}

}  // namespace

FloorPlan makeFloorPlan(const GeneratorOptions& options, core::Rng& rng) {
  FloorPlan plan;
  for (int attempt = 0; attempt < kPlanAttempts; ++attempt)
    if (tryPlan(options, rng, plan)) return plan;
  throw Error("world generator: no connected floor plan of " + std::to_string(options.size.x()) + " x " +
              std::to_string(options.size.y()) + " m fits the room and door sizes");
}

}  // namespace scx::sim::detail
