#pragma once
// The camera's room, for SSCNet's evaluation protocol: NYU labels every voxel outside the room the
// camera stands in 255, so Table II never counts the neighbouring rooms behind the walls, which one
// depth image cannot predict. The generated worlds have no room labels in their ground truth, but
// their structure makes the room recoverable from it: doorways and furniture end below the doors'
// height and ceilings start above it, so in the horizontal layer between the two only walls are
// occupied. The room is the free space of that layer 4-connected to the camera's column, plus the
// occupied cells (its walls) reached from it through at most `wall_cells` occupied cells, taken over
// the full height (floor and ceiling included).
#include <cstdint>
#include <vector>

#include <Eigen/Geometry>

#include "scx/core/ground_truth_grid.h"
#include "scx/core/sc_prediction.h"

namespace scx::learning {

struct CameraRoomOptions {
  double layer_height = 2.28;  // [m] between the highest doorway, window or furniture top and the lowest ceiling
  int wall_cells = 4;          // occupied cells crossed into the walls (the thickest wall: 0.2 m = 2.5 voxels)
};

// Per voxel of the volume placed for T_W_C (ScPrediction order): 1 in the camera's room, 0 outside.
// All ones when the camera's column is occupied in the layer (no room to flood).
std::vector<uint8_t> cameraRoomMask(const core::GroundTruthGrid& ground_truth, const core::ScVolumeOptions& volume,
                                    const Eigen::Isometry3d& T_W_C, const CameraRoomOptions& options = {});

}  // namespace scx::learning
