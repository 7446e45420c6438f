// libFuzzer target: recordings (learning/recording.h): header, checksum and every field, then the
// first stored depth frames and predictions, whose blocks are decompressed when read.
#include <algorithm>

#include "fuzz_input.h"
#include "scx/core/error.h"
#include "scx/learning/recording.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    const auto recording = scx::learning::Recording::load(scx::fuzz::checksummedInputFile("run.scxrec", data, size));
    if (recording.header().depth_stored)
      for (size_t i = 0; i < std::min<size_t>(recording.frameCount(), 2); ++i) recording.depthFrame(i, nullptr);
    for (size_t i = 0; i < std::min<size_t>(recording.predictionCount(), 2); ++i) recording.prediction(i);
  } catch (const scx::Error&) {
  }
  return 0;
}
