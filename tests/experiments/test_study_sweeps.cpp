// The one-seed smoke version of every study in experiments/sweeps/ (issue 8): its first world and
// seed with 10-second missions in a small world, each run a real `scx explore` process, and its report.
#include <filesystem>

#include <gtest/gtest.h>

#include "scx/experiments/report.h"
#include "scx/experiments/sweep.h"
#include "test_util.h"

using namespace scx;

namespace {

class StudySweep : public ::testing::TestWithParam<const char*> {};

}  // namespace

TEST_P(StudySweep, SmokeVersionRuns) {
  // Sweeps name world files and models relative to the repository root, where they are run from.
  std::filesystem::current_path(SCX_SOURCE_DIR);
  const auto full = experiments::loadSweep(std::string("experiments/sweeps/") + GetParam() + ".yaml");
  ASSERT_FALSE(full.runs.empty());
  const auto spec = experiments::selectRuns(full, {full.runs.front().world}, {full.runs.front().seed});
  experiments::SweepOptions options;
  options.jobs = 2;
  options.scx_binary = SCX_BINARY;
  options.extra_overrides = {"mission.budget_s=10", "mission.eval_period=5", "world.generator.size=6,5"};
  const std::string out = test::tempPath(std::string("smoke_") + GetParam());
  const auto outcome = experiments::runSweep(spec, options, out);
  EXPECT_TRUE(outcome.failed.empty()) << outcome.failed.front() << ": see " << out << "/runs/<id>/explore.log";
  EXPECT_EQ(outcome.succeeded, spec.runs.size());
  for (const auto& run : spec.runs) EXPECT_TRUE(std::filesystem::exists(out + "/runs/" + run.id + "/summary.json")) << run.id;
  // Its report: the tables and figures of the sweep's report section.
  const auto report = experiments::writeReport(out, out + "/report", {});
  EXPECT_TRUE(std::filesystem::exists(report.markdown));
  EXPECT_FALSE(report.figures.empty());
  for (const auto& png : report.figures) EXPECT_GT(std::filesystem::file_size(png), 0u) << png;
}

INSTANTIATE_TEST_SUITE_P(Sec6, StudySweep,
                         ::testing::Values("fusion_strategies", "confidence_threshold", "map_types", "planning_on_maps",
                                           "information_gains", "full_systems", "ablation", "planner_budget"));
