#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "run_cli.h"
#include "scx/core/error.h"
#include "scx/core/files.h"
#include "scx/experiments/run_folder.h"
#include "test_util.h"

using namespace scx;
using namespace scx::experiments;

using scx::test::runCliWith;

namespace {

std::string writeRoom(const std::string& dir) {
  core::makeDirectories(dir);
  core::writeTextAtomic(dir + "/room.yaml", R"(
world: {seed: 5, generator: {size: [4.5, 4.0], min_rooms: 1, max_rooms: 1}}
map: {measured: {kind: tsdf}, view: {kind: measured}}
predictor: {kind: oracle}
planner: {gain: {kind: exp}}
mission: {budget_s: 2, predict_rate: 0, eval_period: 1}
)");
  return dir + "/room.yaml";
}

std::set<std::string> namesIn(const std::string& dir) {
  std::set<std::string> out;
  for (const auto& e : std::filesystem::directory_iterator(dir)) out.insert(e.path().filename().string());
  return out;
}

}  // namespace

TEST(RunFolder, NonEmptyFolderIsRefusedUnlessForcedAndForceKeepsForeignFiles) {
  const std::string dir = test::tempPath("run_folder_force");
  prepareRunFolder(dir, false);  // a new folder
  core::writeTextAtomic(dir + "/metrics.csv", "old");
  core::writeTextAtomic(dir + "/complete.json", "{}");
  core::writeTextAtomic(dir + "/summary.json.tmp.host.123", "half");
  core::writeTextAtomic(dir + "/notes.txt", "mine");
  EXPECT_NE(test::errorOf([&] { prepareRunFolder(dir, false); }).find(dir + ": the output folder is not empty"),
            std::string::npos);
  EXPECT_TRUE(runFinished(dir));  // refused: nothing touched
  prepareRunFolder(dir, true);
  EXPECT_EQ(namesIn(dir), (std::set<std::string>{"notes.txt"}));
}

TEST(RunFolder, MotionRecordsAreMotionsCsvOrAnOlderRunsNbvCsv) {
  const std::string dir = test::tempPath("run_folder_motions");
  prepareRunFolder(dir, true);
  EXPECT_EQ(motionRecordsPath(dir), dir + "/motions.csv");  // a new run, nothing written yet
  core::writeTextAtomic(dir + "/nbv.csv", "time_s,kind\n");
  EXPECT_EQ(motionRecordsPath(dir), dir + "/nbv.csv");
  core::writeTextAtomic(dir + "/motions.csv", "time_s,kind\n");
  EXPECT_EQ(motionRecordsPath(dir), dir + "/motions.csv");
  prepareRunFolder(dir, true);  // both are scx's own names
  EXPECT_TRUE(namesIn(dir).empty());
}

TEST(RunFolder, UnwritableFolderIsFoundBeforeFlying) {
  // /proc/self exists and takes no new file, also for root.
  EXPECT_NE(
      test::errorOf([] { prepareRunFolder("/proc/self", true); }).find("/proc/self: the output folder is not writable"),
      std::string::npos);
}

TEST(RunFolder, MarkerRecordsTheSettings) {
  const std::string dir = test::tempPath("run_folder_marker");
  prepareRunFolder(dir, false);
  EXPECT_FALSE(runFinished(dir));
  markRunFinished(dir, {"a.yaml", {"seed=3", "mission.budget_s=5"}, "r.screc"});
  ASSERT_TRUE(runFinished(dir));
  const RunSettings s = finishedRunSettings(dir);
  EXPECT_EQ(s.config, "a.yaml");
  EXPECT_EQ(s.overrides, (std::vector<std::string>{"seed=3", "mission.budget_s=5"}));
  EXPECT_EQ(s.record, "r.screc");
  core::writeTextAtomic(dir + "/complete.json", "{\"config\": 1}");
  EXPECT_NE(test::errorOf([&] { finishedRunSettings(dir); }).find(dir + "/complete.json: malformed completion marker"),
            std::string::npos);
}

TEST(RunFolder, ExploreWritesOnlyItsOwnFilesMarkerLastAndSurvivesAQuoteInThePath) {
  const std::string base = test::tempPath("run_folder_explore");
  const std::string config = writeRoom(base);
  // A path a shell would split or run: gnuplot is called without one.
  const std::string out = base + "/it's a $(touch pwned) run";
  ASSERT_EQ(runCliWith({"explore", "--config", config, "--out", out}), 0);
  ASSERT_TRUE(runFinished(out));
  EXPECT_FALSE(std::filesystem::exists(base + "/pwned"));
  EXPECT_FALSE(std::filesystem::exists("pwned"));
  const std::set<std::string> own(runFileNames().begin(), runFileNames().end());
  const auto marker_time = std::filesystem::last_write_time(out + "/complete.json");
  for (const std::string& name : namesIn(out)) {
    EXPECT_TRUE(own.count(name)) << name << " is not in runFileNames(): --force would leave it";
    EXPECT_LE(std::filesystem::last_write_time(out + "/" + name), marker_time) << name << " written after the marker";
  }
  for (const char* f : {"metrics.csv", "summary.json", "coverage.png", "quality.png"})
    EXPECT_TRUE(own.count(f) && namesIn(out).count(f)) << f;
  // Again onto the same folder: refused (exit 2) without --force, rewritten with it.
  EXPECT_EQ(runCliWith({"explore", "--config", config, "--out", out}), 2);
  core::writeTextAtomic(out + "/explore.log", "a sweep's log");
  ASSERT_EQ(runCliWith({"explore", "--config", config, "--out", out, "--force"}), 0);
  EXPECT_EQ(core::readText(out + "/explore.log"), "a sweep's log");
  EXPECT_TRUE(runFinished(out));
}
