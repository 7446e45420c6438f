// libFuzzer target: scenario files as `scx explore` reads them (YAML, then every section's options).
#include <string>

#include "scx/core/config.h"
#include "scx/core/error.h"
#include "scx/experiments/scenario.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    const YAML::Node root =
        scx::core::parseYaml(std::string(reinterpret_cast<const char*>(data), size), "scenario.yaml");
    if (root.IsMap()) scx::experiments::Scenario::fromYaml(root);
  } catch (const scx::Error&) {
  }
  return 0;
}
