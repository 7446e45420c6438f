#pragma once
// The state of a voxel in a map and where that state came from.
#include <cstdint>

namespace scx::core {

enum class VoxelState : uint8_t { Unknown = 0, Free = 1, Occupied = 2 };
enum class Source : uint8_t { None = 0, Measured = 1, Predicted = 2 };

const char* toString(VoxelState state);
const char* toString(Source source);

}  // namespace scx::core
