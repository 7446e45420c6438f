#include "scx/experiments/report_tables.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "scx/experiments/group_stats.h"

namespace scx::experiments {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

enum class Better { None, Lower, Higher };

struct Column {
  std::string title;
  Better better = Better::None;
  int decimals = 1;
};

struct Cell {
  double value = kNaN;  // shown with its column's decimals unless `text` is set
  double std = kNaN;    // " ± std" where finite
  bool marked = false;  // the paper's *: not every run reached the target
  std::string text;     // instead of a number ("-": no run reached it, or the reference row)
};

struct Table {
  std::vector<Column> columns;
  std::vector<std::string> labels;  // one per row
  std::vector<std::vector<Cell>> rows;
  std::vector<bool> bound;  // rows in italics and out of the ranking (an upper bound)
  std::string footnote;
};

Cell textCell(std::string text) {
  Cell cell;
  cell.text = std::move(text);
  return cell;
}

std::string rounded(double v, int decimals) { return fmt::format("{:.{}f}", v, decimals); }

// The best shown value of column c (compared as printed, so ties are bold alike), or "".
std::string best(const Table& t, size_t c) {
  if (t.columns[c].better == Better::None) return "";
  const auto shown = [&](double v) { return rounded(v, t.columns[c].decimals); };
  std::string out;
  double best_value = 0;
  for (size_t r = 0; r < t.rows.size(); ++r) {
    const Cell& cell = t.rows[r][c];
    if (t.bound[r] || !cell.text.empty() || !std::isfinite(cell.value)) continue;
    const double v = std::stod(shown(cell.value));
    if (out.empty() || (t.columns[c].better == Better::Lower ? v < best_value : v > best_value)) {
      best_value = v;
      out = shown(v);
    }
  }
  return out;
}

std::string markdown(const Table& t) {
  std::string out = "| |";
  for (const auto& c : t.columns) out += " " + c.title + " |";
  out += "\n|---|";
  for (size_t c = 0; c < t.columns.size(); ++c) out += "---|";
  out += "\n";
  std::vector<std::string> bests;
  for (size_t c = 0; c < t.columns.size(); ++c) bests.push_back(best(t, c));
  for (size_t r = 0; r < t.rows.size(); ++r) {
    std::string label = t.labels[r];  // a '|' would end the cell
    for (size_t at = 0; (at = label.find('|', at)) != std::string::npos; at += 2) label.replace(at, 1, "\\|");
    out += "| " + label + " |";
    for (size_t c = 0; c < t.columns.size(); ++c) {
      const auto shown = [&](double v) { return rounded(v, t.columns[c].decimals); };
      const Cell& cell = t.rows[r][c];
      std::string text = cell.text;
      if (text.empty()) {
        text = std::isfinite(cell.value) ? shown(cell.value) : "n/a";
        if (t.bound[r])
          text = "_" + text + "_";
        else if (!bests[c].empty() && text == bests[c])
          text = "**" + text + "**";
      }
      if (cell.marked) text += "\\*";
      if (cell.text.empty() && std::isfinite(cell.std)) text += " ± " + shown(cell.std);
      out += " " + text + " |";
    }
    out += "\n";
  }
  return out + "\n" + t.footnote + "\n";
}

// A CSV field, quoted where it holds a separator, a quote or a line break.
std::string csvField(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (const char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

// The numbers as they are (not rounded): per column its value, its std and a note (`*`: not every
// run reached the target, or the cell's text).
std::string csv(const Table& t) {
  std::string out = "row";
  for (const auto& c : t.columns)
    out += "," + csvField(c.title) + "," + csvField(c.title + " std") + "," + csvField(c.title + " note");
  out += "\n";
  const auto number = [](double v) { return std::isfinite(v) ? fmt::format("{}", v) : std::string(); };
  for (size_t r = 0; r < t.rows.size(); ++r) {
    out += csvField(t.labels[r]);
    for (const Cell& cell : t.rows[r])
      out += "," + (cell.text.empty() ? number(cell.value) : std::string()) + "," + number(cell.std) + "," +
             csvField(cell.text.empty() ? (cell.marked ? "*" : "") : cell.text + (cell.marked ? "*" : ""));
    out += "\n";
  }
  return out;
}

// Text for LaTeX: its special characters escaped, ± and × as math.
std::string tex(const std::string& s) {
  std::string out;
  for (size_t i = 0; i < s.size(); ++i) {
    const char c = s[i];
    if (s.compare(i, 2, "±") == 0) {
      out += "$\\pm$";
      ++i;
      continue;
    }
    if (s.compare(i, 2, "×") == 0) {
      out += "$\\times$";
      ++i;
      continue;
    }
    if (c == '\\')
      out += "\\textbackslash{}";
    else if (c == '~')
      out += "\\textasciitilde{}";
    else if (c == '^')
      out += "\\textasciicircum{}";
    else if (std::string("&%$#_{}").find(c) != std::string::npos)
      out += std::string("\\") + c;
    else
      out += c;
  }
  return out;
}

// A booktabs tabular as report.md shows the table (best bold, bounds italic, `*` marks), its footnote below.
std::string latex(const Table& t) {
  std::string out = "% scx report table (needs \\usepackage{booktabs})\n\\begin{tabular}{l" +
                    std::string(t.columns.size(), 'r') + "}\n\\toprule\n";
  for (const auto& c : t.columns) out += " & " + tex(c.title);
  out += " \\\\\n\\midrule\n";
  std::vector<std::string> bests;
  for (size_t c = 0; c < t.columns.size(); ++c) bests.push_back(best(t, c));
  for (size_t r = 0; r < t.rows.size(); ++r) {
    out += tex(t.labels[r]);
    for (size_t c = 0; c < t.columns.size(); ++c) {
      const Cell& cell = t.rows[r][c];
      std::string text = tex(cell.text);
      if (cell.text.empty()) {
        const std::string shown = std::isfinite(cell.value) ? rounded(cell.value, t.columns[c].decimals) : "n/a";
        text = t.bound[r]                               ? "\\textit{" + shown + "}"
               : !bests[c].empty() && shown == bests[c] ? "\\textbf{" + shown + "}"
                                                        : shown;
      }
      if (cell.marked) text += "$^*$";
      if (cell.text.empty() && std::isfinite(cell.std)) text += " $\\pm$ " + rounded(cell.std, t.columns[c].decimals);
      out += " & " + text;
    }
    out += " \\\\\n";
  }
  return out + "\\bottomrule\n\\end{tabular}\n\n{\\footnotesize " + tex(t.footnote) + "}\n";
}

// A time to a target in minutes: "-*" when no run reached it, marked when some did not.
Cell timeCell(const TargetTime& t) {
  Cell cell;
  cell.marked = !t.allReached();
  if (t.reached == 0) {
    cell.text = "-";
    return cell;
  }
  cell.value = t.seconds.mean / 60.0;
  cell.std = t.seconds.std / 60.0;
  return cell;
}

Cell percentCell(const MeanStd& m) {
  Cell cell;
  cell.value = 100.0 * m.mean;
  cell.std = 100.0 * m.std;
  return cell;
}

// dT = T_reference / T - 1 [%], marked when either group has runs that count at the budget.
Cell speedUpCell(const TargetTime& reference, const TargetTime& method) {
  Cell cell;
  cell.value = 100.0 * speedUp(reference.seconds.mean, method.seconds.mean);
  cell.marked = !reference.allReached() || !method.allReached();
  return cell;
}

struct Target {
  const char* name;  // "C80"
  MetricField field;
  double value;
};
constexpr Target kC80{"C80", &MapMetrics::C, 0.8}, kC50{"C50", &MapMetrics::C, 0.5}, kM80{"M80", &MapMetrics::M, 0.8},
    kM50{"M50", &MapMetrics::M, 0.5};

TargetTime timeTo(const SweepResults& results, const std::string& group, VoxelSet set, const Target& target) {
  return targetTime(results.runsOf(group), set, target.field, target.value);
}

std::string setWords(VoxelSet set) {
  return set == VoxelSet::All ? "over all observable voxels" : "over the observable voxels the sensor did not observe";
}

// The paper's label named with its quantity and section, so that the text reads without the paper.
const std::string kExpectedWords =
    "the final value averaged over budgets drawn uniformly up to the mission's (the "
    "paper's expected performance E_f, Sec. V-C, eq:metric_expected)";
const std::string kMeanStdNote = "Mean ± sample standard deviation over each group's runs (worlds × seeds)";
const std::string kStarNote =
    "\\* not every run reached the target: those count at the budget, so the mean is a lower bound (- : no run did)";

// Rows of a one-group-per-row table: its own, or every group.
std::vector<std::string> rowGroups(const SweepResults& results, const ReportSpec& spec, const TableSpec& table) {
  if (table.rows.empty()) return spec.ordered(results.groups);
  std::vector<std::string> out;
  for (const auto& row : table.rows) out.push_back(row.groups.front());
  return out;
}

void addRow(Table& t, const std::string& label, std::vector<Cell> cells, bool bound = false) {
  t.labels.push_back(label);
  t.rows.push_back(std::move(cells));
  t.bound.push_back(bound);
}

std::string boundNote(const ReportSpec& spec, const std::string& bound) {
  return bound.empty() ? "" : "; _italic_: " + spec.label(bound) + ", an upper bound, not ranked";
}

std::vector<Table> planning(const SweepResults& results, const ReportSpec& spec, const TableSpec& table) {
  const std::vector<Target> targets = {kC80, kC50, kM80, kM50};
  Table t;
  for (const Target& target : targets) t.columns.push_back({fmt::format("T_{} [min]", target.name), Better::Lower});
  t.columns.push_back({"E_C [%]", Better::Higher});
  t.columns.push_back({"E_M [%]", Better::Higher});
  for (const auto& group : rowGroups(results, spec, table)) {
    std::vector<Cell> cells;
    for (const Target& target : targets) cells.push_back(timeCell(timeTo(results, group, table.set, target)));
    cells.push_back(percentCell(expectedValue(results.runsOf(group), table.set, &MapMetrics::C)));
    cells.push_back(percentCell(expectedValue(results.runsOf(group), table.set, &MapMetrics::M)));
    addRow(t, spec.label(group), cells, group == table.bound);
  }
  t.footnote = kMeanStdNote + ", " + setWords(table.set) + ". T_X80: minutes till X reaches 80 %; E_X: expected X, " +
               kExpectedWords + ". " + kStarNote + ". Best in bold" + boundNote(spec, table.bound);
  if (table.baseline.empty()) return {t};

  Table s;
  for (const Target& target : targets) s.columns.push_back({fmt::format("T_{} [%]", target.name), Better::Higher});
  for (const auto& group : rowGroups(results, spec, table)) {
    if (group == table.baseline) continue;
    std::vector<Cell> cells;
    for (const Target& target : targets)
      cells.push_back(
          speedUpCell(timeTo(results, table.baseline, table.set, target), timeTo(results, group, table.set, target)));
    addRow(s, spec.label(group), cells, group == table.bound);
  }
  s.footnote = "Speed-up over " + spec.label(table.baseline) +
               ": T_baseline / T − 1 of the mean times above (runs that never reach a target count at the budget; "
               "\\* where such runs are in either group). Best in bold" +
               boundNote(spec, table.bound);
  return {t, s};
}

std::vector<Table> mapTypes(const SweepResults& results, const ReportSpec& spec, const TableSpec& table) {
  Table t;
  const std::vector<std::pair<std::string, MetricField>> metrics = {
      {"E", &MapMetrics::E}, {"P", &MapMetrics::P}, {"C", &MapMetrics::C}};
  for (const auto& [name, field] : metrics) {
    t.columns.push_back({"F_" + name + " [%]", Better::Higher});
    t.columns.push_back({"E_" + name + " [%]", Better::Higher});
  }
  for (const auto& group : rowGroups(results, spec, table)) {
    std::vector<Cell> cells;
    for (const auto& [name, field] : metrics) {
      cells.push_back(percentCell(finalValue(results.runsOf(group), table.set, field)));
      cells.push_back(percentCell(expectedValue(results.runsOf(group), table.set, field)));
    }
    addRow(t, spec.label(group), cells);
  }
  t.footnote = kMeanStdNote + ", " + setWords(table.set) + ". F: final (at the budget), E: expected (" +
               kExpectedWords +
               ") exploration E, precision P and "
               "coverage C. Best in bold";
  return {t};
}

std::vector<Table> gains(const SweepResults& results, const TableSpec& table) {
  Table t;
  for (const auto& column : table.columns) {
    t.columns.push_back({column + " T_M80 [min]", Better::Lower});
    t.columns.push_back({column + " T_M50 [min]", Better::Lower});
    t.columns.push_back({column + " E_M [%]", Better::Higher});
  }
  for (const auto& row : table.rows) {
    std::vector<Cell> cells;
    for (const auto& group : row.groups) {
      cells.push_back(timeCell(timeTo(results, group, table.set, kM80)));
      cells.push_back(timeCell(timeTo(results, group, table.set, kM50)));
      cells.push_back(percentCell(expectedValue(results.runsOf(group), table.set, &MapMetrics::M)));
    }
    addRow(t, row.label, cells);
  }
  t.footnote = kMeanStdNote + ", " + setWords(table.set) + ". T_M80: minutes till M reaches 80 %; E_M: expected M. " +
               kStarNote + ". Best in bold";
  return {t};
}

Cell meanStdCell(const std::vector<double>& values, double scale = 1.0) {
  const MeanStd m = meanStd(values);
  Cell cell;
  cell.value = scale * m.mean;
  cell.std = scale * m.std;
  return cell;
}

std::vector<Table> flight(const SweepResults& results, const ReportSpec& spec, const TableSpec& table) {
  const std::vector<std::string> reasons = {"solver", "collision", "limits"};  // planners::Fallback
  Table t;
  t.columns = {{"v̄ until T_M80 [m/s]", Better::Higher, 2},
               {"path until T_M80 [m]", Better::Lower},
               {"stalls", Better::Lower, 1},
               {"v̄ [m/s]", Better::Higher, 2},
               {"path [m]"},
               {"motions"},
               {"plan [ms/s]", Better::Lower, 1},
               {"tracking mean [cm]", Better::Lower},
               {"tracking max [cm]", Better::Lower}};
  for (const auto& reason : reasons) t.columns.push_back({"fallbacks: " + reason + " [%]", Better::Lower});
  t.columns.push_back({"collisions"});
  for (const auto& group : rowGroups(results, spec, table)) {
    std::vector<double> exploring, to_m80, stalls, speed, length, motions, plan, mean_error, max_error;
    std::map<std::string, std::vector<double>> fallbacks;
    size_t collisions = 0, runs = 0, without = 0;
    for (const RunResult* run : results.runsOf(group)) {
      ++runs;
      collisions += run->collided;
      plan.push_back(run->plan_ms_per_s);
      if (!run->flight) {
        ++without;
        continue;
      }
      const FlightSummary& f = *run->flight;
      exploring.push_back(f.exploring_speed_mps);
      to_m80.push_back(f.path_to_m80_m);
      stalls.push_back(f.stalls);
      speed.push_back(f.mean_speed_mps);
      length.push_back(f.path_length_m);
      motions.push_back(f.trajectories);
      mean_error.push_back(f.tracking_mean_m);
      max_error.push_back(f.tracking_max_m);
      for (const auto& reason : reasons) {
        const auto it = f.fallbacks.find(reason);
        const double n = it == f.fallbacks.end() ? 0.0 : it->second;
        fallbacks[reason].push_back(f.trajectories > 0 ? n / f.trajectories : 0.0);
      }
    }
    std::vector<Cell> cells = {meanStdCell(exploring), meanStdCell(to_m80),          meanStdCell(stalls),
                               meanStdCell(speed),     meanStdCell(length),          meanStdCell(motions),
                               meanStdCell(plan),      meanStdCell(mean_error, 100), meanStdCell(max_error, 100)};
    for (const auto& reason : reasons) cells.push_back(meanStdCell(fallbacks[reason], 100));
    cells.push_back(textCell(fmt::format("{}/{}", collisions, runs)));
    addRow(t,
           spec.label(group) + (without > 0 ? fmt::format(" ({} of {} runs without flight data)", without, runs) : ""),
           cells);
  }
  t.footnote =
      kMeanStdNote +
      ", from each run's flown states (trajectory.csv, at the render rate): v̄ until T_M80 is the path length "
      "flown until M reached 80 % over that time (runs that never did are left out), v̄ over the whole "
      "mission; path until T_M80 likewise; stalls: 30-s windows before T_M80 (or the budget) in which M grew by "
      "under 0.1 point (disjoint, at the evaluation period); motions: trajectories that move the robot (each "
      "replan is one); plan: the plan stage's wall time per simulated second; tracking error |flown − reference "
      "position| at the dynamics' output rate; fallbacks: "
      "trajectories whose configured back-end was replaced by `ramp`, by reason, in % of the trajectories that "
      "move the robot (turns in place excluded). Best in bold";
  return {t};
}

// A run counts as close where its least clearance leaves less than this between body and ground truth.
constexpr double kSafetyMargin = 0.02;  // [m]

std::vector<Table> safety(const SweepResults& results, const ReportSpec& spec, const TableSpec& table) {
  Table t;
  t.columns = {{"collisions"},
               {"least clearance [cm]", Better::Higher},
               {"min clearance [cm]", Better::Higher},
               {"p01 clearance [cm]", Better::Higher},
               {"below radius [s]", Better::Lower, 1},
               {"close runs"}};
  for (const auto& group : rowGroups(results, spec, table)) {
    std::vector<double> least, p01, below;
    size_t collisions = 0, runs = 0, without = 0, close = 0;
    for (const RunResult* run : results.runsOf(group)) {
      ++runs;
      collisions += run->collided;
      if (!run->clearance) {
        ++without;
        continue;
      }
      const ClearanceSummary& c = *run->clearance;
      least.push_back(c.min_m);
      p01.push_back(c.p01_m);
      below.push_back(c.below_radius_s);
      close += !(c.min_m >= c.body_radius_m + kSafetyMargin);
    }
    Cell lowest;
    if (!least.empty()) lowest.value = 100 * *std::min_element(least.begin(), least.end());
    const size_t measured = runs - without;
    addRow(t, spec.label(group) + (without > 0 ? fmt::format(" ({} of {} runs without clearance)", without, runs) : ""),
           {textCell(fmt::format("{}/{}", collisions, runs)), lowest, meanStdCell(least, 100), meanStdCell(p01, 100),
            meanStdCell(below), textCell(fmt::format("{}/{}", close, measured))});
  }
  t.footnote = kMeanStdNote +
               " of each run's figure, from every state the dynamics output: clearance is the distance from the "
               "body's centre to the nearest occupied ground-truth voxel (its cube); least: the smallest of any "
               "run; min and p01: each run's least and 1st percentile; below radius: time closer than the "
               "planner's collision radius; close runs: runs whose least clearance is under the body radius + " +
               fmt::format("{:.0f}", 100 * kSafetyMargin) + " cm (also where the body radius is unknown)";
  return {t};
}

std::vector<Table> ablation(const SweepResults& results, const ReportSpec& spec, const TableSpec& table) {
  Table t;
  t.columns = {{"T_C80 [min]"}, {"ΔT_C80 [%]"}, {"T_M80 [min]"}, {"ΔT_M80 [%]"}};
  for (const auto& group : rowGroups(results, spec, table)) {
    std::vector<Cell> cells;
    for (const Target& target : {kC80, kM80}) {
      const TargetTime time = timeTo(results, group, table.set, target);
      cells.push_back(timeCell(time));
      cells.push_back(group == table.reference
                          ? textCell("-")
                          : speedUpCell(timeTo(results, table.reference, table.set, target), time));
    }
    addRow(t, spec.label(group), cells);
  }
  t.footnote = kMeanStdNote + ", " + setWords(table.set) + ". ΔT: improvement over " + spec.label(table.reference) +
               ", T_reference / T − 1 of the mean times. " + kStarNote;
  return {t};
}

std::vector<Table> tables(const SweepResults& results, const ReportSpec& spec, const TableSpec& table) {
  switch (table.kind) {
    case TableSpec::Kind::Planning:
      return planning(results, spec, table);
    case TableSpec::Kind::MapTypes:
      return mapTypes(results, spec, table);
    case TableSpec::Kind::Gains:
      return gains(results, table);
    case TableSpec::Kind::Ablation:
      return ablation(results, spec, table);
    case TableSpec::Kind::Flight:
      return flight(results, spec, table);
    case TableSpec::Kind::Safety:
      return safety(results, spec, table);
  }
  return {};
}

}  // namespace

std::vector<TableText> tableTexts(const SweepResults& results, const ReportSpec& spec, const TableSpec& table) {
  std::vector<TableText> out;
  for (const Table& t : tables(results, spec, table)) out.push_back({markdown(t), csv(t), latex(t)});
  return out;
}

std::string tableMarkdown(const SweepResults& results, const ReportSpec& spec, const TableSpec& table) {
  std::string out;
  for (const TableText& t : tableTexts(results, spec, table)) out += (out.empty() ? "" : "\n") + t.markdown;
  return out;
}

std::string runsMarkdown(const SweepResults& results, const ReportSpec& spec) {
  Table t;
  t.columns = {{"group"}, {"runs"}, {"worlds"}, {"seeds"}, {"collisions"}};
  for (const Target& target : {kC50, kC80, kM50, kM80}) t.columns.push_back({fmt::format("reached {}", target.name)});
  for (const auto& group : spec.ordered(results.groups)) {
    const Runs runs = results.runsOf(group);
    size_t collided = 0;
    for (const RunResult* r : runs) collided += r->collided ? 1 : 0;
    std::vector<Cell> cells = {
        textCell("`" + group + "`"), textCell(std::to_string(runs.size())),
        textCell(fmt::format("{}", fmt::join(worldsOf(runs), ", "))),
        textCell(fmt::format("{}", fmt::join(seedsOf(runs), ", "))),
        textCell(fmt::format("{}/{} ({:.0f} %)", collided, runs.size(),
                             100.0 * static_cast<double>(collided) / static_cast<double>(runs.size())))};
    for (const Target& target : {kC50, kC80, kM50, kM80}) {
      const TargetTime time = timeTo(results, group, VoxelSet::All, target);
      cells.push_back(textCell(fmt::format("{}/{}", time.reached, time.runs)));
    }
    addRow(t, spec.label(group), cells);
  }
  t.footnote =
      "Collisions: runs that collided / runs (a collided run's metrics stay frozen until its budget). "
      "Reached: runs whose C or M reached 50 / 80 % over all observable voxels.";
  return markdown(t);
}

}  // namespace scx::experiments
