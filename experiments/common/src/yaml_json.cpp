#include "scx/experiments/yaml_json.h"

#include <cmath>
#include <cstdlib>
#include <string>

namespace scx::experiments {

nlohmann::json yamlToJson(const YAML::Node& node) {
  if (!node || node.IsNull()) return nullptr;
  if (node.IsMap()) {
    nlohmann::json j = nlohmann::json::object();
    for (const auto& kv : node) j[kv.first.Scalar()] = yamlToJson(kv.second);
    return j;
  }
  if (node.IsSequence()) {
    nlohmann::json j = nlohmann::json::array();
    for (const auto& e : node) j.push_back(yamlToJson(e));
    return j;
  }
  const std::string& s = node.Scalar();
  if (s == "true" || s == "false") return s == "true";
  char* end = nullptr;
  // Whole numbers stay integers (seeds, counts), so that the config reads back as it was written.
  const long long i = std::strtoll(s.c_str(), &end, 10);
  if (!s.empty() && *end == '\0') return i;
  const double v = std::strtod(s.c_str(), &end);
  if (!s.empty() && *end == '\0' && std::isfinite(v)) return v;
  return s;
}

}  // namespace scx::experiments
