#pragma once
// Procedural indoor worlds, deterministic by seed: an apartment or office floor of rooms joined by
// doors and corridors, closed exterior walls with window panes, furniture of the NYU classes placed
// with real clearances, small objects on surfaces, and a free start position.
#include <cstdint>
#include <string>

#include <Eigen/Core>

#include "scx/core/config.h"
#include "scx/sim/world.h"

namespace scx::sim {

struct GeneratorOptions {
  uint64_t seed = 0;
  std::string style = "apartment";     // apartment | office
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

  void read(core::ConfigNode node);
  void validate(const std::string& path) const;
};

World generateWorld(const GeneratorOptions& options);

}  // namespace scx::sim
