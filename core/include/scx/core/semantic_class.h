#pragma once
// The NYU semantic classes of the paper's network (README, Architecture).
#include <array>
#include <cstdint>
#include <string>

namespace scx::core {

enum class SemanticClass : uint8_t {
  Empty = 0,
  Ceiling = 1,
  Floor = 2,
  Wall = 3,
  Window = 4,
  Chair = 5,
  Bed = 6,
  Sofa = 7,
  Table = 8,
  Tvs = 9,
  Furniture = 10,
  Objects = 11,
};

constexpr int kNumClasses = 12;
constexpr uint8_t kIgnoreLabel = 255;

// Lower-case name ("wall", "tvs", ...) of a class index 0..11.
const std::string& className(int label);
// Inverse of className; throws scx::Error naming `context` and the allowed names.
SemanticClass classFromName(const std::string& name, const std::string& context);
// Display colour (RGB) of a class index; 255 (ignore) is black.
std::array<uint8_t, 3> classColor(int label);

}  // namespace scx::core
