// scx report's numbers on hand-made sweeps: loading, statistics, the tables' layouts and marks, the
// report section's schema, and bad inputs refused with named errors.
#include <cmath>
#include <filesystem>
#include <sstream>

#include <gtest/gtest.h>

#include "report_fixture.h"
#include "scx/core/error.h"
#include "scx/experiments/group_stats.h"
#include "scx/experiments/report.h"
#include "scx/experiments/report_spec.h"
#include "scx/experiments/report_tables.h"
#include "scx/experiments/run_results.h"
#include "test_util.h"

using namespace scx;
using namespace scx::experiments;

namespace {

ReportSpec specOf(const std::string& yaml) { return readReportSpec(YAML::Load(yaml), "report"); }

// The Markdown row of `label` in `table` ("" when absent).
std::string row(const std::string& table, const std::string& label) {
  std::istringstream in(table);
  for (std::string line; std::getline(in, line);)
    if (line.rfind("| " + label + " |", 0) == 0) return line;
  return "";
}

// The second Markdown table of `text` (a planning table's speed-ups).
std::string secondTable(const std::string& text) { return text.substr(text.find("\n\n| |") + 2); }

SweepResults fixture(const std::string& name, const nlohmann::json& report = nullptr) {
  const std::string dir = test::tempPath(name);
  test::writeFixtureSweep(dir, test::fixtureRuns(), report);
  return loadSweepResults(dir, false);
}

const char* kLabels = "labels: {sc/base: SC-Explorer, a3d/base: Active3D, oracle/base: Oracle}\n";

}  // namespace

TEST(ReportStats, MeanSampleStdTargetTimesAndSpeedUps) {
  const MeanStd m = meanStd({1, 2, std::nan(""), 3});
  EXPECT_EQ(m.n, 3u);
  EXPECT_DOUBLE_EQ(m.mean, 2.0);
  EXPECT_DOUBLE_EQ(m.std, 1.0);
  EXPECT_TRUE(std::isnan(meanStd({4}).std));

  const SweepResults r = fixture("report_stats");
  ASSERT_EQ(r.groups, (std::vector<std::string>{"sc/base", "a3d/base", "oracle/base"}));
  const TargetTime sc = targetTime(r.runsOf("sc/base"), VoxelSet::All, &MapMetrics::C, 0.8);
  EXPECT_DOUBLE_EQ(sc.seconds.mean, 150.0);
  EXPECT_TRUE(sc.allReached());
  // a3d/base never reaches 80 %: both runs count at the 180 s budget.
  const TargetTime a3d = targetTime(r.runsOf("a3d/base"), VoxelSet::All, &MapMetrics::C, 0.8);
  EXPECT_EQ(a3d.reached, 0u);
  EXPECT_DOUBLE_EQ(a3d.seconds.mean, 180.0);
  EXPECT_DOUBLE_EQ(speedUp(a3d.seconds.mean, sc.seconds.mean), 0.2);
  // eq:metric_expected by trapezoids over [0, 180] s: 105 / 180 and 90 / 180.
  EXPECT_DOUBLE_EQ(expectedValue(r.runsOf("sc/base"), VoxelSet::All, &MapMetrics::C).mean, (105.0 + 90.0) / 360.0);
  EXPECT_DOUBLE_EQ(finalValue(r.runsOf("sc/base"), VoxelSet::Unobserved, &MapMetrics::C).mean, 0.425);
  EXPECT_EQ(r.runs.front().commit, "f00d");  // the commit that made the run, from its summary
}

