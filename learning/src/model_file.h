#pragma once
// The fields of a model file (layout in scx/learning/sc_network.h), read and written without LibTorch:
// what sc_network.cpp stores around the parameters, and what the file fuzzer parses.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "scx/learning/sc_network.h"

namespace scx::learning {

struct ModelFile {
  NetworkConfig config;
  InputConventions conventions;
  bool calibrated = false;
  std::array<double, core::kNumClasses> class_confidence{};
  double empty_logit_bias = 0.0;
  std::string training_note;
  std::vector<uint8_t> parameters;  // the module's torch::save archive
};

void writeModelFile(const ModelFile& model, const std::string& path);
// Throws scx::Error naming the file when it is missing, truncated, corrupted or foreign, or when a
// field is out of its range (the architecture, the input conventions, a confidence, the bias).
ModelFile readModelFile(const std::string& path);

}  // namespace scx::learning
