// libFuzzer target: PLY and OBJ meshes (a PLY by its first line, else OBJ) through the world loader
// and assimp, then their ground truth.
#include <cstring>

#include "fuzz_input.h"
#include "fuzz_world_limits.h"
#include "scx/core/error.h"
#include "scx/sim/ground_truth.h"
#include "scx/sim/world_loader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const bool ply = size >= 3 && std::memcmp(data, "ply", 3) == 0;
  try {
    const scx::sim::World world = scx::sim::loadWorldFile(
        scx::fuzz::inputFile(ply ? "mesh.ply" : "mesh.obj", data, size), scx::fuzz::fuzzLimits());
    scx::sim::buildGroundTruth(world, 0.1);
  } catch (const scx::Error&) {
  }
  return 0;
}