TEST(ReportStats, RunsAtOtherTimesAreInterpolatedAndNoted) {
  const std::string dir = test::tempPath("report_grid");
  test::writeFixtureSweep(dir, {{"sc__base__w0__seed0", {0, 60, 120, 180}, {0, 0.5, 0.8, 0.9}},
                                {"sc__base__w0__seed1", {0, 90, 180}, {0, 0.6, 0.9}},
                                {"sc__short__w0__seed0", {0, 60, 120, 180}, {0, 0.5, 0.8, 0.9}},
                                {"sc__short__w0__seed1", {0, 60, 120}, {0, 0.2, 0.4}, 120}});
  const SweepResults r = loadSweepResults(dir, false);
  const Curve c = meanCurve(r.runsOf("sc/base"), VoxelSet::All, &MapMetrics::C);
  EXPECT_EQ(c.time, (std::vector<double>{0, 60, 90, 120, 180}));
  // The second run at 60 s is 0.4 (two thirds of the way to 0.6), at 120 s 0.7.
  EXPECT_NEAR(c.mean[1], 0.45, 1e-12);
  EXPECT_NEAR(c.mean[2], (0.65 + 0.6) / 2, 1e-12);
  EXPECT_NEAR(c.mean[3], 0.75, 1e-12);
  EXPECT_NEAR(c.std[4], 0.0, 1e-12);
  EXPECT_NE(commonTimesNote("sc/base", r.runsOf("sc/base")).find("interpolated linearly onto 5 common times"),
            std::string::npos);
  // A run with a shorter budget cuts the group's curves at its end.
  EXPECT_EQ(meanCurve(r.runsOf("sc/short"), VoxelSet::All, &MapMetrics::C).time, (std::vector<double>{0, 60, 120}));
  EXPECT_NE(commonTimesNote("sc/short", r.runsOf("sc/short"))
                .find("its curves end at 120 s, where run sc__short__w0__seed1 ends"),
            std::string::npos);
  EXPECT_EQ(commonTimesNote("sc/base", {r.runsOf("sc/base")[0]}), "");
  EXPECT_NE(test::errorOf([&] {
              valueAt(*r.runsOf("sc/short")[1], VoxelSet::All, &MapMetrics::C, 150);
            }).find("run sc__short__w0__seed1: t = 150 s is outside its evaluations (0 to 120 s)"),
            std::string::npos);
}

TEST(ReportStats, ARunThatStopsShortOfItsBudgetIsLeftOutAndNoted) {
  const std::string dir = test::tempPath("report_short");
  test::writeFixtureSweep(dir, {{"sc__base__w0__seed0", {0, 60, 120, 180}, {0, 0.5, 0.8, 0.9}},
                                {"sc__base__w0__seed1", {0, 60}, {0, 0.5}}});
  const SweepResults r = loadSweepResults(dir, false);
  ASSERT_EQ(r.runs.size(), 1u);
  ASSERT_EQ(r.notes.size(), 1u);
  EXPECT_EQ(r.notes[0], "run sc__base__w0__seed1 left out: its metrics.csv ends at 60 s, before its budget of 180 s");
}

TEST(ReportTables, PlanningWithStarsBoldBoundAndSpeedUps) {
  const SweepResults r = fixture("report_planning");
  const ReportSpec spec =
      specOf(std::string(kLabels) + "tables: [{kind: planning, baseline: a3d/base, bound: oracle/base}]");
  const std::string md = tableMarkdown(r, spec, spec.tables[0]);
  EXPECT_EQ(row(md, "SC-Explorer"),
            "| SC-Explorer | **2.5** ± 0.7 | **1.5** ± 0.7 | **2.5** ± 0.7 | **1.5** ± 0.7 | **54.2** ± 5.9 | **54.2** "
            "± 5.9 |");
  EXPECT_EQ(row(md, "Active3D"),
            "| Active3D | -\\* | 2.5\\* ± 0.7 | -\\* | 2.5\\* ± 0.7 | 30.8 ± 10.6 | 30.8 ± 10.6 |");
  EXPECT_EQ(row(md, "Oracle"), "| Oracle | _1.0_ | _1.0_ | _1.0_ | _1.0_ | _80.0_ | _80.0_ |");
  // Speed-ups T_a3d / T - 1 with a3d's unreached runs at the budget: 180 / 150 - 1, 150 / 90 - 1.
  const std::string speed_ups = secondTable(md);
  EXPECT_EQ(row(speed_ups, "SC-Explorer"), "| SC-Explorer | **20.0**\\* | **66.7**\\* | **20.0**\\* | **66.7**\\* |");
  EXPECT_EQ(row(speed_ups, "Oracle"), "| Oracle | _200.0_\\* | _150.0_\\* | _200.0_\\* | _150.0_\\* |");
  EXPECT_EQ(row(speed_ups, "Active3D"), "");
}

