#include "scx/experiments/report_spec.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <utility>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "scx/core/error.h"
#include "scx/core/options.h"
#include "scx/experiments/run_results.h"

namespace scx::experiments {
namespace {

void requireGroupName(const std::string& group, const std::string& path) {
  const auto slash = group.find('/');
  if (slash == 0 || slash == std::string::npos || slash + 1 == group.size() ||
      group.find('/', slash + 1) != std::string::npos)
    throw Error(path + ": '" + group + "' is not a group; expected <scenario>/<variant>");
}

void requireGroups(const std::vector<std::string>& groups, const std::string& path) {
  for (size_t i = 0; i < groups.size(); ++i) requireGroupName(groups[i], core::elementPath(path, i));
}

void requireMetrics(const std::vector<std::string>& metrics, const std::string& path) {
  if (metrics.empty()) throw Error(path + ": a non-empty list of metrics is required");
  for (size_t i = 0; i < metrics.size(); ++i) metricInfo(metrics[i], core::elementPath(path, i));
}

// A mapping of group: value (labels, x), checked key by key.
template <class T>
std::map<std::string, T> groupMapping(const YAML::Node& map, const std::string& path) {
  std::map<std::string, T> out;
  if (!map || map.IsNull()) return out;
  if (!map.IsMap()) throw Error(path + ": expected a mapping of group: value");
  for (const auto& kv : map) {
    const std::string where = path + "." + kv.first.Scalar();
    requireGroupName(kv.first.Scalar(), where);
    core::convert(kv.second, where, out[kv.first.Scalar()]);
  }
  return out;
}

const std::vector<std::string> kTableKinds = {"planning", "map_types", "gains", "ablation", "flight", "safety"};
const std::vector<std::string> kFigureKinds = {"curves", "at_times"};
const std::vector<std::string> kVoxelSets = {"all", "unobserved"};

struct GainsRow : core::Options<GainsRow> {
  std::string label;
  std::vector<std::string> groups;

  template <class V>
  void fields(V& v) {
    v.text("label", label, "the row's title");
    v.value("groups", groups, "", "one group per column");
  }
  void check(const std::string& path) const {
    core::require(!label.empty(), path + ".label", "required");
    requireGroups(groups, path + ".groups");
  }
};

// A table's keys depend on its kind.
struct TableOptions : core::Options<TableOptions> {
  std::string kind, title, caption, set = "all";
  std::vector<std::string> rows, columns;  // rows: groups, except for gains
  std::vector<GainsRow> gains_rows;
  std::string baseline, bound, reference;

  template <class V>
  void fields(V& v) {
    v.choice("kind", kind, kTableKinds, "what the table shows");
    v.text("title", title, "");
    v.text("caption", caption, "");
    v.choice("set", set, kVoxelSets, "the voxels the metrics count");
    if (kind == "gains") {
      v.value("columns", columns, "", "the column groups' titles");
      v.list("rows", gains_rows, "{label, groups}: one group per column");
      return;
    }
    v.value("rows", rows, "", "the groups, in order (default: every group)");
    if (kind == "planning") {
      v.text("baseline", baseline, "speed-ups against this group");
      v.text("bound", bound, "the upper-bound row (italic, not bold)");
    }
    if (kind == "ablation") v.text("reference", reference, "the reference row");
  }
  void check(const std::string& path) const {
    if (kind == "gains") {
      core::require(!columns.empty(), path + ".columns", "a non-empty list of column-group titles is required");
      core::require(!gains_rows.empty(), path + ".rows", "a gains table needs rows {label, groups}");
      for (size_t i = 0; i < gains_rows.size(); ++i)
        if (gains_rows[i].groups.size() != columns.size())
          throw Error(fmt::format("{}.rows[{}].groups: {} groups for {} columns", path, i, gains_rows[i].groups.size(),
                                  columns.size()));
      return;
    }
    requireGroups(rows, path + ".rows");
    if (!baseline.empty()) requireGroupName(baseline, path + ".baseline");
    if (!bound.empty()) requireGroupName(bound, path + ".bound");
    if (kind == "ablation") {
      core::require(!reference.empty(), path + ".reference", "required (a group <scenario>/<variant>)");
      requireGroupName(reference, path + ".reference");
    }
  }
};

// A figure's keys depend on its kind.
struct FigureOptions : core::Options<FigureOptions> {
  std::string kind, name, title, caption, set = "all", secondary, x_label = "parameter";
  std::vector<std::string> metrics, groups, dashed;
  std::vector<double> times;
  YAML::Node x;

