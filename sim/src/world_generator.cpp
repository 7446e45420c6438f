#include "scx/sim/world_generator.h"

#include <algorithm>
#include <cmath>

#include "floor_plan.h"
#include "furnishing.h"
#include "scx/core/error.h"
#include "scx/core/semantic_class.h"

namespace scx::sim {
namespace {

constexpr double kSlabThickness = 0.1;   // [m] floor and ceiling slabs
constexpr double kStartClearance = 0.6;  // [m] from walls and furniture footprints
constexpr double kStartHeight = 1.2;     // [m]

Eigen::Vector3d chooseStart(const detail::FloorPlan& plan, const std::vector<detail::Rect>& furniture, core::Rng& rng) {
  const double margin = 0.5 * plan.wall_thickness + kStartClearance;
  // Rooms in order of size, so the MAV starts in a large room when one has space.
  std::vector<detail::Rect> rooms;
  for (const auto& room : plan.rooms) rooms.push_back(room.rect);
  std::stable_sort(rooms.begin(), rooms.end(), [](const auto& a, const auto& b) { return a.area() > b.area(); });
  for (const auto& r : rooms) {
    if (r.width() <= 2 * margin || r.depth() <= 2 * margin) continue;
    for (int attempt = 0; attempt < 200; ++attempt) {
      const Eigen::Vector2d p(rng.uniform(r.x0 + margin, r.x1 - margin), rng.uniform(r.y0 + margin, r.y1 - margin));
      const detail::Rect probe{p.x(), p.y(), p.x(), p.y()};
      const bool clear = std::none_of(furniture.begin(), furniture.end(), [&](const detail::Rect& f) {
        return f.grown(kStartClearance).overlaps(probe.grown(1e-6));
      });
      if (clear) return {p.x(), p.y(), std::min(kStartHeight, plan.height - 0.5)};
    }
  }
  throw Error("world generator: no free start position with " + std::to_string(kStartClearance) + " m clearance");
}

}  // namespace

const std::vector<std::string>& GeneratorOptions::styles() {
  static const std::vector<std::string> names{"apartment", "office", "flat"};
  return names;
}

const std::vector<std::string>& GeneratorOptions::presets() {
  static const std::vector<std::string> names{"none", "paper_scale"};
  return names;
}

void GeneratorOptions::applyPreset(const std::string& name, const std::string& path) {
  core::requireChoice(name, presets(), path);
  preset = name;
  if (name == "paper_scale") {
    style = "flat";
    size = {24.0, 16.0};
    min_rooms = 12;
    max_rooms = 18;
    max_room_side = 6.0;
    furniture_density = 1.5;
  }
}

void GeneratorOptions::check(const std::string& path) const {
  using core::require;
  require(max_room_side >= min_room_side, path + ".min_room_side", "needs 1.5 <= min_room_side <= max_room_side");
  require(size.x() >= min_room_side && size.y() >= min_room_side && size.x() <= 60 && size.y() <= 60, path + ".size",
          "each side must be in [min_room_side, 60] m");
  require(min_rooms >= 1 && max_rooms >= min_rooms && max_rooms <= 64, path + ".min_rooms",
          "needs 1 <= min_rooms <= max_rooms <= 64, got min_rooms " + std::to_string(min_rooms) + " and max_rooms " +
              std::to_string(max_rooms));
  require(ceiling_height.x() >= 2.0 && ceiling_height.y() >= ceiling_height.x() && ceiling_height.y() <= 6.0,
          path + ".ceiling_height", "needs 2 <= low <= high <= 6 m");
  require(wall_thickness.x() >= 0.05 && wall_thickness.y() >= wall_thickness.x() && wall_thickness.y() <= 0.5,
          path + ".wall_thickness", "needs 0.05 <= low <= high <= 0.5 m");
  require(door_width >= 0.6 && door_width <= min_room_side - 0.4, path + ".door_width",
          "must be in [0.6, min_room_side - 0.4] m");
  require(door_height >= 1.8 && door_height <= ceiling_height.x() - 0.1, path + ".door_height",
          "must be in [1.8, lowest ceiling - 0.1] m");
}

World generateWorld(const GeneratorOptions& options) {
  options.validate("world.generator");
  core::Rng rng(options.seed);
  core::Rng plan_rng = rng.split(), furniture_rng = rng.split(), start_rng = rng.split();
  const detail::FloorPlan plan = detail::makeFloorPlan(options, plan_rng);

  World world;
  world.name = options.style + "-seed-" + std::to_string(options.seed);
  const double m = 0.5 * plan.wall_thickness;
  const Eigen::Vector3d lo(-m, -m, 0.0), hi(options.size.x() + m, options.size.y() + m, plan.height);
  world.boxes.push_back({Eigen::Vector3d(lo.x(), lo.y(), -kSlabThickness), Eigen::Vector3d(hi.x(), hi.y(), 0.0),
                         static_cast<uint8_t>(core::SemanticClass::Floor)});
  world.boxes.push_back({Eigen::Vector3d(lo.x(), lo.y(), plan.height),
                         Eigen::Vector3d(hi.x(), hi.y(), plan.height + kSlabThickness),
                         static_cast<uint8_t>(core::SemanticClass::Ceiling)});
  for (size_t i = 0; i < plan.walls.size(); ++i) addWall(world, plan.walls[i], "generated wall " + std::to_string(i));
  const std::vector<detail::Rect> furniture = detail::furnish(plan, options.furniture_density, furniture_rng, world);
  world.start = chooseStart(plan, furniture, start_rng);
  return world;
}

}  // namespace scx::sim