TEST(ReportTables, MapTypesOnUnobservedVoxels) {
  const SweepResults r = fixture("report_map_types");
  const ReportSpec spec =
      specOf(std::string(kLabels) + "tables: [{kind: map_types, set: unobserved, rows: [sc/base]}]");
  const std::string md = tableMarkdown(r, spec, spec.tables[0]);
  EXPECT_NE(md.find("| | F_E [%] | E_E [%] | F_P [%] | E_P [%] | F_C [%] | E_C [%] |"), std::string::npos);
  EXPECT_EQ(row(md, "SC-Explorer"),
            "| SC-Explorer | **50.0** ± 0.0 | **50.0** ± 0.0 | **50.0** ± 0.0 | **50.0** ± 0.0 | **42.5** ± 3.5 | "
            "**27.1** ± 2.9 |");
  EXPECT_EQ(row(md, "Active3D"), "");
}

TEST(ReportTables, GainsColumnGroupsAndAblationDeltas) {
  const SweepResults r = fixture("report_gains");
  const ReportSpec spec = specOf(std::string(kLabels) +
                                 "tables:\n"
                                 "  - {kind: gains, columns: [Network, Oracle], rows: [{label: SC, groups: [sc/base, "
                                 "oracle/base]}, {label: Exp, groups: [a3d/base, a3d/base]}]}\n"
                                 "  - {kind: ablation, reference: sc/base, rows: [sc/base, a3d/base]}\n");
  const std::string gains = tableMarkdown(r, spec, spec.tables[0]);
  EXPECT_NE(gains.find("| | Network T_M80 [min] | Network T_M50 [min] | Network E_M [%] | Oracle T_M80 [min] |"),
            std::string::npos);
  EXPECT_EQ(row(gains, "SC"), "| SC | **2.5** ± 0.7 | **1.5** ± 0.7 | **54.2** ± 5.9 | **1.0** | **1.0** | **80.0** |");
  EXPECT_EQ(row(gains, "Exp"), "| Exp | -\\* | 2.5\\* ± 0.7 | 30.8 ± 10.6 | -\\* | 2.5\\* ± 0.7 | 30.8 ± 10.6 |");
  // dT = T_sc / T - 1 = 150 / 180 - 1; no bold, as the paper's tab:ablation.
  const std::string ablation = tableMarkdown(r, spec, spec.tables[1]);
  EXPECT_EQ(row(ablation, "SC-Explorer"), "| SC-Explorer | 2.5 ± 0.7 | - | 2.5 ± 0.7 | - |");
  EXPECT_EQ(row(ablation, "Active3D"), "| Active3D | -\\* | -16.7\\* | -\\* | -16.7\\* |");
}

TEST(ReportTables, FlightSpeedsStallsPlanningTrackingAndFallbacksPerGroup) {
  const auto flight = [](double exploring, double to_m80, int stalls, double speed, double length, double mean,
                         double max, double trajectories, int limits) {
    const auto unless_negative = [](double v) { return v < 0 ? nlohmann::json(nullptr) : nlohmann::json(v); };
    return nlohmann::json{{"path_length_m", length},
                          {"mean_speed_mps", speed},
                          {"exploring_speed_mps", unless_negative(exploring)},
                          {"path_to_m80_m", unless_negative(to_m80)},
                          {"stalls", stalls},
                          {"tracking_error_m", {{"mean", mean}, {"max", max}}},
                          {"trajectories", trajectories},
                          {"fallbacks", {{"solver", 0}, {"collision", 1}, {"limits", limits}}}};
  };
  auto runs = test::fixtureRuns();
  runs[0].flight = flight(0.9, 130, 0, 0.8, 144, 0.01, 0.05, 20, 0);
  runs[1].flight = flight(0.7, 100, 2, 0.6, 108, 0.03, 0.07, 10, 2);
  runs[2].flight = flight(-1, -1, 1, 0.5, 90, 0.02, 0.04, 50, 0);  // never reached M = 80 %
  runs[0].plan_s = 1.8;                                            // 10 ms per simulated second of the 180-s budget
  runs[1].plan_s = 3.6;
  const std::string dir = test::tempPath("report_flight");
  test::writeFixtureSweep(dir, runs);
  const SweepResults r = loadSweepResults(dir, false);
  const ReportSpec spec = specOf(std::string(kLabels) + "tables: [{kind: flight}]");
  const std::string md = tableMarkdown(r, spec, spec.tables[0]);
  EXPECT_NE(md.find("| | v̄ until T_M80 [m/s] | path until T_M80 [m] | stalls | v̄ [m/s] | path [m] | motions | "
                    "plan [ms/s] | tracking mean [cm] | tracking max [cm] | "
                    "fallbacks: solver [%] | fallbacks: collision [%] | fallbacks: limits [%] | collisions |"),
            std::string::npos)
      << md;
  // Fallbacks per run: collision 1/20 and 1/10 (5 and 10 %), limits 0 and 2/10 (0 and 20 %).
  EXPECT_EQ(
      row(md, "SC-Explorer"),
      "| SC-Explorer | **0.80** ± 0.14 | **115.0** ± 21.2 | **1.0** ± 1.4 | **0.70** ± 0.14 | 126.0 ± 25.5 | "
      "15.0 ± 7.1 | **15.0** ± 7.1 | **2.0** ± 1.4 | 6.0 ± 1.4 | **0.0** ± 0.0 | 7.5 ± 3.5 | 10.0 ± 14.1 | 0/2 |");
  EXPECT_EQ(row(md, "Active3D (1 of 2 runs without flight data)"),
            "| Active3D (1 of 2 runs without flight data) | n/a | n/a | **1.0** | 0.50 | 90.0 | 50.0 | n/a | **2.0** | "
            "**4.0** | "
            "**0.0** | **2.0** | **0.0** | 1/2 |");
}

