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

#include "scx/core/config.h"
#include "scx/sim/world.h"

namespace scx::sim {

struct GeneratorOptions {
  std::string preset = "none";         // none | paper_scale
  uint64_t seed = 0;
  std::string style = "apartment";     // apartment | office | flat
  Eigen::Vector2d size{12.0, 10.0};    // [m] footprint; from one room (~4 x 4) to ~20 x 15
  int min_rooms = 4;
  int max_rooms = 6;
  double min_room_side = 2.5;          // [m]
  double max_room_side = 8.0;          // [m]
  Eigen::Vector2d ceiling_height{2.4, 3.0};   // [m] range drawn per world
  Eigen::Vector2d wall_thickness{0.1, 0.2};   // [m] range drawn per world
  double door_width = 0.9;             // [m]
  double door_height = 2.1;            // [m]
  double furniture_density = 1.0;      // scales the number of furniture pieces per room
  double window_probability = 0.6;     // per exterior wall segment of a room

  static const std::vector<std::string>& styles();
  static const std::vector<std::string>& presets();
  // Sets the options of a preset (none changes nothing); throws scx::Error naming `path` for an unknown one.
  void applyPreset(const std::string& name, const std::string& path);
  void read(core::ConfigNode node);
  void validate(const std::string& path) const;
};

World generateWorld(const GeneratorOptions& options);

}  // namespace scx::sim
