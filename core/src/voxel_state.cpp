#include "scx/core/voxel_state.h"

namespace scx::core {

const char* toString(VoxelState state) {
  switch (state) {
    case VoxelState::Occupied:
      return "occupied";
    case VoxelState::Free:
      return "free";
    case VoxelState::Unknown:
      break;
  }
  return "unknown";
}

const char* toString(Source source) {
  switch (source) {
    case Source::Measured:
      return "measured";
    case Source::Predicted:
      return "predicted";
    case Source::None:
      break;
  }
  return "none";
}

}  // namespace scx::core
