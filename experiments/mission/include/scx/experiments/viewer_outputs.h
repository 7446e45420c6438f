#pragma once
// The files a mission writes for the browser viewer (viewer/, `scx view`), beside those of
// mission_outputs.h. Each is one gzip stream of little-endian fields (the page inflates it with the
// browser's DecompressionStream):
//   viewer_sc.bin.gz     "SCXVSC01" | voxel_size (f64) | confidence levels (u32)
//                        | S (u32) | sample times (f64 x S) | events per sample (u32 x S)
//                        | N (u32) | SC voxel indices (i32 x 3N, each minus the previous one)
//                        | first measured sample (u32 x N, ~0 never)
//                        | E (u32) | event voxel (u32 x E, each minus the previous one of its sample,
//                        modulo 2^32) | event state (u8 x E) | event class (u8 x E)
//                        (ViewerRecord, viewer_record.h: the SC layer and what was measured, over time)
//   viewer_world.bin.gz  "SCXVMSH1" | V (u32) | vertices (f32 x 3V) | T (u32) | triangles (u32 x 3T)
//                        | per triangle (f32 x T): its class
//   viewer_mesh.bin.gz   the same layout, the final measured mesh (TSDF layers); per triangle: the
//                        time [s] its voxel was first measured, so that the page grows it over time
//   viewer_planner.bin.gz "SCXVPLN1" | K (u32), then per replanning step in time order
//                        (mission.record_planner; planners::PlanningData right after the step chose):
//                        time [s] (f64) | chosen candidate id (i32, -1 none) | N (u32)
//                        | per candidate (i32 x 3N): id, parent id (-1: root or no tree), cluster id (-1 none)
//                        | per candidate (f32 x 7N): x, y, z, yaw, gain, cost, utility
//                        | C (u32), per frontier cluster: id (i32) | centroid (f32 x 3) | V (u32)
//                        | its frontier voxels' centres (f32 x 3V)
//                        | L (u32) | the tour: candidate ids in visiting order (i32 x L)
// and, in the folder `scx view FILE.screc` makes of a recording (recording_view.h):
//   viewer_frames.bin.gz "SCXVFRM1" | F (u32) | width W (u32) | height H (u32) | max_range [m] (f32)
//                        | frame times [s] (f64 x F) | per frame, row-major: depth (u8 x W x H;
//                        0 no return, else round(255 d / max_range) clamped to 1..255)
//   viewer_completions.bin.gz "SCXVCMP1" | P (u32), then per completion in time order: time [s] (f64)
//                        | voxel size [m] (f64) | origin voxel index (i32 x 3) | dims (i32 x 3)
//                        | occupied bits (u8 x ceil(dims product / 8); voxel x fastest, then y, z;
//                        bit v % 8 of byte v / 8: predicted class not empty) | K (u32)
//                        | the class of each occupied voxel in that order (u8 x K)
#include <string>

#include "scx/experiments/mission.h"

namespace scx::experiments {

void writeViewerOutputs(const Mission& mission, const MissionResult& result, const std::string& dir);

// The gzip stream of `raw`, written atomically.
void writeGzipFile(const std::string& path, const std::vector<uint8_t>& raw);

}  // namespace scx::experiments
