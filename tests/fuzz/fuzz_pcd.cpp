// libFuzzer target: PCD point clouds through the world loader, then their ground truth.
#include "fuzz_input.h"
#include "fuzz_world_limits.h"
#include "scx/core/error.h"
#include "scx/sim/ground_truth.h"
#include "scx/sim/world_loader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    const scx::sim::World world =
        scx::sim::loadWorldFile(scx::fuzz::inputFile("cloud.pcd", data, size), scx::fuzz::fuzzLimits());
    scx::sim::buildGroundTruth(world, 0.1);
  } catch (const scx::Error&) {
  }
  return 0;
}
