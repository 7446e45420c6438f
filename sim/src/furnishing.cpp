#include "furnishing.h"

#include <algorithm>
#include <cmath>
#include <functional>

#include "scx/core/semantic_class.h"

namespace scx::sim::detail {
namespace {

using core::SemanticClass;

constexpr double kWalkway = 0.7;      // [m] kept free between large pieces
constexpr double kDoorKeepOut = 1.0;  // [m] free depth in front of a doorway
constexpr double kWallGap = 0.03;     // [m] between furniture and the wall behind it
constexpr int kTries = 40;

uint8_t cls(SemanticClass c) { return static_cast<uint8_t>(c); }

// A local frame on the floor: x along `u`, y along `n` (into the room), z up. Rotations are
// multiples of 90 degrees, so boxes stay axis-aligned.
struct Frame {
  Eigen::Vector2d origin, u, n;
  Eigen::Vector2d toWorld(double x, double y) const { return origin + x * u + y * n; }
};

// Builds a piece in its own frame: footprint [0, width] x [0, depth].
class PieceBuilder {
 public:
  PieceBuilder(const Frame& f, World& w) : frame_(f), world_(w) {}
  void box(double x0, double y0, double z0, double x1, double y1, double z1, SemanticClass c) {
    const Eigen::Vector2d a = frame_.toWorld(x0, y0), b = frame_.toWorld(x1, y1);
    Box out;
    out.min = {std::min(a.x(), b.x()), std::min(a.y(), b.y()), z0};
    out.max = {std::max(a.x(), b.x()), std::max(a.y(), b.y()), z1};
    out.label = cls(c);
    world_.boxes.push_back(out);
  }
  void cylinder(double x, double y, double radius, double z0, double z1, SemanticClass c) {
    world_.cylinders.push_back({frame_.toWorld(x, y), radius, z0, z1, cls(c)});
  }
  // A builder for a sub-piece whose own frame starts at (x, y) of this one.
  PieceBuilder shifted(double x, double y) const {
    return PieceBuilder({frame_.toWorld(x, y), frame_.u, frame_.n}, world_);
  }
  // A builder for a sub-piece occupying [x, x + w] x [y, y + d] here, turned by 180 degrees.
  PieceBuilder turned(double x, double y, double w, double d) const {
    return PieceBuilder({frame_.toWorld(x + w, y + d), -frame_.u, -frame_.n}, world_);
  }