TEST(ReportTables, SafetyClearancePerGroup) {
  const auto clearance = [](double min, double p01, double below) {
    return nlohmann::json{{"min_m", min}, {"p01_m", p01}, {"below_radius_s", below}};
  };
  auto runs = test::fixtureRuns();
  runs[0].clearance = clearance(0.30, 0.34, 1.0);
  runs[1].clearance = clearance(0.26, 0.32, 3.0);  // within 2 cm of the 0.25-m body
  runs[2].clearance = clearance(0.40, 0.45, 0.0);
  runs[3].clearance = clearance(0.28, 0.30, 2.0);  // no body radius in its config: counted close
  for (int i : {0, 1, 2}) runs[i].body_radius = 0.25;
  const std::string dir = test::tempPath("report_safety");
  test::writeFixtureSweep(dir, runs);
  const SweepResults r = loadSweepResults(dir, false);
  const ReportSpec spec = specOf(std::string(kLabels) + "tables: [{kind: safety}]");
  const std::string md = tableMarkdown(r, spec, spec.tables[0]);
  EXPECT_NE(md.find("| | collisions | least clearance [cm] | min clearance [cm] | p01 clearance [cm] | "
                    "below radius [s] | close runs |"),
            std::string::npos)
      << md;
  EXPECT_EQ(row(md, "SC-Explorer"), "| SC-Explorer | 0/2 | 26.0 | 28.0 ± 2.8 | 33.0 ± 1.4 | 2.0 ± 1.4 | 1/2 |");
  EXPECT_EQ(row(md, "Active3D"),
            "| Active3D | 1/2 | **28.0** | **34.0** ± 8.5 | **37.5** ± 10.6 | **1.0** ± 1.4 | 1/2 |");
  EXPECT_EQ(row(md, "Oracle (1 of 1 runs without clearance)"),
            "| Oracle (1 of 1 runs without clearance) | 0/1 | n/a | n/a | n/a | n/a | 0/0 |");
}

TEST(ReportTables, RunsPerGroupWorldsSeedsCollisionsAndTargetsReached) {
  const SweepResults r = fixture("report_runs");
  const std::string md = runsMarkdown(r, specOf(kLabels));
  EXPECT_EQ(row(md, "Active3D"), "| Active3D | `a3d/base` | 2 | w0, w1 | 0, 1 | 1/2 (50 %) | 1/2 | 0/2 | 1/2 | 0/2 |");
  EXPECT_EQ(row(md, "SC-Explorer"), "| SC-Explorer | `sc/base` | 2 | w0 | 0, 1 | 0/2 (0 %) | 2/2 | 2/2 | 2/2 | 2/2 |");
  EXPECT_NE(runsMarkdown(r, specOf("labels: {sc/base: 'a|b'}")).find("| a\\|b | `sc/base` |"), std::string::npos);
}

