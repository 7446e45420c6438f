// scx report end to end: every figure kind drawn by gnuplot, report.md linking them, and the CLI.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <tuple>

#include <gtest/gtest.h>

#include "report_fixture.h"
#include "scx/core/config.h"
#include "scx/experiments/cli.h"
#include "scx/experiments/mission_outputs.h"
#include "scx/experiments/report.h"
#include "test_util.h"

using namespace scx;

namespace {

const char* kReport = R"(
title: Fixture study
labels: {sc/base: SC-Explorer, a3d/base: Active3D, oracle/base: Oracle}
tables:
  - {kind: planning, baseline: a3d/base, bound: oracle/base, caption: As tab:full.}
figures:
  - {kind: curves, name: full, metrics: [C, M], caption: As fig:full.}
  - {kind: curves, name: ig, metrics: [M], groups: [sc/base], dashed: [oracle/base]}
  - {kind: curves, name: fusion_coverage, metrics: [C], secondary: E, set: unobserved}
  - {kind: at_times, name: confidence, metrics: [C, P], times: [60, 150], x_label: tau_c,
     x: {sc/base: 0.1, a3d/base: 0, oracle/base: 0.2}}
)";

int cli(std::vector<std::string> args) {
  args.insert(args.begin(), "scx");
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  return experiments::runCli(static_cast<int>(argv.size()), argv.data());
}

}  // namespace

TEST(ReportFigures, EveryKindIsDrawnAndLinkedFromReportMd) {
  const std::string dir = test::tempPath("report_figures");
  test::writeFixtureSweep(dir, test::fixtureRuns(), experiments::yamlToJson(YAML::Load(kReport)),
                          "scx sweep --config fixture.yaml --out " + dir);
  const std::string out = dir + "/report";
  const auto outcome = experiments::writeReport(dir, out, {false, "scx report --in in --out out"});
  const std::vector<std::string> pngs = {
      "full_C.png", "full_M.png", "ig_M.png", "fusion_coverage_C.png", "confidence_t60s.png", "confidence_t150s.png"};
  ASSERT_EQ(outcome.figures.size(), pngs.size());
  const std::string md = core::readText(out + "/report.md");
  for (size_t i = 0; i < pngs.size(); ++i) {
    EXPECT_EQ(outcome.figures[i], out + "/" + pngs[i]);
    EXPECT_GT(std::filesystem::file_size(out + "/" + pngs[i]), 1000u) << pngs[i];
    EXPECT_NE(md.find("![" + pngs[i] + "](" + pngs[i] + ")"), std::string::npos) << pngs[i];
  }
  for (const char* text :
       {"# Fixture study", "- sweep file: `fixture.yaml`", "- sweep: `scx sweep --config fixture.yaml",
        "- report: `scx report --in in", "- worlds: w0, w1", "- seeds: 0, 1", "As tab:full.", "As fig:full.",
        "| SC-Explorer | **2.5**",
        "over the runs of each curve, pooled over worlds and seeds: SC-Explorer 2, Active3D 2, Oracle 1. Time in "
        "minutes",
        "over the runs of each curve, pooled over worlds and seeds: SC-Explorer 2, Oracle 1.",
        "over the runs of each point, pooled over worlds and seeds: Active3D 2, SC-Explorer 2, Oracle 1."})
    EXPECT_NE(md.find(text), std::string::npos) << text;
  // The oracle pairs with SC-Explorer: same colour, dashed; E of the coverage figure dotted on y2.
  const std::string ig = core::readText(out + "/ig_M.gp");
  EXPECT_NE(ig.find("index 1 using 1:2 with lines lw 2 dt 2 lc 1 title 'Oracle' noenhanced"), std::string::npos) << ig;
  EXPECT_NE(ig.find("set title 'measured volume M (SC-Explorer 2, Oracle 1)'"), std::string::npos) << ig;
  EXPECT_NE(core::readText(out + "/fusion_coverage_C.gp").find("dt 3 lc 1 axes x1y2 title 'SC-Explorer E' noenhanced"),
            std::string::npos);
  // At 150 s, between evaluations, along tau_c: C of a3d/base (0) is 60 and 35 %, of sc/base (0.1)
  // 85 and 75 %, of the oracle (0.2, one run) 100 %.
  std::istringstream data(core::readText(out + "/confidence_t150s.dat"));
  std::string line;
  std::getline(data, line);
  EXPECT_EQ(line, "# C");
  for (const auto& [x, mean, std] : {std::tuple{0.0, 47.5, 17.6776695}, {0.1, 80.0, 7.0710678}, {0.2, 100.0, NAN}}) {
    double px = 0, pmean = 0;
    std::string pstd;
    data >> px >> pmean >> pstd;
    EXPECT_NEAR(px, x, 1e-9);
    EXPECT_NEAR(pmean, mean, 1e-9);
    if (std::isnan(std))
      EXPECT_EQ(pstd, "NaN");
    else
      EXPECT_NEAR(std::stod(pstd), std, 1e-6);
  }
}

