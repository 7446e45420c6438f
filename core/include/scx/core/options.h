#pragma once
// Options declared once. An options struct derives from core::Options<Self> and lists its fields, in
// the order they are read, in one member template:
//
//   struct CollisionOptions : core::Options<CollisionOptions> {
//     std::string mode = "conservative";
//     double radius = kCollisionRadius;
//     template <class V> void fields(V& v) {
//       v.choice("mode", mode, collisionModes(), "what the robot may fly through");
//       v.number("radius", radius, core::Range::positive(), "m", "the robot's sphere");
//       v.section("ray_casting", ray_casting);
//     }
//     void check(const std::string& path) const;  // optional: rules between fields
//   };
//
// Reading from YAML (read), validation (validate: each field's range or choices, then check), the
// resolved configuration (ConfigNode::resolved, summary.json's `config`), the listing of every key
// with its default, range, unit and description (describeOptions, `scx config --keys`), setting one field
// by name (setOption: a planner's setParameter) and OMPL's declareParam all walk that one list, so a
// new option is one line and its default is its member initialiser.
//
// A visitor V offers:
//   number(name, field, range, unit, doc)       double, float, int or uint64_t within `range`
//   degrees(name, field, range, doc)            an angle kept in radians, written in degrees (range too)
//   flag(name, field, doc)                      bool
//   text(name, field, doc)                      a free string (a file, a name)
//   choice(name, field, choices, doc)           a string, one of `choices`
//   preset(name, field, choices, apply, doc)    a choice that, when given, sets other fields first:
//                                               apply(value, path) runs before the later keys are read
//   value(name, field, unit, doc)               a vector or list, checked (if at all) in check()
//   optional(name, field, range, unit, doc)     a std::optional number or vector, absent unless given
//   optionalSection(name, field, doc)           a std::optional options struct, absent unless given
//   yaml(name, field, doc)                      a YAML subtree as given (keys that are the user's names),
//                                               checked by the code that interprets it
//   removed(name, why)                          a key no longer read: given, it is refused with `why`
//                                               (where its value comes from now)
//   list(name, field, doc)                      a std::vector of options structs (a YAML list of
//                                               mappings), each read and validated as its own
//   section(name, sub[, in_use])                a nested options struct, or a callable taking the
//                                               visitor (for computed keys); validated only while in use
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

#include <Eigen/Core>
#include <yaml-cpp/yaml.h>

#include "scx/core/config.h"
#include "scx/core/error.h"

namespace scx::core {

// The values a number may take: an interval whose ends are each open or closed (or unbounded), and
// the increment OMPL's range suggestion "min:step:max" proposes (0: none).
struct Range {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_open = false, max_open = false;
  double step = 0.0;

  static Range any() { return {}; }  // any finite value
  static Range positive() { return {0.0, kInf, true, false}; }
  static Range nonNegative() { return {0.0, kInf, false, false}; }
  static Range atLeast(double a) { return {a, kInf, false, false}; }
  static Range closed(double a, double b) { return {a, b, false, false}; }     // [a, b]
  static Range open(double a, double b) { return {a, b, true, true}; }         // (a, b)
  static Range openClosed(double a, double b) { return {a, b, true, false}; }  // (a, b]
  static Range closedOpen(double a, double b) { return {a, b, false, true}; }  // [a, b)
  // The same interval with a suggested increment for OMPL's declareParam.
  Range by(double increment) const {
    Range r = *this;
    r.step = increment;
    return r;
  }

  bool contains(double v) const {
    return std::isfinite(v) && (min_open ? v > min : v >= min) && (max_open ? v < max : v <= max);
  }
  // "must be positive", "must be in (0, 60] s", ... (unit appended where the interval is written out).
  std::string problem(const std::string& unit) const;
  // "[0, 1)", "(0, inf)": the interval as the option listing writes it.
  std::string text() const;
  // OMPL's "min:step:max", empty without a finite interval and a step.
  std::string suggestion() const;

  static constexpr double kInf = std::numeric_limits<double>::infinity();
};

// One key of an options struct, as the listing and the tests see it.
struct OptionInfo {
  std::string key;      // dotted, relative to the struct ("ray_casting.range")
  std::string type;     // number, integer, flag, text, choice, value, optional, yaml, list
  std::string value;    // the current value as YAML (empty: an optional not given)
  std::string allowed;  // the interval or "a | b | c"; empty where anything of the type goes
  std::string unit;
  std::string doc;
  Range range;  // for numbers
};

namespace detail {

template <class T, class = void>
struct HasCheck : std::false_type {};
template <class T>
struct HasCheck<T, std::void_t<decltype(std::declval<const T&>().check(std::string()))>> : std::true_type {};

// A field list may depend on a field read before it (a table's `kind` decides its other keys):
// fields() is code, and the keys it declares for one value are the only ones read.
//
// fields() is one non-const template for every visitor; the visitors that only look (validation,
// listing) call it on a const object through this cast and never write.
template <class O, class V>
void visitFields(const O& o, V& v) {
  const_cast<O&>(o).fields(v);
}

template <class S, class V>
void visitSection(S& sub, V& v) {
  if constexpr (std::is_invocable_v<S&, V&>)
    sub(v);
  else
    sub.fields(v);
}

template <class T>
std::string yamlText(const T& value) {
  YAML::Emitter out;
  out.SetOutputCharset(YAML::EscapeNonAscii);
  out << YAML::Flow << encode(value);
  return out.c_str();
}

std::string choiceText(const std::vector<std::string>& choices);
// {a: {b: <text parsed as YAML>}} for the key "a.b"; scx::Error naming <path>.<key> when text is no YAML.
YAML::Node keyedValue(const std::string& key, const std::string& text, const std::string& path);

// A degrees field's value as written (the inverse is `deg * M_PI / 180.0`, as the reader applies).
inline double degreesOf(double radians) { return radians * 180.0 / M_PI; }

// A defined start value for an optional read (Eigen leaves T{} uninitialised).
template <class T>
T zero() {
  if constexpr (std::is_arithmetic_v<T>)
    return T{};
  else
    return T::Zero();
}

struct Reader {
  ConfigNode& node;