TEST(ReportMarkdown, LinksToItsOwnFilesGoThroughTheFolderItIsReadFrom) {
  EXPECT_EQ(withLinksUnder("![full_C.png](full_C.png)\nAs files: [table1.csv](table1.csv), [table1.tex](table1.tex).\n"
                           "see [the paper](https://x.org/a.pdf), [up](../README.md), [notes](#notes)",
                           "paper_scale"),
            "![full_C.png](paper_scale/full_C.png)\nAs files: [table1.csv](paper_scale/table1.csv), "
            "[table1.tex](paper_scale/table1.tex).\nsee [the paper](https://x.org/a.pdf), [up](../README.md), "
            "[notes](#notes)");
}

TEST(ReportSpec, OrderLabelsAndTheRoundTripThroughSweepJson) {
  const char* yaml = R"(
title: Full systems
labels: {sc/base: SC-Explorer, sc/tau10: "10"}
order: [oracle/base]
tables: [{kind: ablation, reference: sc/base, rows: [sc/base, sc/tau10]}]
figures:
  - {kind: at_times, name: confidence, metrics: [R_o, P], times: [60, 600], x: {sc/base: 0, sc/tau10: 0.1}}
  - {kind: curves, name: ig, metrics: [M], groups: [sc/base], dashed: [oracle/base], secondary: E, set: unobserved}
)";
  const ReportSpec direct = specOf(yaml);
  const ReportSpec spec = readReportSpec(yamlToJson(YAML::Load(yaml)), "report");
  for (const ReportSpec* s : {&direct, &spec}) {
    EXPECT_EQ(s->title, "Full systems");
    EXPECT_EQ(s->label("sc/tau10"), "10");
    EXPECT_EQ(s->label("a3d/base"), "a3d/base");
    ASSERT_EQ(s->figures.size(), 2u);
    EXPECT_EQ(s->figures[0].x.at("sc/tau10"), 0.1);
    EXPECT_EQ(s->figures[0].times, (std::vector<double>{60, 600}));
    EXPECT_EQ(s->figures[1].dashed, (std::vector<std::string>{"oracle/base"}));
    EXPECT_EQ(s->figures[1].set, VoxelSet::Unobserved);
  }
  const SweepResults r = fixture("report_order");
  EXPECT_EQ(spec.ordered(r.groups), (std::vector<std::string>{"oracle/base", "sc/base", "a3d/base"}));
  EXPECT_EQ(test::errorOf([&] {
              checkReportGroups(spec, {"sc/base", "sc/base", "a3d/base", "oracle/base"});
            }),
            "report.tables[0].rows: no runs of group 'sc/tau10' (groups: sc/base, a3d/base, oracle/base)");
}

TEST(ReportSpec, SkippingMissingRunsLeavesOutWhatNamesAGroupWithoutRuns) {
  const ReportSpec spec = specOf(R"(
order: [oracle/base, sc/base]
tables:
  - {kind: planning, baseline: a3d/base, bound: oracle/base, rows: [sc/base, sc/tau10, a3d/base]}
  - {kind: gains, columns: [Net, Oracle], rows: [{label: SC, groups: [sc/base, oracle/base]}]}
  - {kind: ablation, reference: oracle/base}
  - {kind: planning}
figures:
  - {kind: curves, name: c, metrics: [C], groups: [sc/base, sc/tau10, a3d/base], dashed: [a3d/base, sc/base, oracle/base]}
  - {kind: at_times, name: t, metrics: [C], times: [60], x: {sc/base: 0, sc/tau10: 0.1}}
  - {kind: at_times, name: u, metrics: [C], times: [60], x: {oracle/base: 0}}
)");
  const std::vector<std::string> groups{"sc/base", "a3d/base"};
  std::vector<std::string> notes;
  const ReportSpec kept = withoutMissingGroups(spec, groups, notes);
  EXPECT_EQ(notes,
            (std::vector<std::string>{
                "report.tables[0].bound left out: no finished runs of group 'oracle/base'",
                "report.tables[0]: the row of 'sc/tau10' left out: no finished runs of group 'sc/tau10'",
                "report.tables[1]: the row of 'SC' left out: no finished runs of group 'oracle/base'",
                "report.tables[1] left out: none of its rows has finished runs",
                "report.tables[2] left out: no finished runs of group 'oracle/base'",
                "report.figures[0]: the curve of 'sc/tau10' (dashed 'sc/base') left out: no finished runs of "
                "group 'sc/tau10'",
                "report.figures[0]: the curve of 'a3d/base' (dashed 'oracle/base') left out: no finished runs of "
                "group 'oracle/base'",
                "report.figures[1].x: 'sc/tau10' left out: no finished runs of group 'sc/tau10'",
                "report.figures[2].x: 'oracle/base' left out: no finished runs of group 'oracle/base'",
                "report.figures[2] left out: none of its curves has finished runs"}));
  EXPECT_EQ(kept.order, (std::vector<std::string>{"sc/base"}));
  ASSERT_EQ(kept.tables.size(), 2u);
  EXPECT_EQ(kept.tables[0].baseline, "a3d/base");
  EXPECT_EQ(kept.tables[0].bound, "");
  ASSERT_EQ(kept.tables[0].rows.size(), 2u);
  EXPECT_EQ(kept.tables[0].rows[1].groups, (std::vector<std::string>{"a3d/base"}));
  EXPECT_TRUE(kept.tables[1].rows.empty());  // listed none: every group, as before
  ASSERT_EQ(kept.figures.size(), 2u);
  EXPECT_EQ(kept.figures[0].groups, (std::vector<std::string>{"sc/base"}));
  EXPECT_EQ(kept.figures[0].dashed, (std::vector<std::string>{"a3d/base"}));
  EXPECT_EQ(kept.figures[1].x, (std::map<std::string, double>{{"sc/base", 0.0}}));
  EXPECT_NO_THROW(checkReportGroups(kept, groups));
}

