#pragma once
// The voxel of the TSDF layer (voxblox's TsdfVoxel without colour): 8 bytes.
namespace scx::maps {

struct TsdfVoxel {
  float distance = 0.0f;  // [m] truncated signed distance, positive in front of surfaces
  float weight = 0.0f;    // 0 = never observed
};
static_assert(sizeof(TsdfVoxel) == 8, "TsdfVoxel must stay at 8 bytes");

}  // namespace scx::maps
