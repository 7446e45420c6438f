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
#include <string>

#include "scx/experiments/mission.h"

namespace scx::experiments {

void writeViewerOutputs(const Mission& mission, const std::string& dir);

// The gzip stream of `raw`, written atomically.
void writeGzipFile(const std::string& path, const std::vector<uint8_t>& raw);

}  // namespace scx::experiments
