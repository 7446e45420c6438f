#pragma once
// The `report:` section of a sweep file: which tables and figures `scx report` writes, in which row
// order and with which labels. A group is "<scenario>/<variant>" (the scenario file's stem and the
// variant's name); it pools its runs over worlds and seeds.
//
//   report:
//     title: Complete SC-aware systems (Sec. VI-G)
//     labels: {sc_explorer/base: SC-Explorer (Ours), active3d_tsdf/base: Active3D + Voxblox}
//     order: [sc_explorer/base, active3d_tsdf/base]   # these first, then the rest in sweep order
//     tables:                                         # each: optional title, caption, rows, set
//       - {kind: planning, baseline: active3d_tsdf/base, bound: oracle/base}  # tab:map_exp, tab:full
//       - {kind: map_types}                                                    # tab:map_type
//       - {kind: gains, columns: [Network, Oracle],                            # tab:ig
//          rows: [{label: SC-Gain, groups: [net/sc, oracle/sc]}, ...]}
//       - {kind: ablation, reference: sc_explorer/base, rows: [...]}           # tab:ablation
//       - {kind: flight}
//       - {kind: safety}
//     figures:                                        # each: name, metrics, optional title, caption,
//       - {kind: curves, name: full, metrics: [C, M]}                         #   groups, set
//       - {kind: curves, name: ig, metrics: [M], groups: [...], dashed: [...]}
//       - {kind: curves, name: fusion_coverage, metrics: [C], secondary: E, set: unobserved}
//       - {kind: at_times, name: confidence, metrics: [R_o, P, P_o, P_f], times: [60, 600],
//          set: unobserved, x_label: tau_c, x: {sc/tau0: 0, sc/tau10: 0.1}}
//
// Tables: `rows` lists groups (default: every group, in `order`); `set` is `all` (default) or
// `unobserved` voxels. Mean +- sample std; a run that never reaches a target counts at its budget.
//   planning   T_C80, T_C50, T_M80, T_M50 [min], E_C, E_M [%]; `baseline` adds the speed-ups
//              T_baseline / T - 1; `bound` (an upper bound such as the Oracle) is italic, not bold.
//   map_types  F and E of E, P, C [%].
//   gains      T_M80, T_M50, E_M per column group; a row names one group per column.
//   ablation   T_C80, dT_C80, T_M80, dT_M80 with dT = T_reference / T - 1 [%].
//   flight     how the runs flew (summary.json's flight): mean speed until T_M80 and over the
//              mission [m/s], path length [m], tracking error mean and max [cm], the trajectory
//              back-end's fallbacks by reason [% of the trajectories that move the robot], collisions.
//   safety     how close the runs flew (summary.json's clearance): collisions, the least clearance
//              of any run and the distribution of the runs' least, 1st-percentile [cm] and time
//              below the collision radius [s], and the runs whose least clearance left under 2 cm
//              between the body and the ground truth.
// Figures (PNG per metric, or per time for at_times; metrics E, C, M, P, P_f, P_o, R_f, R_o):
//   curves     mean and +-std band over time, one colour per group; `dashed` pairs a second list of
//              groups with `groups` position by position (same colours); `secondary` adds that
//              metric dotted on the right axis.
//   at_times   the metrics at fixed times [s] (linear between evaluations) against a per-group
//              parameter `x` (points with error bars), one PNG per time.
// Only sequences give order: a sweep's report section reaches `scx report` through sweep.json,
// whose objects are sorted by key.
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

namespace scx::experiments {

enum class VoxelSet { All, Unobserved };  // MetricsSample::all or ::unobserved

struct TableRow {
  std::string label;                // gains rows only; other rows show their group's label
  std::vector<std::string> groups;  // one per column group (one, except for gains)
};

struct TableSpec {
  enum class Kind { Planning, MapTypes, Gains, Ablation, Flight, Safety } kind = Kind::Planning;
  std::string path;  // e.g. "report.tables[1]", for errors
  std::string title, caption;
  VoxelSet set = VoxelSet::All;
  std::vector<TableRow> rows;        // empty: every group, in `order`
  std::vector<std::string> columns;  // gains: the column groups' titles
  std::string baseline;              // planning: speed-ups against this group
  std::string bound;                 // planning: the upper-bound row
  std::string reference;             // ablation: the reference row
};

struct FigureSpec {
  enum class Kind { Curves, AtTimes } kind = Kind::Curves;
  std::string path;
  std::string name;  // file stem under REPORT_DIR
  std::string title, caption;
  VoxelSet set = VoxelSet::All;
  std::vector<std::string> metrics;
  std::vector<std::string> groups;  // curves; empty: every group, in `order`
  std::vector<std::string> dashed;  // curves: as many as `groups`
  std::string secondary;            // curves: metric on the right axis, or ""
  std::vector<double> times;        // at_times [s]
  std::map<std::string, double> x;  // at_times: group -> parameter value
  std::string x_label = "parameter";
};

struct ReportSpec {
  std::string path;                           // e.g. "report", for errors
  std::string title;                          // "" : the sweep's name
  std::map<std::string, std::string> labels;  // group -> display name (default: the group)
  std::vector<std::string> order;             // these groups first, then the others in sweep order
  std::vector<TableSpec> tables;
  std::vector<FigureSpec> figures;

  const std::string& label(const std::string& group) const;
  // Every one of the sweep's `groups`, those of `order` first: what a table or figure shows when
  // it lists none.
  std::vector<std::string> ordered(const std::vector<std::string>& groups) const;
};

// Reads and validates a report section (scx::Error "<path>.<key>: problem"); an absent or null one
// is defaultReportSpec(). For sweep files at load time, with path "report", so that a typo stops
// the sweep before its missions run.
ReportSpec readReportSpec(const YAML::Node& node, const std::string& path);
// The same, from the section as sweep.json stores it (yamlToJson's conversion).
ReportSpec readReportSpec(const nlohmann::json& section, const std::string& path);
// Without a report section: a planning table and C, M curves of every group.
ReportSpec defaultReportSpec();

// Throws scx::Error naming the table or figure that refers to a group not among `groups` (which
// may repeat: one entry per run will do).
void checkReportGroups(const ReportSpec& spec, const std::vector<std::string>& groups);
// For a report without unfinished runs (--skip-missing): the spec without what names a group not
// among `groups`, each omission a note: such a baseline, bound or figure group is dropped (with its
// dashed partner), a table row naming one is dropped, and a table left with no rows of its own, or
// an ablation without its reference, is left out whole.
ReportSpec withoutMissingGroups(ReportSpec spec, const std::vector<std::string>& groups,
                                std::vector<std::string>& notes);

}  // namespace scx::experiments
