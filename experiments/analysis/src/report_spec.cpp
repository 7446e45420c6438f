#include "scx/experiments/report_spec.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <utility>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "scx/core/config.h"
#include "scx/core/error.h"
#include "scx/experiments/run_results.h"

namespace scx::experiments {
namespace {

void requireGroupName(const std::string& group, const std::string& path) {
  const auto slash = group.find('/');
  if (slash == 0 || slash == std::string::npos || slash + 1 == group.size() || group.find('/', slash + 1) != std::string::npos)
    throw Error(path + ": '" + group + "' is not a group; expected <scenario>/<variant>");
}

std::vector<std::string> readGroups(core::ConfigNode& node, const std::string& key) {
  std::vector<std::string> groups;
  node.get(key, groups);
  for (size_t i = 0; i < groups.size(); ++i) requireGroupName(groups[i], node.pathOf(key) + "[" + std::to_string(i) + "]");
  return groups;
}

std::string readGroup(core::ConfigNode& node, const std::string& key, bool required) {
  std::string group;
  node.get(key, group);
  if (group.empty()) {
    if (required) throw Error(node.pathOf(key) + ": required (a group <scenario>/<variant>)");
    return group;
  }
  requireGroupName(group, node.pathOf(key));
  return group;
}

VoxelSet readSet(core::ConfigNode& node) {
  std::string set = "all";
  node.getChoice("set", set, {"all", "unobserved"});
  return set == "all" ? VoxelSet::All : VoxelSet::Unobserved;
}

std::vector<std::string> readMetrics(core::ConfigNode& node) {
  std::vector<std::string> metrics;
  node.get("metrics", metrics);
  if (metrics.empty()) throw Error(node.pathOf("metrics") + ": a non-empty list of metrics is required");
  for (size_t i = 0; i < metrics.size(); ++i) metricInfo(metrics[i], node.pathOf("metrics") + "[" + std::to_string(i) + "]");
  return metrics;
}

// A mapping whose keys are the user's (group names): read by hand, marked as read in `node`.
YAML::Node freeMapping(core::ConfigNode& node, const std::string& key) {
  node.child(key);
  const YAML::Node map = node.yaml().IsMap() ? node.yaml()[key] : YAML::Node();
  if (map && !map.IsMap()) throw Error(node.pathOf(key) + ": expected a mapping of group: value");
  return map;
}

TableSpec readTable(core::ConfigNode node) {
  TableSpec t;
  t.path = node.path();
  std::string kind;
  node.getChoice("kind", kind, {"planning", "map_types", "gains", "ablation", "flight"});
  node.get("title", t.title);
  node.get("caption", t.caption);
  t.set = readSet(node);
  if (kind == "gains") {
    t.kind = TableSpec::Kind::Gains;
    node.get("columns", t.columns);
    if (t.columns.empty()) throw Error(node.pathOf("columns") + ": a non-empty list of column-group titles is required");
    for (core::ConfigNode row : node.children("rows")) {
      TableRow r;
      row.get("label", r.label);
      if (r.label.empty()) throw Error(row.pathOf("label") + ": required");
      r.groups = readGroups(row, "groups");
      if (r.groups.size() != t.columns.size())
        throw Error(fmt::format("{}: {} groups for {} columns", row.pathOf("groups"), r.groups.size(), t.columns.size()));
      row.finish();
      t.rows.push_back(r);
    }
    if (t.rows.empty()) throw Error(node.pathOf("rows") + ": a gains table needs rows {label, groups}");
  } else {
    for (const auto& g : readGroups(node, "rows")) t.rows.push_back({"", {g}});
    if (kind == "planning") {
      t.kind = TableSpec::Kind::Planning;
      t.baseline = readGroup(node, "baseline", false);
      t.bound = readGroup(node, "bound", false);
    } else if (kind == "map_types") {
      t.kind = TableSpec::Kind::MapTypes;
    } else if (kind == "flight") {
      t.kind = TableSpec::Kind::Flight;
    } else {
      t.kind = TableSpec::Kind::Ablation;
      t.reference = readGroup(node, "reference", true);
    }
  }
  node.finish();
  return t;
}

FigureSpec readFigure(core::ConfigNode node) {
  FigureSpec f;
  f.path = node.path();
  std::string kind;
  node.getChoice("kind", kind, {"curves", "at_times"});
  node.get("name", f.name);
  if (f.name.empty() || f.name.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-") !=
                            std::string::npos)
    throw Error(node.pathOf("name") + ": required, letters, digits, '_' and '-' only (it names the PNG files)");
  node.get("title", f.title);
  node.get("caption", f.caption);
  f.set = readSet(node);
  f.metrics = readMetrics(node);
  if (kind == "curves") {
    f.kind = FigureSpec::Kind::Curves;
    f.groups = readGroups(node, "groups");
    f.dashed = readGroups(node, "dashed");
    if (!f.dashed.empty() && f.dashed.size() != f.groups.size())
      throw Error(fmt::format("{}: {} dashed groups for {} groups (they pair position by position)",
                              node.pathOf("dashed"), f.dashed.size(), f.groups.size()));
    node.get("secondary", f.secondary);
    if (!f.secondary.empty()) metricInfo(f.secondary, node.pathOf("secondary"));
  } else {
    f.kind = FigureSpec::Kind::AtTimes;
    node.get("times", f.times);
    if (f.times.empty()) throw Error(node.pathOf("times") + ": a non-empty list of times [s] is required");
    for (const double t : f.times)
      if (!(t >= 0)) throw Error(node.pathOf("times") + ": times are non-negative seconds");
    node.get("x_label", f.x_label);
    const YAML::Node x = freeMapping(node, "x");
    if (!x || x.size() == 0) throw Error(node.pathOf("x") + ": a mapping of group: parameter value is required");
    for (const auto& kv : x) {
      const std::string path = node.pathOf("x") + "." + kv.first.Scalar();
      requireGroupName(kv.first.Scalar(), path);
      core::convert(kv.second, path, f.x[kv.first.Scalar()]);
    }
  }
  node.finish();
  return f;
}

ReportSpec readSpec(core::ConfigNode node) {
  ReportSpec spec;
  spec.path = node.path();
  node.get("title", spec.title);
  if (const YAML::Node labels = freeMapping(node, "labels"))
    for (const auto& kv : labels) {
      const std::string path = node.pathOf("labels") + "." + kv.first.Scalar();
      requireGroupName(kv.first.Scalar(), path);
      core::convert(kv.second, path, spec.labels[kv.first.Scalar()]);
    }
  spec.order = readGroups(node, "order");
  for (const auto& t : node.children("tables")) spec.tables.push_back(readTable(t));
  std::set<std::string> names;
  for (const auto& f : node.children("figures")) {
    spec.figures.push_back(readFigure(f));
    if (!names.insert(spec.figures.back().name).second)
      throw Error(f.pathOf("name") + ": '" + spec.figures.back().name + "' names another figure too");
  }
  node.finish();
  return spec;
}

// sweep.json holds the section as yamlToJson wrote it; back to YAML, so that one parser reads both.
YAML::Node jsonToYaml(const nlohmann::json& j) {
  if (j.is_object()) {
    YAML::Node n(YAML::NodeType::Map);
    for (const auto& [key, value] : j.items()) n[key] = jsonToYaml(value);
    return n;
  }
  if (j.is_array()) {
    YAML::Node n(YAML::NodeType::Sequence);
    for (const auto& e : j) n.push_back(jsonToYaml(e));
    return n;
  }
  if (j.is_null()) return YAML::Node();
  if (j.is_string()) return YAML::Node(j.get<std::string>());
  if (j.is_boolean()) return YAML::Node(j.get<bool>() ? "true" : "false");
  const double v = j.get<double>();  // 10.0 back to "10", as the YAML had it
  return YAML::Node(v == std::floor(v) && std::abs(v) < 1e15 ? fmt::format("{:.0f}", v) : fmt::format("{}", v));
}

}  // namespace

const std::string& ReportSpec::label(const std::string& group) const {
  const auto it = labels.find(group);
  return it == labels.end() ? group : it->second;
}

std::vector<std::string> ReportSpec::ordered(const std::vector<std::string>& groups) const {
  std::vector<std::string> out = order;
  for (const auto& g : groups)
    if (std::find(out.begin(), out.end(), g) == out.end()) out.push_back(g);
  return out;
}

ReportSpec readReportSpec(const YAML::Node& node, const std::string& path) {
  if (!node || node.IsNull()) return defaultReportSpec();
  return readSpec(core::ConfigNode(node, path));
}

ReportSpec readReportSpec(const nlohmann::json& section, const std::string& path) {
  return readReportSpec(jsonToYaml(section), path);
}

ReportSpec defaultReportSpec() {
  ReportSpec spec;
  spec.path = "default report";
  TableSpec planning;
  planning.path = "default report";
  spec.tables.push_back(planning);
  FigureSpec curves;
  curves.path = "default report";
  curves.name = "curves";
  curves.metrics = {"C", "M"};
  spec.figures.push_back(curves);
  return spec;
}

void checkReportGroups(const ReportSpec& spec, const std::vector<std::string>& groups) {
  std::vector<std::string> unique;  // the message names each group once
  for (const auto& g : groups)
    if (std::find(unique.begin(), unique.end(), g) == unique.end()) unique.push_back(g);
  const std::string known = fmt::format("{}", fmt::join(unique, ", "));
  auto check = [&](const std::string& group, const std::string& path) {
    if (!group.empty() && std::find(groups.begin(), groups.end(), group) == groups.end())
      throw Error(path + ": no runs of group '" + group + "' (groups: " + known + ")");
  };
  for (const auto& g : spec.order) check(g, spec.path + ".order");
  for (const auto& t : spec.tables) {
    for (const auto& row : t.rows)
      for (const auto& g : row.groups) check(g, t.path + ".rows");
    check(t.baseline, t.path + ".baseline");
    check(t.bound, t.path + ".bound");
    check(t.reference, t.path + ".reference");
  }
  for (const auto& f : spec.figures) {
    for (const auto& g : f.groups) check(g, f.path + ".groups");
    for (const auto& g : f.dashed) check(g, f.path + ".dashed");
    for (const auto& [g, x] : f.x) check(g, f.path + ".x");
  }
}

ReportSpec withoutMissingGroups(ReportSpec spec, const std::vector<std::string>& groups, std::vector<std::string>& notes) {
  auto missing = [&](const std::string& g) { return !g.empty() && std::find(groups.begin(), groups.end(), g) == groups.end(); };
  auto drop = [&](const std::string& what, const std::string& group) {
    notes.push_back(what + " left out: no finished runs of group '" + group + "'");
  };
  spec.order.erase(std::remove_if(spec.order.begin(), spec.order.end(), missing), spec.order.end());
  std::vector<TableSpec> tables;
  for (TableSpec t : spec.tables) {
    if (t.kind == TableSpec::Kind::Ablation && missing(t.reference)) {
      drop(t.path, t.reference);
      continue;
    }
    if (missing(t.baseline)) drop(t.path + ".baseline", std::exchange(t.baseline, ""));
    if (missing(t.bound)) drop(t.path + ".bound", std::exchange(t.bound, ""));
    std::vector<TableRow> rows;
    for (const TableRow& row : t.rows) {
      const auto g = std::find_if(row.groups.begin(), row.groups.end(), missing);
      if (g == row.groups.end()) rows.push_back(row);
      else drop(t.path + ": the row of '" + (row.label.empty() ? *g : row.label) + "'", *g);
    }
    if (!t.rows.empty() && rows.empty()) {  // no rows would mean every group
      notes.push_back(t.path + " left out: none of its rows has finished runs");
      continue;
    }
    t.rows = std::move(rows);
    tables.push_back(std::move(t));
  }
  spec.tables = std::move(tables);
  std::vector<FigureSpec> figures;
  for (FigureSpec f : spec.figures) {
    const bool listed = !f.groups.empty(), placed = !f.x.empty();
    std::vector<std::string> curves, dashed;
    for (size_t i = 0; i < f.groups.size(); ++i) {
      const bool paired = i < f.dashed.size();
      const std::string& absent = missing(f.groups[i]) || !paired ? f.groups[i] : f.dashed[i];
      if (!missing(absent)) {
        curves.push_back(f.groups[i]);
        if (paired) dashed.push_back(f.dashed[i]);
      } else {
        drop(f.path + ": the curve of '" + f.groups[i] + "'" + (paired ? " (dashed '" + f.dashed[i] + "')" : ""), absent);
      }
    }
    f.groups = std::move(curves);
    f.dashed = std::move(dashed);
    for (auto it = f.x.begin(); it != f.x.end();) {
      if (!missing(it->first)) {
        ++it;
        continue;
      }
      drop(f.path + ".x: '" + it->first + "'", it->first);
      it = f.x.erase(it);
    }
    if ((listed && f.groups.empty()) || (placed && f.x.empty())) {
      notes.push_back(f.path + " left out: none of its curves has finished runs");
      continue;
    }
    figures.push_back(std::move(f));
  }
  spec.figures = std::move(figures);
  return spec;
}

}  // namespace scx::experiments
