#include <filesystem>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "scx/core/error.h"
#include "scx/core/files.h"
#include "scx/experiments/sweep.h"
#include "test_util.h"

using namespace scx;
using experiments::SweepOptions;

namespace {

// A sweep over a one-room world with short missions; variant "broken" is refused by scx explore.
std::string writeSweep(const std::string& dir) {
  core::makeDirectories(dir);
  core::writeTextAtomic(dir + "/room.yaml", R"(
world: {seed: 5, generator: {size: [4.5, 4.0], min_rooms: 1, max_rooms: 1}}
map: {measured: {kind: tsdf}, view: {kind: measured}}
predictor: {kind: oracle}
planner: {gain: {kind: exp}}
mission: {budget_s: 4, predict_rate: 0, eval_period: 2}
)");
  core::writeTextAtomic(dir + "/sweep.yaml", R"(
name: tiny
scenarios: [room.yaml]
variants:
  base: []
  broken: ["mission.budget_s=-1"]
seeds: [0, 1]
)");
  return dir + "/sweep.yaml";
}

}  // namespace

TEST(Sweep, CrossProductInAFixedOrder) {
  const auto spec = experiments::loadSweep(writeSweep(test::tempPath("sweep_spec")));
  ASSERT_EQ(spec.runs.size(), 4u);
  EXPECT_EQ(spec.runs[0].id, "room__base__default__seed0");
  EXPECT_EQ(spec.runs[3].id, "room__broken__default__seed1");
  EXPECT_EQ(spec.runs[3].overrides, (std::vector<std::string>{"mission.budget_s=-1", "seed=1"}));
  int i = 0, n = 0;
  experiments::parseShard("1/3", i, n);
  EXPECT_EQ(i, 1);
  EXPECT_EQ(n, 3);
  EXPECT_THROW(experiments::parseShard("3/3", i, n), Error);
  EXPECT_THROW(experiments::parseShard("x", i, n), Error);
}

TEST(Sweep, RunsInParallelReportsCrashesAndResumes) {
  const std::string dir = test::tempPath("sweep_run");
  const auto spec = experiments::loadSweep(writeSweep(dir));
  SweepOptions options;
  options.jobs = 2;
  options.scx_binary = SCX_BINARY;
  const auto first = experiments::runSweep(spec, options, dir + "/out");
  EXPECT_EQ(first.total, 4u);
  EXPECT_EQ(first.succeeded, 2u);
  ASSERT_EQ(first.failed.size(), 2u);  // the broken variant, while the others finish
  EXPECT_TRUE(std::filesystem::exists(dir + "/out/runs/room__base__default__seed1/summary.json"));
  EXPECT_TRUE(std::filesystem::exists(dir + "/out/runs/room__broken__default__seed0/explore.log"));
  // Resumed: finished runs are skipped, failed ones are tried again.
  const auto again = experiments::runSweep(spec, options, dir + "/out");
  EXPECT_EQ(again.skipped, 2u);
  EXPECT_EQ(again.failed.size(), 2u);
  // Shard 1 of 2 takes runs 1 and 3.
  options.shard_index = 1;
  options.shard_count = 2;
  const auto shard = experiments::runSweep(spec, options, dir + "/out");
  EXPECT_EQ(shard.total, 2u);
  EXPECT_EQ(shard.skipped, 1u);
}

TEST(Sweep, BadSweepFilesAreNamed) {
  const std::string dir = test::tempPath("sweep_bad");
  core::makeDirectories(dir);
  core::writeTextAtomic(dir + "/a.yaml", "scenarios: [missing.yaml]\nseed_count: 1\n");
  try {
    experiments::loadSweep(dir + "/a.yaml");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("missing.yaml does not exist"), std::string::npos) << e.what();
  }
  core::writeTextAtomic(dir + "/b.yaml", "scenarios: [a.yaml]\nseedz: [1]\n");
  EXPECT_THROW(experiments::loadSweep(dir + "/b.yaml"), Error);
}

TEST(Sweep, RecordingStageFeedsEveryVariantTheSameFrames) {
  // One recording per world and seed, flown first; every variant of that world and seed follows it.
  const std::string dir = test::tempPath("sweep_record");
  writeSweep(dir);
  core::writeTextAtomic(dir + "/record.yaml", R"(
name: refuse
scenarios: [room.yaml]
variants:
  measured: []
  hierarchical: ["map.view.kind=hierarchical"]
seeds: [3]
record: {scenario: room.yaml, overrides: ["mission.predict_rate=1"]}
common: ["mission.predict_rate=1"]
report: {title: tiny}
)");
  const auto spec = experiments::loadSweep(dir + "/record.yaml");
  ASSERT_EQ(spec.runs.size(), 3u);
  EXPECT_EQ(spec.runs[0].id, "room__record__default__seed3");
  EXPECT_TRUE(spec.runs[0].records);
  EXPECT_EQ(spec.runs[2].id, "room__hierarchical__default__seed3");
  EXPECT_EQ(spec.runs[2].follows, spec.runs[0].id);
  EXPECT_EQ(spec.runs[2].shard_key, spec.runs[0].shard_key);

  SweepOptions options;
  options.jobs = 2;
  options.scx_binary = SCX_BINARY;
  const auto outcome = experiments::runSweep(spec, options, dir + "/out");
  EXPECT_EQ(outcome.succeeded, 3u);
  EXPECT_TRUE(outcome.failed.empty());
  const std::string runs = dir + "/out/runs/";
  EXPECT_TRUE(std::filesystem::exists(experiments::recordingPath(dir + "/out", spec.runs[0].id)));
  // The measured variant is the recorded run's own setup: identical metrics; both fly its trajectory.
  EXPECT_EQ(core::readText(runs + spec.runs[1].id + "/metrics.csv"), core::readText(runs + spec.runs[0].id + "/metrics.csv"));
  EXPECT_NE(core::readText(runs + spec.runs[2].id + "/metrics.csv"), core::readText(runs + spec.runs[0].id + "/metrics.csv"));
  const auto manifest = nlohmann::json::parse(core::readText(dir + "/out/sweep.json"));
  EXPECT_EQ(manifest["name"], "refuse");
  EXPECT_EQ(manifest["report"]["title"], "tiny");
  EXPECT_EQ(manifest["runs"][2]["follows"], spec.runs[0].id);
  EXPECT_EQ(manifest["runs"][2]["variant"], "hierarchical");
}
