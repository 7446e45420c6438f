#pragma once
// Reading YAML into Options structs. Each component's Options has
//   void read(ConfigNode node);               // reads the keys it knows, then node.finish()
//   void validate(const std::string& path) const;
// ConfigNode remembers which keys were read, so finish() can refuse an unknown or mistyped key by its
// full path ("planner.gain.kind: unknown value 'sc_gian'; expected one of exp, sc, ...").
// It also records every value read, the default where the key is absent: resolved() is the
// configuration in force, defaults included (what summary.json reports).
#include <memory>
#include <set>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <yaml-cpp/yaml.h>

#include "scx/core/error.h"

namespace scx::core {

// The paths errors name: "<path>.<key>" ("<key>" at the root) and "<list>[<i>]".
std::string keyPath(const std::string& path, const std::string& key);
std::string elementPath(const std::string& list, size_t i);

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
  // The YAML under `key` as given (null when absent), marked as read: for a section whose keys are
  // the user's own names, which the code that interprets it checks.
  YAML::Node raw(const std::string& key);
  // A sequence of mappings under `key`, one ConfigNode per element.
  std::vector<ConfigNode> children(const std::string& key);
  // Throws scx::Error naming the first key that was not read.
  void finish() const;
  // Every value get() read (given or default) and every child read, as YAML; at finish(), keys
  // read otherwise (through yaml()) are copied as given.
  const YAML::Node& resolved() const { return resolved_; }

  std::string pathOf(const std::string& key) const { return keyPath(path_, key); }
  const std::string& path() const { return path_; }
  const YAML::Node& yaml() const { return node_; }

 private:
  ConfigNode(YAML::Node node, std::string path, YAML::Node resolved);

  YAML::Node node_;
  std::string path_;
  std::set<std::string> read_;
  mutable YAML::Node resolved_;  // a mapping; shared with the parent's entry for this node
};

// Parses YAML text read from `file`; errors (malformed YAML, a duplicate or non-scalar key) name the
// file and the line.
YAML::Node parseYaml(const std::string& text, const std::string& file);
YAML::Node loadYamlFile(const std::string& path);
// Applies "a.b.c=value" (value parsed as YAML) to root, creating mappings as needed.
void applyOverride(YAML::Node& root, const std::string& assignment);
// Sets root[a][b][c] = value for the dotted key "a.b.c", creating mappings as needed; scx::Error
// "<context>: ..." for an empty key or a key below a value that is no mapping.
void setKeyPath(YAML::Node& root, const std::string& key, const YAML::Node& value, const std::string& context);

// Conversions used by ConfigNode::get; declared here so every Options type shares them.
void convert(const YAML::Node& n, const std::string& path, double& out);
void convert(const YAML::Node& n, const std::string& path, float& out);
void convert(const YAML::Node& n, const std::string& path, int& out);
void convert(const YAML::Node& n, const std::string& path, uint64_t& out);
void convert(const YAML::Node& n, const std::string& path, bool& out);
void convert(const YAML::Node& n, const std::string& path, std::string& out);
void convert(const YAML::Node& n, const std::string& path, Eigen::Vector2d& out);
void convert(const YAML::Node& n, const std::string& path, Eigen::Vector3i& out);
void convert(const YAML::Node& n, const std::string& path, Eigen::Vector3d& out);
void convert(const YAML::Node& n, const std::string& path, std::vector<double>& out);
void convert(const YAML::Node& n, const std::string& path, std::vector<int>& out);
void convert(const YAML::Node& n, const std::string& path, std::vector<std::string>& out);
// The shortest text that reads back as `v` ("2.5", "30", "1e+06").
std::string numberText(double v);
// The inverse, for resolved(): numbers in their shortest exact decimal form.
YAML::Node encode(double v);
YAML::Node encode(float v);
YAML::Node encode(int v);
YAML::Node encode(uint64_t v);
YAML::Node encode(bool v);
YAML::Node encode(const std::string& v);
YAML::Node encode(const Eigen::Vector2d& v);
YAML::Node encode(const Eigen::Vector3i& v);
YAML::Node encode(const Eigen::Vector3d& v);
YAML::Node encode(const std::vector<double>& v);
YAML::Node encode(const std::vector<int>& v);
YAML::Node encode(const std::vector<std::string>& v);

template <class T>
void ConfigNode::get(const std::string& key, T& value) {
  read_.insert(key);
  if (node_.IsMap() && node_[key]) convert(node_[key], pathOf(key), value);
  resolved_[key] = encode(value);
}

// Helpers for validate(): throw scx::Error "<path>: <problem>" unless the condition holds.
void require(bool condition, const std::string& path, const std::string& problem);
// "<path>: unknown value '<value>'; expected one of a, b" unless value is one of `allowed` (the
// message ConfigNode::getChoice gives while reading).
void requireChoice(const std::string& value, const std::vector<std::string>& allowed, const std::string& path);

}  // namespace scx::core
