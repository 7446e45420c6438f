#include "scx/core/options.h"

namespace scx::core {

std::string Range::problem(const std::string& unit) const {
  const bool no_max = max == kInf;
  if (min == -kInf && no_max) return "must be finite";
  if (min == 0.0 && no_max) return min_open ? "must be positive" : "must not be negative";
  const std::string suffix = unit.empty() ? "" : " " + unit;
  if (no_max) return (min_open ? "must exceed " : "must be at least ") + numberText(min) + suffix;
  return "must be in " + text() + suffix;
}

std::string Range::text() const {
  if (min == -kInf && max == kInf) return "";
  const std::string lo = min == -kInf ? "-inf" : numberText(min);
  const std::string hi = max == kInf ? "inf" : numberText(max);
  return std::string(min_open || min == -kInf ? "(" : "[") + lo + ", " + hi + (max_open || max == kInf ? ")" : "]");
}

std::string Range::suggestion() const {
  if (step <= 0.0 || !std::isfinite(min) || !std::isfinite(max)) return "";
  return numberText(min) + ":" + numberText(step) + ":" + numberText(max);
}

namespace detail {

std::string choiceText(const std::vector<std::string>& choices) {
  std::string out;
  for (const auto& c : choices) out += (out.empty() ? "" : " | ") + c;
  return out;
}

YAML::Node keyedValue(const std::string& key, const std::string& text, const std::string& path) {
  YAML::Node value;
  try {
    value = YAML::Load(text);
  } catch (const YAML::Exception&) {
    throw Error(keyPath(path, key) + ": cannot take the value '" + text + "'");
  }
  YAML::Node root(YAML::NodeType::Map);
  setKeyPath(root, key, value, keyPath(path, key));
  return root;
}

}  // namespace detail
}  // namespace scx::core
