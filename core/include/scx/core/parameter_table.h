#pragma once
// Numeric options declared once. An Options struct lists its numeric fields in one table of
// (name, field, inclusive range, step); reading them from YAML, validating them, listing them as
// name -> value and setting one by name (a planner's parameters(), `scx plan`, OMPL's declareParam
// with the range suggestion "min:step:max") all go through that table, so a new option is one line.
// Constraints between fields (one radius at least another) stay in the struct's validate().
#include <charconv>
#include <cmath>
#include <map>
#include <string>
#include <variant>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "scx/core/config.h"
#include "scx/core/error.h"

namespace scx::core {

template <class Options>
struct NumberParameter {
  const char* name;
  std::variant<double Options::*, int Options::*> field;
  double min;   // inclusive
  double max;   // inclusive
  double step;  // a sensible increment (OMPL's range suggestion)
};

template <class Options>
using ParameterTable = std::vector<NumberParameter<Options>>;

// The shortest text that reads back as `v` ("2.5", "30", "1e+06").
inline std::string numberText(double v) {
  char buffer[32];
  const auto end = std::to_chars(buffer, buffer + sizeof buffer, v).ptr;
  return std::string(buffer, end);
}
inline std::string numberText(int v) { return std::to_string(v); }

template <class Options>
double parameterValue(const NumberParameter<Options>& p, const Options& o) {
  return std::visit([&](auto field) { return static_cast<double>(o.*field); }, p.field);
}

template <class Options>
std::string rangeSuggestion(const NumberParameter<Options>& p) {
  return numberText(p.min) + ":" + numberText(p.step) + ":" + numberText(p.max);
}

// Reads every parameter present under `node` (the caller still calls node.finish()).
template <class Options>
void readParameters(const ParameterTable<Options>& table, ConfigNode& node, Options& o) {
  for (const auto& p : table) std::visit([&](auto field) { node.get(p.name, o.*field); }, p.field);
}

// Throws scx::Error "<path>.<name>: must be in [min, max]" for the first value out of its range.
template <class Options>
void validateParameters(const ParameterTable<Options>& table, const Options& o, const std::string& path) {
  for (const auto& p : table) {
    const double v = parameterValue(p, o);
    require(std::isfinite(v) && v >= p.min && v <= p.max, path + "." + p.name,
            "must be in [" + numberText(p.min) + ", " + numberText(p.max) + "], got " + numberText(v));
  }
}

template <class Options>
std::map<std::string, std::string> parameterValues(const ParameterTable<Options>& table, const Options& o) {
  std::map<std::string, std::string> out;
  for (const auto& p : table)
    std::visit([&](auto field) { out[p.name] = numberText(o.*field); }, p.field);
  return out;
}

// Sets the parameter `name` from `text` (parsed as a YAML scalar, as in a scenario file). Returns
// false when the table has no such name; a value of the wrong type is an scx::Error naming
// <path>.<name>. The caller validates the whole struct afterwards.
template <class Options>
bool setParameter(const ParameterTable<Options>& table, Options& o, const std::string& name, const std::string& text,
                  const std::string& path) {
  for (const auto& p : table) {
    if (name != p.name) continue;
    YAML::Node value;
    try {
      value = YAML::Load(text);
    } catch (const YAML::Exception&) {
      throw Error(path + "." + name + ": cannot take the value '" + text + "'");
    }
    std::visit([&](auto field) { convert(value, path + "." + name, o.*field); }, p.field);
    return true;
  }
  return false;
}

}  // namespace scx::core