TEST(ReportSpec, MistakesAreNamedByTheirPath) {
  auto error = [](const std::string& yaml) { return test::errorOf([&] { specOf(yaml); }); };
  EXPECT_EQ(error("tables: [{kind: planing}]"),
            "report.tables[0].kind: unknown value 'planing'; expected one of planning, map_types, gains, ablation, "
            "flight, safety");
  EXPECT_EQ(error("tables: [{kind: planning, rows: [sc_base]}]"),
            "report.tables[0].rows[0]: 'sc_base' is not a group; expected <scenario>/<variant>");
  EXPECT_EQ(error("tables: [{kind: ablation}]"), "report.tables[0].reference: required (a group <scenario>/<variant>)");
  EXPECT_EQ(error("tables: [{kind: map_types, reference: a/b}]"), "report.tables[0].reference: unknown key");
  EXPECT_EQ(error("tables: [{kind: gains, columns: [N, O], rows: [{label: x, groups: [a/b]}]}]"),
            "report.tables[0].rows[0].groups: 1 groups for 2 columns");
  EXPECT_EQ(error("figures: [{kind: curves, name: c, metrics: [Q]}]"),
            "report.figures[0].metrics[0]: unknown metric 'Q'; expected one of E, C, M, P, P_f, P_o, R_f, R_o");
  EXPECT_EQ(error("figures: [{kind: curves, name: c, metrics: [C], times: [60]}]"),
            "report.figures[0].times: unknown key");
  EXPECT_EQ(error("figures: [{kind: curves, name: 'a b', metrics: [C]}]"),
            "report.figures[0].name: required, letters, digits, '_' and '-' only (it names the PNG files)");
  EXPECT_EQ(error("figures: [{kind: curves, name: c, metrics: [C], groups: [a/b], dashed: [a/c, a/d]}]"),
            "report.figures[0].dashed: 2 dashed groups for 1 groups (they pair position by position)");
  EXPECT_EQ(error("figures: [{kind: at_times, name: c, metrics: [C], times: [60]}]"),
            "report.figures[0].x: a mapping of group: parameter value is required");
  EXPECT_EQ(error("figures: [{kind: curves, name: c, metrics: [C]}, {kind: curves, name: c, metrics: [M]}]"),
            "report.figures[1].name: 'c' names another figure too");
  EXPECT_EQ(error("tabels: []"), "report.tabels: unknown key");
  // No section (or `report: ~`) is the default report.
  EXPECT_EQ(readReportSpec(YAML::Node(), "report").tables.size(), 1u);
  EXPECT_EQ(readReportSpec(nlohmann::json(), "report").figures.at(0).metrics, (std::vector<std::string>{"C", "M"}));
}

