#include "scx/core/config.h"

#include <algorithm>
#include <charconv>
#include <fstream>
#include <set>

#include "scx/core/files.h"

namespace scx::core {
namespace {

std::string describe(const YAML::Node& n) {
  if (n.IsScalar()) return "'" + n.Scalar() + "'";
  if (n.IsSequence()) return "a list";
  if (n.IsMap()) return "a mapping";
  return "nothing";
}

template <class T>
T scalarAs(const YAML::Node& n, const std::string& path, const char* what) {
  if (!n.IsScalar()) throw Error(path + ": expected " + what + ", got " + describe(n));
  try {
    return n.as<T>();
  } catch (const YAML::Exception&) {
    throw Error(path + ": expected " + what + ", got " + describe(n));
  }
}

}  // namespace

ConfigNode::ConfigNode(YAML::Node node, std::string path)
    : ConfigNode(std::move(node), std::move(path), YAML::Node(YAML::NodeType::Map)) {}

ConfigNode::ConfigNode(YAML::Node node, std::string path, YAML::Node resolved)
    : node_(node), path_(std::move(path)), resolved_(resolved) {
  if (node_ && !node_.IsNull() && !node_.IsMap())
    throw Error((path_.empty() ? std::string("config") : path_) + ": expected a mapping, got " + describe(node_));
}

bool ConfigNode::has(const std::string& key) const { return node_.IsMap() && node_[key]; }

void ConfigNode::getChoice(const std::string& key, std::string& value, const std::vector<std::string>& allowed) {
  std::string v = value;
  get(key, v);
  requireChoice(v, allowed, pathOf(key));
  value = v;
}

YAML::Node ConfigNode::raw(const std::string& key) {
  read_.insert(key);
  if (!has(key)) return YAML::Node();
  resolved_[key] = YAML::Clone(node_[key]);
  return node_[key];
}

ConfigNode ConfigNode::child(const std::string& key) {
  read_.insert(key);
  YAML::Node resolved(YAML::NodeType::Map);
  resolved_[key] = resolved;
  if (!has(key)) return ConfigNode(YAML::Node(), pathOf(key), resolved);
  return ConfigNode(node_[key], pathOf(key), resolved);
}

std::vector<ConfigNode> ConfigNode::children(const std::string& key) {
  read_.insert(key);
  std::vector<ConfigNode> out;
  if (!has(key)) return out;
  const YAML::Node seq = node_[key];
  if (!seq.IsSequence()) throw Error(pathOf(key) + ": expected a list, got " + describe(seq));
  YAML::Node resolved(YAML::NodeType::Sequence);
  resolved_[key] = resolved;
  for (size_t i = 0; i < seq.size(); ++i) {
    YAML::Node element(YAML::NodeType::Map);
    resolved.push_back(element);
    out.push_back(ConfigNode(seq[i], elementPath(pathOf(key), i), element));
  }
  return out;
}

void ConfigNode::finish() const {
  if (!node_.IsMap()) return;
  for (const auto& kv : node_) {
    const std::string key = kv.first.Scalar();
    if (!read_.count(key)) throw Error(pathOf(key) + ": unknown key");
    // A key read by has() and yaml(), or a child whose keys were (sweep.cpp's report), as given.
    const YAML::Node recorded = static_cast<const YAML::Node&>(resolved_)[key];
    if (!recorded || (recorded.IsMap() && recorded.size() == 0)) resolved_[key] = YAML::Clone(kv.second);
  }
}

namespace {

// yaml-cpp keeps both of two equal keys and every lookup finds the first, while a re-emitted copy of
// the tree (summary.json) may show the other: a duplicate would make the recorded config lie.
// Configs are a few levels deep; the bound also stops an alias that refers to its own ancestor.
constexpr int kMaxYamlDepth = 64;

void refuseDuplicateKeys(const YAML::Node& node, const std::string& file, const std::string& path, int depth = 0) {
  if (depth > kMaxYamlDepth)
    throw Error(file + ":" + std::to_string(node.Mark().line + 1) + ": nested deeper than " +
                std::to_string(kMaxYamlDepth) + " levels");
  if (node.IsSequence())
    for (size_t i = 0; i < node.size(); ++i) refuseDuplicateKeys(node[i], file, elementPath(path, i), depth + 1);
  if (!node.IsMap()) return;
  std::set<std::string> seen;
  for (const auto& kv : node) {
    const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : std::string();
    const std::string at = keyPath(path, key);
    if (!kv.first.IsScalar())
      throw Error(file + ":" + std::to_string(kv.first.Mark().line + 1) + ": " + (path.empty() ? "a" : path + ": a") +
                  " key must be a plain scalar");
    if (!seen.insert(key).second)
      throw Error(file + ":" + std::to_string(kv.first.Mark().line + 1) + ": " + at + ": duplicate key");
    refuseDuplicateKeys(kv.second, file, at, depth + 1);
  }
}

}  // namespace

YAML::Node parseYaml(const std::string& text, const std::string& file) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw Error(file + ":" + std::to_string(e.mark.line + 1) + ": malformed YAML: " + e.msg);
  }
  refuseDuplicateKeys(root, file, "");
  return root;
}

