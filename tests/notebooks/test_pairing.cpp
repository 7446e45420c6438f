// The notebooks' paired comparisons (notebook.h) on the report tests' hand-made sweep: only runs of
// the same world and seed pair, and the speed-ups and differences are the hand-computed ones.
#include <gtest/gtest.h>

#include "experiments/report_fixture.h"
#include "notebook.h"
#include "test_util.h"

using namespace scx;
using namespace scx::notebook;
using experiments::MapMetrics;

namespace {

SweepResults fixture() {
  const std::string dir = test::tempPath("notebook_pairing");
  test::writeFixtureSweep(dir, test::fixtureRuns());
  return experiments::loadSweepResults(dir, false);
}

}  // namespace

TEST(Pairing, OnlyTheSameWorldAndSeedPair) {
  // sc/base ran w0 with seeds 0 and 1, a3d/base w0 seed 0 and w1 seed 1: one pair.
  const SweepResults r = fixture();
  EXPECT_EQ(perPair(r, "a3d/base", "sc/base", [](const auto&, const auto&) { return 1.0; }).size(), 1u);
  EXPECT_EQ(perPair(r, "oracle/base", "a3d/base", [](const auto&, const auto&) { return 1.0; }).size(), 1u);
}

TEST(Pairing, SpeedUpsAndDifferencesAreTheHandComputedOnes) {
  const SweepResults r = fixture();
  // w0 seed 0: sc/base reaches C = 80 % at 120 s, a3d/base never (its 180-s budget counts).
  const PairedSpeedUp up = pairedSpeedUp(r, "a3d/base", "sc/base", &MapMetrics::C, 0.8);
  EXPECT_EQ(up.pairs, 1u);
  EXPECT_EQ(up.faster, 1u);
  EXPECT_DOUBLE_EQ(up.speed_up.mean, 0.5);
  EXPECT_EQ(describe(up), "+50 ± - % (1 of 1 pairs faster)");
  // Final C: 0.9 against 0.7.
  const auto diff = pairedDifference(r, "a3d/base", "sc/base",
                                     [](const experiments::RunResult& run) { return run.metrics.back().all.C; });
  EXPECT_EQ(diff.n, 1u);
  EXPECT_NEAR(diff.mean, 0.2, 1e-12);
}

TEST(CompareWithPaper, LeavesOutScxOnlyRowsTheSweepDidNotRun) {
  const SweepResults r = fixture();
  Notebook nb;
  compareWithPaper(nb, r, {timeToColumn("T_C80 [min]", &MapMetrics::C, 0.8)},
                   {{"SC", "sc/base", {"8.5"}},
                    {"Absent", "absent/base", {"4.7"}},
                    {"SC (scx)", "sc/base", {}},
                    {"Absent (scx)", "absent_scx/base", {}}});
  const std::string& md = nb.markdown();
  EXPECT_NE(md.find("| SC | "), std::string::npos);
  EXPECT_NE(md.find("| Absent | (no runs) / 4.7 |"), std::string::npos);
  EXPECT_NE(md.find(" / n/a |"), std::string::npos);
  EXPECT_EQ(md.find("Absent (scx)"), std::string::npos);
  EXPECT_THROW(
      compareWithPaper(nb, r, {timeToColumn("T_C80 [min]", &MapMetrics::C, 0.8)}, {{"SC", "sc/base", {"1", "2"}}}),
      Error);
}
