#pragma once
// Reading YAML into Options structs. Each component's Options has
//   void read(ConfigNode node);               // reads the keys it knows, then node.finish()
//   void validate(const std::string& path) const;
// ConfigNode remembers which keys were read, so finish() can refuse an unknown or mistyped key by its
// full path ("planner.gain.kind: unknown value 'sc_gian'; expected one of exp, sc, ...").
#include <memory>
#include <set>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <yaml-cpp/yaml.h>

#include "scx/core/error.h"

namespace scx::core {

class ConfigNode {
 public:
  ConfigNode(YAML::Node node, std::string path);

  bool has(const std::string& key) const;
  // Reads `key` into value when present; a value of the wrong type is an error naming the path.
  template <class T>
  void get(const std::string& key, T& value);
  // Like get, but the value must be one of `allowed`.
  void getChoice(const std::string& key, std::string& value, const std::vector<std::string>& allowed);
  // The mapping under `key` (an empty one when absent).
  ConfigNode child(const std::string& key);
  // A sequence of mappings under `key`, one ConfigNode per element.
  std::vector<ConfigNode> children(const std::string& key);
  // Throws scx::Error naming the first key that was not read.
  void finish() const;

  std::string pathOf(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }
  const std::string& path() const { return path_; }
  const YAML::Node& yaml() const { return node_; }

 private:
  YAML::Node node_;
  std::string path_;
  std::set<std::string> read_;
};

// Parses YAML text read from `file`; errors (malformed YAML, a duplicate or non-scalar key) name the
// file and the line.
YAML::Node parseYaml(const std::string& text, const std::string& file);
YAML::Node loadYamlFile(const std::string& path);
// Applies "a.b.c=value" (value parsed as YAML) to root, creating mappings as needed.
void applyOverride(YAML::Node& root, const std::string& assignment);

// Conversions used by ConfigNode::get; declared here so every Options type shares them.
void convert(const YAML::Node& n, const std::string& path, double& out);
void convert(const YAML::Node& n, const std::string& path, float& out);
void convert(const YAML::Node& n, const std::string& path, int& out);
void convert(const YAML::Node& n, const std::string& path, uint64_t& out);
void convert(const YAML::Node& n, const std::string& path, bool& out);
void convert(const YAML::Node& n, const std::string& path, std::string& out);
void convert(const YAML::Node& n, const std::string& path, Eigen::Vector2d& out);
void convert(const YAML::Node& n, const std::string& path, Eigen::Vector3d& out);
void convert(const YAML::Node& n, const std::string& path, std::vector<double>& out);
void convert(const YAML::Node& n, const std::string& path, std::vector<std::string>& out);

template <class T>
void ConfigNode::get(const std::string& key, T& value) {
  read_.insert(key);
  if (!node_.IsMap() || !node_[key]) return;
  convert(node_[key], pathOf(key), value);
}

// Helpers for validate(): throw scx::Error "<path>: <problem>" unless the condition holds.
void require(bool condition, const std::string& path, const std::string& problem);

}  // namespace scx::core