  template <class T>
  void number(const char* name, T& field, const Range&, const char*, const char*) {
    node.get(name, field);
  }
  void degrees(const char* name, double& field, const Range&, const char*) {
    double deg = degreesOf(field);
    node.get(name, deg);
    field = deg * M_PI / 180.0;
  }
  void flag(const char* name, bool& field, const char*) { node.get(name, field); }
  void text(const char* name, std::string& field, const char*) { node.get(name, field); }
  void choice(const char* name, std::string& field, const std::vector<std::string>& choices, const char*) {
    node.getChoice(name, field, choices);
  }
  template <class Apply>
  void preset(const char* name, std::string& field, const std::vector<std::string>& choices, Apply apply, const char*) {
    const bool given = node.has(name);
    node.getChoice(name, field, choices);
    if (given) apply(field, node.pathOf(name));
  }
  template <class T>
  void value(const char* name, T& field, const char*, const char*) {
    node.get(name, field);
  }
  template <class T, class... Ignored>
  void optional(const char* name, std::optional<T>& field, const Ignored&...) {
    if (!node.has(name)) return;
    T v = field ? *field : zero<T>();
    node.get(name, v);
    field = v;
  }
  void yaml(const char* name, YAML::Node& field, const char*) {
    const YAML::Node given = node.raw(name);
    if (given) field = YAML::Clone(given);
  }
  void removed(const char* name, const char* why) {
    if (node.has(name)) throw Error(node.pathOf(name) + ": " + why);
  }
  template <class S>
  void list(const char* name, std::vector<S>& field, const char*) {
    if (!node.has(name)) {
      node.children(name);
      return;
    }
    field.clear();
    for (ConfigNode element : node.children(name)) {
      field.emplace_back();
      Reader r{element};
      field.back().fields(r);
      element.finish();
    }
  }
  template <class S>
  void optionalSection(const char* name, std::optional<S>& field, const char*) {
    if (!node.has(name)) return;
    S sub = field.value_or(S{});
    section(name, sub);
    field = sub;
  }
  template <class S>
  void section(const char* name, S&& sub, bool = true) {
    ConfigNode child = node.child(name);
    Reader r{child};
    visitSection(sub, r);
    child.finish();
  }
};

struct Validator {
  std::string path;

  template <class T>
  void number(const char* name, const T& field, const Range& range, const char* unit, const char*) {
    const double v = static_cast<double>(field);
    require(range.contains(v), keyPath(path, name), range.problem(unit) + ", got " + numberText(v));
  }
  void degrees(const char* name, const double& field, const Range& range, const char* doc) {
    number(name, degreesOf(field), range, "deg", doc);
  }
  void flag(const char*, const bool&, const char*) {}
  void text(const char*, const std::string&, const char*) {}
  void choice(const char* name, const std::string& field, const std::vector<std::string>& choices, const char*) {
    requireChoice(field, choices, keyPath(path, name));
  }
  template <class Apply>
  void preset(const char* name, const std::string& field, const std::vector<std::string>& choices, Apply,
              const char* doc) {
    choice(name, field, choices, doc);
  }
  template <class T>
  void value(const char*, const T&, const char*, const char*) {}
  template <class T>
  void optional(const char* name, const std::optional<T>& field, const Range& range, const char* unit, const char*) {
    if (!field) return;
    if constexpr (std::is_arithmetic_v<T>) {
      number(name, *field, range, unit, "");
    } else {
      for (Eigen::Index k = 0; k < field->size(); ++k)
        require(range.contains((*field)[k]), keyPath(path, name), range.problem(unit) + " in every component");
    }
  }
  void yaml(const char*, const YAML::Node&, const char*) {}
  void removed(const char*, const char*) {}
  template <class S>
  void list(const char* name, const std::vector<S>& field, const char*);
  template <class S>
  void optionalSection(const char* name, const std::optional<S>& field, const char*) {
    if (field) section(name, *field);
  }
  template <class S>
  void section(const char* name, S&& sub, bool in_use = true);
};

struct Lister {
  std::string prefix;
  std::vector<OptionInfo>& out;