YAML::Node loadYamlFile(const std::string& path) { return parseYaml(readText(path), path); }

namespace {

YAML::Node parseValue(const std::string& text, const std::string& assignment) {
  try {
    return YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw Error("--set " + assignment + ": malformed value: " + e.msg);
  }
}

void setPath(YAML::Node node, const std::vector<std::string>& keys, size_t i, const YAML::Node& value,
             const std::string& context) {
  if (node.IsDefined() && !node.IsNull() && !node.IsMap())
    throw Error(context + ": '" + keys[i - 1] + "' is not a mapping");
  if (i + 1 == keys.size()) {
    node[keys[i]] = value;
    return;
  }
  YAML::Node next = node[keys[i]];
  if (!next.IsDefined() || next.IsNull()) {
    node[keys[i]] = YAML::Node(YAML::NodeType::Map);
    next = node[keys[i]];
  }
  setPath(next, keys, i + 1, value, context);
}

}  // namespace

std::string keyPath(const std::string& path, const std::string& key) { return path.empty() ? key : path + "." + key; }

std::string elementPath(const std::string& list, size_t i) { return list + "[" + std::to_string(i) + "]"; }

void setKeyPath(YAML::Node& root, const std::string& key, const YAML::Node& value, const std::string& context) {
  std::vector<std::string> keys;
  size_t start = 0;
  while (true) {
    const auto dot = key.find('.', start);
    keys.push_back(key.substr(start, dot - start));
    if (keys.back().empty()) throw Error(context + ": empty key in '" + key + "'");
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  if (!root.IsDefined() || root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
  setPath(root, keys, 0, value, context);
}

void applyOverride(YAML::Node& root, const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) throw Error("--set " + assignment + ": expected key.path=value");
  const std::string path = assignment.substr(0, eq);
  std::string text = assignment.substr(eq + 1);
  // "x,y,z" without brackets is a list, for --set world.start=1,2,1.2 ({...} stays a mapping)
  if (text.find(',') != std::string::npos && text.front() != '[' && text.front() != '{') text = "[" + text + "]";
  setKeyPath(root, path, parseValue(text, assignment), "--set " + assignment);
}

void convert(const YAML::Node& n, const std::string& path, double& out) { out = scalarAs<double>(n, path, "a number"); }
void convert(const YAML::Node& n, const std::string& path, float& out) { out = scalarAs<float>(n, path, "a number"); }
void convert(const YAML::Node& n, const std::string& path, int& out) { out = scalarAs<int>(n, path, "an integer"); }
void convert(const YAML::Node& n, const std::string& path, uint64_t& out) {
  out = scalarAs<uint64_t>(n, path, "a non-negative integer");
}
void convert(const YAML::Node& n, const std::string& path, bool& out) {
  out = scalarAs<bool>(n, path, "true or false");
}
void convert(const YAML::Node& n, const std::string& path, std::string& out) {
  out = scalarAs<std::string>(n, path, "a string");
}
void convert(const YAML::Node& n, const std::string& path, std::vector<double>& out) {
  if (!n.IsSequence()) throw Error(path + ": expected a list of numbers, got " + describe(n));
  out.clear();
  for (size_t i = 0; i < n.size(); ++i) out.push_back(scalarAs<double>(n[i], elementPath(path, i), "a number"));
}
void convert(const YAML::Node& n, const std::string& path, std::vector<int>& out) {
  if (!n.IsSequence()) throw Error(path + ": expected a list of integers, got " + describe(n));
  out.clear();
  for (size_t i = 0; i < n.size(); ++i) out.push_back(scalarAs<int>(n[i], elementPath(path, i), "an integer"));
}
void convert(const YAML::Node& n, const std::string& path, std::vector<std::string>& out) {
  if (!n.IsSequence()) throw Error(path + ": expected a list of strings, got " + describe(n));
  out.clear();
  for (size_t i = 0; i < n.size(); ++i) out.push_back(scalarAs<std::string>(n[i], elementPath(path, i), "a string"));
}
void convert(const YAML::Node& n, const std::string& path, Eigen::Vector2d& out) {
  std::vector<double> v;
  convert(n, path, v);
  if (v.size() != 2) throw Error(path + ": expected 2 numbers, got " + std::to_string(v.size()));
  out = {v[0], v[1]};
}
void convert(const YAML::Node& n, const std::string& path, Eigen::Vector3i& out) {
  if (!n.IsSequence() || n.size() != 3) throw Error(path + ": expected 3 integers, got " + describe(n));
  for (int k = 0; k < 3; ++k) out[k] = scalarAs<int>(n[k], elementPath(path, static_cast<size_t>(k)), "an integer");
}
void convert(const YAML::Node& n, const std::string& path, Eigen::Vector3d& out) {
  std::vector<double> v;
  convert(n, path, v);
  if (v.size() != 3) throw Error(path + ": expected 3 numbers, got " + std::to_string(v.size()));
  out = {v[0], v[1], v[2]};
}

namespace {

template <class T>
std::string shortest(T v) {
  char buffer[64];
  const auto r = std::to_chars(buffer, buffer + sizeof buffer, v);
  return std::string(buffer, r.ptr);
}

template <class V>
YAML::Node encodeList(const V& v) {
  YAML::Node n(YAML::NodeType::Sequence);
  for (const auto& e : v) n.push_back(encode(e));
  n.SetStyle(YAML::EmitterStyle::Flow);
  return n;
}

}  // namespace

std::string numberText(double v) { return shortest(v); }

YAML::Node encode(double v) { return YAML::Node(shortest(v)); }
YAML::Node encode(float v) { return YAML::Node(shortest(v)); }
YAML::Node encode(int v) { return YAML::Node(std::to_string(v)); }
YAML::Node encode(uint64_t v) { return YAML::Node(std::to_string(v)); }
YAML::Node encode(bool v) { return YAML::Node(v ? "true" : "false"); }
YAML::Node encode(const std::string& v) { return YAML::Node(v); }
YAML::Node encode(const Eigen::Vector2d& v) { return encodeList(std::vector<double>{v.x(), v.y()}); }
YAML::Node encode(const Eigen::Vector3i& v) { return encodeList(std::vector<int>{v.x(), v.y(), v.z()}); }
YAML::Node encode(const Eigen::Vector3d& v) { return encodeList(std::vector<double>{v.x(), v.y(), v.z()}); }
YAML::Node encode(const std::vector<double>& v) { return encodeList(v); }
YAML::Node encode(const std::vector<int>& v) { return encodeList(v); }
YAML::Node encode(const std::vector<std::string>& v) { return encodeList(v); }

void require(bool condition, const std::string& path, const std::string& problem) {
  if (!condition) throw Error(path + ": " + problem);
}

void requireChoice(const std::string& value, const std::vector<std::string>& allowed, const std::string& path) {
  if (std::find(allowed.begin(), allowed.end(), value) != allowed.end()) return;
  std::string list;
  for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
  throw Error(path + ": unknown value '" + value + "'; expected one of " + list);
}

}  // namespace scx::core
