#pragma once
// YAML trees as JSON, for the files scx writes (summary.json's config, sweep.json's report section).
#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

namespace scx::experiments {

// Scalars become numbers or booleans where they parse as such; whole numbers stay integers (seeds,
// counts), so that a config reads back as it was written.
nlohmann::json yamlToJson(const YAML::Node& node);

}  // namespace scx::experiments