  template <class T>
  void number(const char* name, const T& field, const Range& range, const char* unit, const char* doc) {
    out.push_back(
        {prefix + name, std::is_integral_v<T> ? "integer" : "number", yamlText(field), range.text(), unit, doc, range});
  }
  void degrees(const char* name, const double& field, const Range& range, const char* doc) {
    number(name, degreesOf(field), range, "deg", doc);
  }
  void flag(const char* name, const bool& field, const char* doc) {
    out.push_back({prefix + name, "flag", yamlText(field), "", "", doc, {}});
  }
  void text(const char* name, const std::string& field, const char* doc) {
    out.push_back({prefix + name, "text", yamlText(field), "", "", doc, {}});
  }
  void choice(const char* name, const std::string& field, const std::vector<std::string>& choices, const char* doc) {
    out.push_back({prefix + name, "choice", yamlText(field), choiceText(choices), "", doc, {}});
  }
  template <class Apply>
  void preset(const char* name, const std::string& field, const std::vector<std::string>& choices, Apply,
              const char* doc) {
    choice(name, field, choices, doc);
  }
  template <class T>
  void value(const char* name, const T& field, const char* unit, const char* doc) {
    out.push_back({prefix + name, "value", yamlText(field), "", unit, doc, {}});
  }
  template <class T>
  void optional(const char* name, const std::optional<T>& field, const Range& range, const char* unit,
                const char* doc) {
    out.push_back({prefix + name, "optional", field ? yamlText(*field) : "", range.text(), unit, doc, range});
  }
  void yaml(const char* name, const YAML::Node& field, const char* doc) {
    out.push_back({prefix + name, "yaml", field ? YAML::Dump(field) : "", "", "", doc, {}});
  }
  void removed(const char*, const char*) {}
  template <class S>
  void list(const char* name, const std::vector<S>& field, const char* doc) {
    out.push_back({prefix + name, "list", std::to_string(field.size()) + " entries", "", "", doc, {}});
    Lister l{prefix + name + "[].", out};
    visitFields(S{}, l);
  }
  template <class S>
  void optionalSection(const char* name, const std::optional<S>& field, const char* doc) {
    std::vector<OptionInfo> inner;
    Lister l{prefix + name + ".", inner};
    visitFields(field.value_or(S{}), l);
    for (OptionInfo& info : inner) {
      if (!field) info.value.clear();
      info.type = "optional";
      if (info.doc.empty()) info.doc = doc;
      out.push_back(info);
    }
  }
  template <class S>
  void section(const char* name, S&& sub, bool = true) {
    Lister l{prefix + name + ".", out};
    visitSection(sub, l);
  }
};

}  // namespace detail

// Reads the keys of `node` into `o` (absent ones keep their values), then refuses any other key.
template <class O>
void readOptions(O& o, ConfigNode node) {
  detail::Reader r{node};
  o.fields(r);
  node.finish();
}

// Throws scx::Error "<path>.<key>: <problem>" for the first field out of its range or choices, then
// applies the struct's check(path).
template <class O>
void validateOptions(const O& o, const std::string& path) {
  detail::Validator v{path};
  detail::visitFields(o, v);
  if constexpr (detail::HasCheck<O>::value) o.check(path);
}

template <class S>
void detail::Validator::list(const char* name, const std::vector<S>& field, const char*) {
  for (size_t i = 0; i < field.size(); ++i) validateOptions(field[i], elementPath(keyPath(path, name), i));
}

template <class S>
void detail::Validator::section(const char* name, S&& sub, bool in_use) {
  if (!in_use) return;
  if constexpr (std::is_invocable_v<std::remove_reference_t<S>&, Validator&>) {
    Validator v{keyPath(path, name)};
    sub(v);
  } else {
    validateOptions(sub, keyPath(path, name));
  }
}

// Every key of `o`, sections flattened with dotted names, in declaration order.
template <class O>
std::vector<OptionInfo> describeOptions(const O& o) {
  std::vector<OptionInfo> out;
  detail::Lister l{"", out};
  detail::visitFields(o, l);
  return out;
}

// key -> current value (YAML text) of every key given or defaulted: a planner's parameters().
template <class O>
std::map<std::string, std::string> optionValues(const O& o) {
  std::map<std::string, std::string> out;
  for (const auto& info : describeOptions(o))
    if (!info.value.empty()) out[info.key] = info.value;
  return out;
}

// Sets the (dotted) key of `o` from `text`, parsed as a YAML value as in a scenario file, and
// validates the whole struct; on any error (unknown key, wrong type, out of range) `o` is unchanged
// and the scx::Error names <path>.<key>.
template <class O>
void setOption(O& o, const std::string& key, const std::string& text, const std::string& path) {
  O changed = o;
  readOptions(changed, ConfigNode(detail::keyedValue(key, text, path), path));
  validateOptions(changed, path);
  o = changed;
}

// The base of every options struct: read() and validate() from its fields().
template <class Self>
struct Options {
  void read(ConfigNode node) { readOptions(static_cast<Self&>(*this), std::move(node)); }
  void validate(const std::string& path) const { validateOptions(static_cast<const Self&>(*this), path); }
};

}  // namespace scx::core