  template <class V>
  void fields(V& v) {
    v.choice("kind", kind, kFigureKinds, "what the figure shows");
    v.text("name", name, "the PNG files' stem");
    v.text("title", title, "");
    v.text("caption", caption, "");
    v.choice("set", set, kVoxelSets, "the voxels the metrics count");
    v.value("metrics", metrics, "", "one PNG per metric (or per time)");
    if (kind == "curves") {
      v.value("groups", groups, "", "the groups (default: every group)");
      v.value("dashed", dashed, "", "a second group per group, dashed");
      v.text("secondary", secondary, "a metric on the right axis");
      return;
    }
    v.value("times", times, "s", "the times the metrics are taken at");
    v.text("x_label", x_label, "the parameter's name");
    v.yaml("x", x, "group: the parameter's value");
  }
  void check(const std::string& path) const {
    if (name.empty() ||
        name.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-") != std::string::npos)
      throw Error(path + ".name: required, letters, digits, '_' and '-' only (it names the PNG files)");
    requireMetrics(metrics, path + ".metrics");
    if (kind == "curves") {
      requireGroups(groups, path + ".groups");
      requireGroups(dashed, path + ".dashed");
      if (!dashed.empty() && dashed.size() != groups.size())
        throw Error(fmt::format("{}.dashed: {} dashed groups for {} groups (they pair position by position)", path,
                                dashed.size(), groups.size()));
      if (!secondary.empty()) metricInfo(secondary, path + ".secondary");
      return;
    }
    core::require(!times.empty(), path + ".times", "a non-empty list of times [s] is required");
    for (const double t : times) core::require(t >= 0, path + ".times", "times are non-negative seconds");
    core::require(x && x.IsMap() && x.size() > 0, path + ".x", "a mapping of group: parameter value is required");
    groupMapping<double>(x, path + ".x");
  }
};

struct ReportOptions : core::Options<ReportOptions> {
  std::string title;
  YAML::Node labels;
  std::vector<std::string> order;
  std::vector<TableOptions> tables;
  std::vector<FigureOptions> figures;

  template <class V>
  void fields(V& v) {
    v.text("title", title, "the report's title (default: the sweep's name)");
    v.yaml("labels", labels, "group: display name");
    v.value("order", order, "", "these groups first, then the others in sweep order");
    v.list("tables", tables, "the tables");
    v.list("figures", figures, "the figures");
  }
  void check(const std::string& path) const {
    groupMapping<std::string>(labels, path + ".labels");
    requireGroups(order, path + ".order");
    std::set<std::string> names;
    for (size_t i = 0; i < figures.size(); ++i)
      if (!names.insert(figures[i].name).second)
        throw Error(fmt::format("{}.figures[{}].name: '{}' names another figure too", path, i, figures[i].name));
  }
};

VoxelSet voxelSet(const std::string& name) { return name == "all" ? VoxelSet::All : VoxelSet::Unobserved; }

ReportSpec readSpec(const YAML::Node& node, const std::string& path) {
  ReportOptions o;
  o.read(core::ConfigNode(node, path));
  o.validate(path);
  ReportSpec spec;
  spec.path = path;
  spec.title = o.title;
  spec.labels = groupMapping<std::string>(o.labels, path + ".labels");
  spec.order = o.order;
  for (size_t i = 0; i < o.tables.size(); ++i) {
    const TableOptions& t = o.tables[i];
    TableSpec table;
    table.path = core::elementPath(core::keyPath(path, "tables"), i);
    table.kind =
        static_cast<TableSpec::Kind>(std::find(kTableKinds.begin(), kTableKinds.end(), t.kind) - kTableKinds.begin());
    table.title = t.title;
    table.caption = t.caption;
    table.set = voxelSet(t.set);
    table.columns = t.columns;
    for (const auto& r : t.gains_rows) table.rows.push_back({r.label, r.groups});
    for (const auto& g : t.rows) table.rows.push_back({"", {g}});
    table.baseline = t.baseline;
    table.bound = t.bound;
    table.reference = t.reference;
    spec.tables.push_back(table);
  }
  for (size_t i = 0; i < o.figures.size(); ++i) {
    const FigureOptions& f = o.figures[i];
    FigureSpec figure;
    figure.path = core::elementPath(core::keyPath(path, "figures"), i);
    figure.kind = f.kind == "curves" ? FigureSpec::Kind::Curves : FigureSpec::Kind::AtTimes;
    figure.name = f.name;
    figure.title = f.title;
    figure.caption = f.caption;
    figure.set = voxelSet(f.set);
    figure.metrics = f.metrics;
    figure.groups = f.groups;
    figure.dashed = f.dashed;
    figure.secondary = f.secondary;
    figure.times = f.times;
    figure.x = groupMapping<double>(f.x, figure.path + ".x");
    figure.x_label = f.x_label;
    spec.figures.push_back(figure);
  }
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
  return readSpec(node, path);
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

ReportSpec withoutMissingGroups(ReportSpec spec, const std::vector<std::string>& groups,
                                std::vector<std::string>& notes) {
  auto missing = [&](const std::string& g) {
    return !g.empty() && std::find(groups.begin(), groups.end(), g) == groups.end();
  };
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
      if (g == row.groups.end())
        rows.push_back(row);
      else
        drop(t.path + ": the row of '" + (row.label.empty() ? *g : row.label) + "'", *g);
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
        drop(f.path + ": the curve of '" + f.groups[i] + "'" + (paired ? " (dashed '" + f.dashed[i] + "')" : ""),
             absent);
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