TEST(ReportInputs, MissingAndMalformedFilesAreNamed) {
  const std::string empty = test::tempPath("report_empty");
  core::makeDirectories(empty);
  EXPECT_NE(test::errorOf([&] { loadSweepResults(empty, false); }).find(empty + "/sweep.json: missing"),
            std::string::npos);

  const std::string dir = test::tempPath("report_bad");
  test::writeFixtureSweep(dir, test::fixtureRuns());
  const std::string run = dir + "/runs/sc__base__w0__seed1";
  // A run without its completion marker is not finished, whatever else its folder holds.
  std::filesystem::remove(run + "/complete.json");
  EXPECT_NE(test::errorOf([&] { loadSweepResults(dir, false); }).find(run + "/complete.json: missing"),
            std::string::npos);
  const SweepResults skipped = loadSweepResults(dir, true);
  EXPECT_EQ(skipped.runs.size(), 4u);
  EXPECT_EQ(skipped.notes,
            (std::vector<std::string>{
                "run sc__base__w0__seed1 left out: it is not finished (not run yet, stopped or failed)"}));
  experiments::markRunFinished(run, {});

  core::writeTextAtomic(run + "/summary.json", "{\"budget_s\": 180,");
  EXPECT_EQ(test::errorOf([&] { loadSweepResults(dir, false); }).rfind(run + "/summary.json: malformed JSON", 0), 0u);
  core::writeTextAtomic(run + "/summary.json", "{\"collisions\": 0}");
  EXPECT_EQ(test::errorOf([&] { loadSweepResults(dir, false); }),
            run + "/summary.json: 'budget_s' missing or not a number");
  core::writeTextAtomic(run + "/summary.json", "{\"collisions\": 0, \"budget_s\": 180}");

  const std::string csv = run + "/metrics.csv";
  const std::string good = core::readText(csv);
  core::writeTextAtomic(csv, good.substr(0, good.find('\n')) + "\n0.000,abc\n");
  EXPECT_EQ(test::errorOf([&] { loadSweepResults(dir, false); }), csv + ":2: 2 values, the header has 17");
  std::string bad = good;
  bad.replace(bad.find("60.000,"), 6, "nope!");
  core::writeTextAtomic(csv, bad);
  EXPECT_EQ(test::errorOf([&] { loadSweepResults(dir, false); }), csv + ":3: 'nope!' is not a number");
  bad = good;
  bad.replace(bad.find("120.000,"), 7, "030.000");
  core::writeTextAtomic(csv, bad);
  EXPECT_EQ(test::errorOf([&] { loadSweepResults(dir, false); }),
            csv + ":4: time 030.000 does not follow the previous row's");
  core::writeTextAtomic(csv, "time_s,E,C\n0,1,1\n");
  EXPECT_EQ(test::errorOf([&] { loadSweepResults(dir, false); }), csv + ": no column 'unobserved_E' in the header");

  const std::string ids = test::tempPath("report_ids");
  test::writeFixtureSweep(ids, {{"sc__base__seed0", {0}, {0}, 0}});
  EXPECT_EQ(test::errorOf([&] { loadSweepResults(ids, false); }),
            "run id 'sc__base__seed0': expected <scenario>__<variant>__<world>__seed<k>");
  const std::string none = test::tempPath("report_none");
  test::writeFixtureSweep(none, {});
  EXPECT_EQ(test::errorOf([&] { loadSweepResults(none, false); }), none + "/sweep.json: no finished runs to report");
}

TEST(ReportInputs, AReportSectionThatNamesAbsentGroupsNamesSweepJson) {
  const std::string dir = test::tempPath("report_absent");
  test::writeFixtureSweep(dir, test::fixtureRuns(),
                          nlohmann::json::parse(R"({"tables": [{"kind": "planning", "baseline": "x/y"}]})"));
  EXPECT_EQ(
      test::errorOf([&] { writeReport(dir, dir + "/report", {}); }),
      dir + "/sweep.json: report.tables[0].baseline: no runs of group 'x/y' (groups: sc/base, a3d/base, oracle/base)");
  // Skipping missing runs, the table is written without the speed-ups, and the note says why.
  ReportOptions skip;
  skip.skip_missing = true;
  const ReportOutcome outcome = writeReport(dir, dir + "/report", skip);
  EXPECT_EQ(outcome.notes.front(), "report.tables[0].baseline left out: no finished runs of group 'x/y'");
  EXPECT_EQ(core::readText(outcome.markdown).find("Speed-up over"), std::string::npos);
}
