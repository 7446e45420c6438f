#pragma once
// Small world files written by the sim tests.
#include <string>

#include "scx/core/files.h"
#include "test_util.h"

namespace scx::test {

inline std::string writeWorldFile(const std::string& name, const std::string& text) {
  const std::string path = tempPath(name);
  core::writeTextAtomic(path, text);
  return path;
}

// A closed room whose interior is exactly [0, 4] x [0, 3] x [0, 2.5] m (walls 0.2 m thick centred on
// the rectangle [-0.1, 4.1] x [-0.1, 3.1], floor slab below z = 0, ceiling slab above 2.5 m).
inline const char* kClosedRoomYaml = R"(units: m
rooms:
  - min: [-0.1, -0.1]
    max: [4.1, 3.1]
    height: 2.5
    wall_thickness: 0.2
start: [2.0, 1.5, 1.2]
)";

// Two such rooms side by side, interiors [0, 3.9] and [4.1, 8] in x, split by a wall at x = 4 with
// one opening of the given kind.
inline std::string twoRoomsYaml(const std::string& opening_kind) {
  return R"(units: m
rooms:
  - min: [-0.1, -0.1]
    max: [8.1, 3.1]
    height: 2.5
    wall_thickness: 0.2
walls:
  - from: [4.0, 0.0]
    to: [4.0, 3.0]
    thickness: 0.2
    height: 2.5
    openings:
      - {kind: )" +
         opening_kind + R"(, from: 1.0, to: 1.9}
start: [2.0, 1.5, 1.2]
)";
}

}  // namespace scx::test