 private:
  Frame frame_;
  World& world_;
};

// Small objects (books, boxes, vases, bottles) on a surface [0,w] x [0,d] at height z.
void objectsOn(PieceBuilder& b, double w, double d, double z, core::Rng& rng, int max_count) {
  const int count = rng.uniformInt(0, max_count);
  double x = 0.05;
  for (int i = 0; i < count && x < w - 0.1; ++i) {
    const double size = rng.uniform(0.08, 0.3);
    if (x + size > w - 0.03) break;
    const double y = rng.uniform(0.03, std::max(0.04, d - size - 0.03));
    if (rng.bernoulli(0.4)) {
      const double r = 0.5 * std::min(size, 0.2);
      b.cylinder(x + r, y + r, r, z, z + rng.uniform(0.1, 0.35), SemanticClass::Objects);
    } else {
      b.box(x, y, z, x + size, y + std::min(size, d - y - 0.02), z + rng.uniform(0.05, 0.3), SemanticClass::Objects);
    }
    x += size + rng.uniform(0.05, 0.3);
  }
}

void tableWithLegs(PieceBuilder& b, double w, double d, double h, SemanticClass c) {
  constexpr double leg = 0.05, top = 0.04;
  b.box(0, 0, h - top, w, d, h, c);
  for (const double x : {0.0, w - leg})
    for (const double y : {0.0, d - leg}) b.box(x, y, 0, x + leg, y + leg, h - top, c);
}

// A chair facing +y of its frame (its back at y = 0).
void chair(PieceBuilder& b) {
  constexpr double s = 0.45, leg = 0.04;
  b.box(0, 0, 0.42, s, s, 0.47, SemanticClass::Chair);
  for (const double x : {0.0, s - leg})
    for (const double y : {0.0, s - leg}) b.box(x, y, 0, x + leg, y + leg, 0.42, SemanticClass::Chair);
  b.box(0, 0, 0.47, s, 0.05, 0.9, SemanticClass::Chair);
}

struct Piece {
  double width, depth;  // footprint in the piece's frame
  bool against_wall;
  std::function<void(PieceBuilder&, core::Rng&)> build;
};

Piece bed(core::Rng& rng) {
  const double w = rng.uniform(0.9, 1.8), l = 2.0;
  return {w, l, true, [w, l](PieceBuilder& b, core::Rng&) {
            b.box(0, 0, 0, w, l, 0.45, SemanticClass::Bed);
            b.box(0, 0, 0.45, w, 0.08, 1.0, SemanticClass::Bed);
          }};
}

Piece sofa(core::Rng& rng) {
  const double w = rng.uniform(1.6, 2.4), d = 0.9;
  return {w, d, true, [w, d](PieceBuilder& b, core::Rng&) {
            b.box(0, 0, 0, w, d, 0.42, SemanticClass::Sofa);
            b.box(0, 0, 0.42, w, 0.22, 0.85, SemanticClass::Sofa);
            b.box(0, 0.22, 0.42, 0.2, d, 0.62, SemanticClass::Sofa);
            b.box(w - 0.2, 0.22, 0.42, w, d, 0.62, SemanticClass::Sofa);
          }};
}

// A table with chairs on its long sides; the footprint includes the chairs (0.5 m each side).
Piece diningTable(core::Rng& rng) {
  const double w = rng.uniform(1.2, 1.8), d = rng.uniform(0.8, 1.0), h = rng.uniform(0.72, 0.76);
  const double depth = d + 1.0;
  return {w, depth, false, [=](PieceBuilder& b, core::Rng& r) {
            PieceBuilder table = b.shifted(0, 0.5);
            tableWithLegs(table, w, d, h, SemanticClass::Table);
            objectsOn(table, w, d, h, r, 3);
            const int per_side = w > 1.5 ? 2 : 1;
            for (int i = 0; i < per_side; ++i) {
              const double x = (i + 0.5) * w / per_side - 0.225;
              PieceBuilder near = b.shifted(x, 0);
              chair(near);
              PieceBuilder far = b.turned(x, depth - 0.45, 0.45, 0.45);
              chair(far);
            }
          }};
}

Piece tvStand(core::Rng& rng) {
  const double w = rng.uniform(1.0, 1.6), d = 0.45;
  return {w, d, true, [w, d](PieceBuilder& b, core::Rng&) {
            b.box(0, 0, 0, w, d, 0.5, SemanticClass::Furniture);
            b.box(0.45 * w, 0.15, 0.5, 0.55 * w, 0.3, 0.56, SemanticClass::Tvs);
            b.box(0.1 * w, 0.18, 0.56, 0.9 * w, 0.24, 0.56 + 0.5 * w, SemanticClass::Tvs);
          }};
}

Piece wardrobe(core::Rng& rng) {
  const double w = rng.uniform(0.9, 2.0), d = 0.6, h = rng.uniform(1.8, 2.2);
  return {w, d, true, [w, d, h](PieceBuilder& b, core::Rng&) { b.box(0, 0, 0, w, d, h, SemanticClass::Furniture); }};
}

Piece shelf(core::Rng& rng) {
  const double w = rng.uniform(0.8, 1.2), d = 0.32, h = rng.uniform(1.6, 2.0);
  return {w, d, true, [w, d, h](PieceBuilder& b, core::Rng& r) {
            constexpr double t = 0.03;
            b.box(0, 0, 0, t, d, h, SemanticClass::Furniture);
            b.box(w - t, 0, 0, w, d, h, SemanticClass::Furniture);
            b.box(t, 0, 0, w - t, t, h, SemanticClass::Furniture);
            const int boards = 5;
            for (int i = 0; i < boards; ++i) {
              const double z = i * (h - t) / (boards - 1);
              b.box(t, t, z, w - t, d, z + t, SemanticClass::Furniture);
              if (i + 1 < boards) objectsOn(b, w - 2 * t, d - t, z + t, r, 4);
            }
          }};
}

Piece dresser(core::Rng& rng) {
  const double w = rng.uniform(0.8, 1.4), d = 0.5, h = rng.uniform(0.75, 0.9);
  return {w, d, true, [w, d, h](PieceBuilder& b, core::Rng& r) {
            b.box(0, 0, 0, w, d, h, SemanticClass::Furniture);
            objectsOn(b, w, d, h, r, 3);
          }};
}

Piece counter(core::Rng& rng) {
  const double w = rng.uniform(1.8, 3.0), d = 0.6;
  return {w, d, true, [w, d](PieceBuilder& b, core::Rng& r) {
            b.box(0, 0, 0, w, d, 0.9, SemanticClass::Furniture);
            b.box(0, 0, 1.5, w, 0.35, 2.2, SemanticClass::Furniture);  // wall cabinets
            objectsOn(b, w, d, 0.9, r, 4);
          }};
}

// A desk against the wall with its chair in front, facing it.
Piece desk(core::Rng& rng) {
  const double w = rng.uniform(1.2, 1.6), d = 0.7;
  return {w, d + 0.55, true, [w, d](PieceBuilder& b, core::Rng& r) {
            tableWithLegs(b, w, d, 0.74, SemanticClass::Table);
            objectsOn(b, w, d, 0.74, r, 3);
            PieceBuilder seat = b.turned(0.5 * w - 0.225, d + 0.05, 0.45, 0.45);
            chair(seat);
          }};
}

Piece plant(core::Rng& rng) {
  const double r = rng.uniform(0.15, 0.25);
  return {2 * r, 2 * r, false, [r](PieceBuilder& b, core::Rng& g) {
            b.cylinder(r, r, 0.7 * r, 0, 0.35, SemanticClass::Objects);
            b.cylinder(r, r, r, 0.35, 0.35 + g.uniform(0.4, 0.9), SemanticClass::Objects);
          }};
}

std::vector<Piece> piecesFor(RoomType type, core::Rng& rng) {
  std::vector<Piece> p;
  switch (type) {
    case RoomType::Living:
      p = {sofa(rng), tvStand(rng), diningTable(rng), shelf(rng), plant(rng), dresser(rng)};
      break;
    case RoomType::Bedroom:
      p = {bed(rng), wardrobe(rng), dresser(rng), desk(rng), plant(rng)};
      break;
    case RoomType::Kitchen:
      p = {counter(rng), diningTable(rng), shelf(rng)};
      break;
    case RoomType::Bathroom:
      p = {dresser(rng), shelf(rng)};
      break;
    case RoomType::Office:
      p = {desk(rng), desk(rng), shelf(rng), shelf(rng), plant(rng)};
      break;
    case RoomType::Meeting:
      p = {diningTable(rng), tvStand(rng), shelf(rng), plant(rng)};
      break;
    case RoomType::Corridor:
      p = {plant(rng), shelf(rng)};
      break;
  }
  return p;
}

}  // namespace

std::vector<Rect> furnish(const FloorPlan& plan, double density, core::Rng& rng, World& world) {
  std::vector<Rect> placed;
  const double half_wall = 0.5 * plan.wall_thickness;
  for (const Room& room : plan.rooms) {
    const Rect inner{room.rect.x0 + half_wall, room.rect.y0 + half_wall, room.rect.x1 - half_wall,
                     room.rect.y1 - half_wall};
    std::vector<Rect> keep_out;
    for (const Door& door : plan.doors) {
      const double r = 0.5 * 1.2;
      keep_out.push_back(door.axis == 0 ? Rect{door.centre.x() - r, door.centre.y() - kDoorKeepOut, door.centre.x() + r,
                                               door.centre.y() + kDoorKeepOut}
                                        : Rect{door.centre.x() - kDoorKeepOut, door.centre.y() - r,
                                               door.centre.x() + kDoorKeepOut, door.centre.y() + r});
    }
    std::vector<Rect> in_room;
    double used_area = 0.0;
    std::vector<Piece> pieces = piecesFor(room.type, rng);
    const int wanted = std::max(1, static_cast<int>(std::lround(density * pieces.size())));
    for (int k = 0; k < wanted && k < static_cast<int>(pieces.size()); ++k) {
      const Piece& piece = pieces[k];
      for (int t = 0; t < kTries; ++t) {
        Frame f;
        if (piece.against_wall) {
          // Side 0..3: south, east, north, west wall; u runs along it, n points into the room.
          const int side = rng.uniformInt(0, 3);
          const double along = side % 2 == 0 ? inner.width() : inner.depth();
          if (along < piece.width + 0.1) continue;
          const double s = rng.uniform(0.05, along - piece.width - 0.05);
          switch (side) {
            case 0:
              f = {{inner.x0 + s, inner.y0 + kWallGap}, {1, 0}, {0, 1}};
              break;
            case 1:
              f = {{inner.x1 - kWallGap, inner.y0 + s}, {0, 1}, {-1, 0}};
              break;
            case 2:
              f = {{inner.x1 - s, inner.y1 - kWallGap}, {-1, 0}, {0, -1}};
              break;
            default:
              f = {{inner.x0 + kWallGap, inner.y1 - s}, {0, -1}, {1, 0}};
              break;
          }
        } else {
          const bool turned = rng.bernoulli(0.5);
          const double fw = turned ? piece.depth : piece.width, fd = turned ? piece.width : piece.depth;
          if (inner.width() < fw + 2 * kWalkway || inner.depth() < fd + 2 * kWalkway) continue;
          const Eigen::Vector2d o(rng.uniform(inner.x0 + kWalkway, inner.x1 - kWalkway - fw),
                                  rng.uniform(inner.y0 + kWalkway, inner.y1 - kWalkway - fd));
          f = turned ? Frame{o + Eigen::Vector2d(fw, 0), {0, 1}, {-1, 0}} : Frame{o, {1, 0}, {0, 1}};
        }
        const Eigen::Vector2d a = f.toWorld(0, 0), b = f.toWorld(piece.width, piece.depth);
        const Rect foot{std::min(a.x(), b.x()), std::min(a.y(), b.y()), std::max(a.x(), b.x()), std::max(a.y(), b.y())};
        if (!inner.contains(foot)) continue;
        if (used_area + foot.area() > 0.4 * inner.area()) break;
        const bool blocked =
            std::any_of(keep_out.begin(), keep_out.end(), [&](const Rect& r) { return r.overlaps(foot); }) ||
            std::any_of(in_room.begin(), in_room.end(),
                        [&](const Rect& r) { return r.grown(kWalkway).overlaps(foot); });
        if (blocked) continue;
        PieceBuilder builder(f, world);
        piece.build(builder, rng);
        in_room.push_back(foot);
        used_area += foot.area();
        break;
      }
    }
    placed.insert(placed.end(), in_room.begin(), in_room.end());
  }
  return placed;
}

}  // namespace scx::sim::detail
