#pragma once
// Procedural indoor worlds, deterministic by seed: an apartment, a flat or an office floor of rooms
// joined by doors and corridors, closed exterior walls with window panes, furniture of the NYU
// classes placed with real clearances, small objects on surfaces, and a free start position.
//
// Styles: apartment (rooms tiling the footprint: living room, kitchen, bedrooms, bathroom), office
// (a corridor along the longer side, offices and meeting rooms on both sides), flat (the office's
// corridor with the apartment's rooms on both sides: a large flat, as the release's large_flat).
//
// Presets: named sets of these options, applied before the keys written beside them (which then
// override them). `paper_scale` is a world of the paper's scale (Sec. VI: SC-Explorer needs
// 8.5 min to C = 80 %; the paper gives no dimensions, the release's large_flat bounds its map to
// 30 x 20 m): a 24 x 16 m flat of 12 to 18 rooms (sides up to 6 m) along a corridor, with 1.5 times
// the furniture of the default rooms (the paper's simulated flats are fully furnished).
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "scx/core/options.h"
#include "scx/sim/world.h"

namespace scx::sim {

struct GeneratorOptions : core::Options<GeneratorOptions> {
  std::string preset = "none";
  uint64_t seed = 0;
  std::string style = "apartment";
  Eigen::Vector2d size{12.0, 10.0};  // from one room (~4 x 4) to ~20 x 15
  int min_rooms = 4;
  int max_rooms = 6;
  double min_room_side = 2.5;
  double max_room_side = 8.0;
  Eigen::Vector2d ceiling_height{2.4, 3.0};
  Eigen::Vector2d wall_thickness{0.1, 0.2};
  double door_width = 0.9;
  double door_height = 2.1;
  double furniture_density = 1.0;
  double window_probability = 0.6;

  static const std::vector<std::string>& styles();
  static const std::vector<std::string>& presets();
  // Sets the options of a preset (none changes nothing); throws scx::Error naming `path` for an unknown one.
  void applyPreset(const std::string& name, const std::string& path);
  template <class V>
  void fields(V& v) {
    using core::Range;
    v.preset(
        "preset", preset, presets(),
        [this](const std::string& name, const std::string& path) { applyPreset(name, path); },
        "a named set of the options below, which keys given beside it override");
    v.number("seed", seed, Range::nonNegative(), "", "the world's seed (also world.seed)");
    v.choice("style", style, styles(), "the floor plan's kind");
    v.value("size", size, "m", "footprint [x, y], each side in [min_room_side, 60]");
    v.number("min_rooms", min_rooms, Range::closed(1, 64), "", "fewest rooms");
    v.number("max_rooms", max_rooms, Range::closed(1, 64), "", "most rooms (at least min_rooms)");
    v.number("min_room_side", min_room_side, Range::atLeast(1.5), "m", "shortest room side");
    v.number("max_room_side", max_room_side, Range::positive(), "m", "longest room side (at least min_room_side)");
    v.value("ceiling_height", ceiling_height, "m", "[low, high] drawn per world, 2 <= low <= high <= 6");
    v.value("wall_thickness", wall_thickness, "m", "[low, high] drawn per world, 0.05 <= low <= high <= 0.5");
    v.number("door_width", door_width, Range::atLeast(0.6), "m", "at most min_room_side - 0.4");
    v.number("door_height", door_height, Range::atLeast(1.8), "m", "at most the lowest ceiling - 0.1");
    v.number("furniture_density", furniture_density, Range::closed(0, 2), "", "scales the furniture pieces per room");
    v.number("window_probability", window_probability, Range::closed(0, 1), "", "per exterior wall segment of a room");
  }
  void check(const std::string& path) const;
};

World generateWorld(const GeneratorOptions& options);

}  // namespace scx::sim