TEST(ReportFigures, ATimeBeyondTheRunsGivesNoFigureAndANote) {
  const std::string dir = test::tempPath("report_late");
  test::writeFixtureSweep(dir, test::fixtureRuns(), experiments::yamlToJson(YAML::Load(R"(
figures: [{kind: at_times, name: late, metrics: [C], times: [60, 600], x: {sc/base: 0}}]
)")));
  const auto outcome = experiments::writeReport(dir, dir + "/report", {});
  ASSERT_EQ(outcome.figures.size(), 1u);
  EXPECT_NE(outcome.figures[0].find("late_t60s.png"), std::string::npos);
  EXPECT_NE(
      std::find(outcome.notes.begin(), outcome.notes.end(),
                "report.figures[0].times: no figure at t = 600 s, beyond run sc__base__w0__seed0 (evaluated to 180 s)"),
      outcome.notes.end());
  EXPECT_NE(core::readText(outcome.markdown).find("no figure at t = 600 s"), std::string::npos);
}

TEST(ReportFigures, TheCliWritesTheDefaultReportAndRefusesAnEmptyDirectory) {
  const std::string dir = test::tempPath("report_cli");
  test::writeFixtureSweep(dir, test::fixtureRuns());
  ASSERT_EQ(cli({"report", "--in", dir, "--out", dir + "/report"}), 0);
  const std::string md = core::readText(dir + "/report/report.md");
  EXPECT_NE(md.find("## Planning performance"), std::string::npos);
  EXPECT_NE(md.find("![curves_C.png](curves_C.png)"), std::string::npos);
  EXPECT_NE(md.find("- sweep: command not recorded in sweep.json"), std::string::npos);
  const std::string empty = test::tempPath("report_cli_empty");
  core::makeDirectories(empty);
  EXPECT_EQ(cli({"report", "--in", empty, "--out", empty + "/report"}), 2);
}

// Every table also as CSV (unrounded numbers) and LaTeX (booktabs), linked from report.md; a paper
// label is cited with its quantity and section, never as a LaTeX reference.
TEST(ReportFigures, TablesAreAlsoCsvAndLatex) {
  const std::string dir = test::tempPath("report_tables_files");
  test::writeFixtureSweep(dir, test::fixtureRuns(), experiments::yamlToJson(YAML::Load(kReport)));
  const std::string out = dir + "/report";
  experiments::writeReport(dir, out, {});
  const std::string md = core::readText(out + "/report.md");
  EXPECT_NE(md.find("[table1.csv](table1.csv), [table1.tex](table1.tex)"), std::string::npos) << md;
  const std::string csv = core::readText(out + "/table1.csv");
  EXPECT_EQ(csv.rfind("row,T_C80 [min],T_C80 [min] std,T_C80 [min] note,", 0), 0u) << csv;
  EXPECT_NE(csv.find("\nSC-Explorer,2.5,0.70710678118654"), std::string::npos) << csv;
  const std::string tex = core::readText(out + "/table1.tex");
  for (const char* text : {"\\begin{tabular}{lrrrrrr}", "\\toprule", "\\midrule", "\\bottomrule",
                           "SC-Explorer & \\textbf{2.5} $\\pm$ 0.7", "Sec. V-C, eq:metric\\_expected"})
    EXPECT_NE(tex.find(text), std::string::npos) << text << "\n" << tex;
  EXPECT_EQ(tex.find("\\ref"), std::string::npos);
  EXPECT_NE(md.find("expected performance E_f, Sec. V-C, eq:metric_expected"), std::string::npos);
}
