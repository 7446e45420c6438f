// libFuzzer target: model files (learning/sc_network.h): header, checksum and every field before the
// parameters, as read without LibTorch.
#include "fuzz_input.h"
#include "model_file.h"
#include "scx/core/error.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    scx::learning::readModelFile(scx::fuzz::checksummedInputFile("model.scxnet", data, size));
  } catch (const scx::Error&) {
  }
  return 0;
}
