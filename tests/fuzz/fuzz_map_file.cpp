// libFuzzer target: map files (maps/layer_file.h) of either measured layer kind, then a query that
// reads the loaded layer (the TSDF layer answers it from its ESDF).
#include "fuzz_input.h"
#include "scx/core/error.h"
#include "scx/maps/measured_layer_registry.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    scx::maps::MeasuredLayerOptions options;
    const auto layer = scx::maps::loadMeasuredLayer(scx::fuzz::checksummedInputFile("map.bin", data, size), options);
    layer->isSphereFree(Eigen::Vector3d(0.5, 0.5, 0.5), 0.3, false);
  } catch (const scx::Error&) {
  }
  return 0;
}
