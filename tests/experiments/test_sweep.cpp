#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "scx/core/error.h"
#include "scx/core/files.h"
#include "scx/experiments/child_process.h"
#include "scx/experiments/log.h"
#include "scx/experiments/run_folder.h"
#include "scx/experiments/slurm.h"
#include "scx/experiments/sweep.h"
#include "scx/experiments/sweep_status.h"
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

TEST(Sweep, AVariantMayApplyToSomeScenariosOnly) {
  const std::string dir = test::tempPath("sweep_restricted");
  writeSweep(dir);
  core::writeTextAtomic(dir + "/hall.yaml", core::readText(dir + "/room.yaml"));
  core::writeTextAtomic(dir + "/only.yaml", R"(
scenarios: [room.yaml, hall.yaml]
variants:
  base: []
  exp: {scenarios: [hall], set: ["planner.gain.kind=sc"]}
seeds: [0]
)");
  const auto spec = experiments::loadSweep(dir + "/only.yaml");
  std::vector<std::string> ids;
  for (const auto& r : spec.runs) ids.push_back(r.id);
  EXPECT_EQ(ids, (std::vector<std::string>{"room__base__default__seed0", "hall__base__default__seed0",
                                           "hall__exp__default__seed0"}));
  EXPECT_EQ(spec.runs[2].overrides, (std::vector<std::string>{"planner.gain.kind=sc", "seed=0"}));
  core::writeTextAtomic(dir + "/typo.yaml", R"(
scenarios: [room.yaml]
variants: {exp: {scenarios: [hal], set: ["planner.gain.kind=sc"]}}
seeds: [0]
)");
  try {
    experiments::loadSweep(dir + "/typo.yaml");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), dir + "/typo.yaml: variants.exp.scenarios: no scenario 'hal' in this sweep");
  }
  core::writeTextAtomic(dir + "/typo.yaml", R"(
scenarios: [room.yaml]
variants: {exp: {scenarios: [room], sets: ["planner.gain.kind=sc"]}}
seeds: [0]
)");
  EXPECT_THROW(experiments::loadSweep(dir + "/typo.yaml"), Error);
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
  EXPECT_EQ(core::readText(runs + spec.runs[1].id + "/metrics.csv"),
            core::readText(runs + spec.runs[0].id + "/metrics.csv"));
  EXPECT_NE(core::readText(runs + spec.runs[2].id + "/metrics.csv"),
            core::readText(runs + spec.runs[0].id + "/metrics.csv"));
  const auto manifest = nlohmann::json::parse(core::readText(dir + "/out/sweep.json"));
  EXPECT_EQ(manifest["name"], "refuse");
  EXPECT_EQ(manifest["report"]["title"], "tiny");
  EXPECT_EQ(manifest["runs"][2]["follows"], spec.runs[0].id);
  EXPECT_EQ(manifest["runs"][2]["variant"], "hierarchical");
}

TEST(Sweep, DuplicateRunIdsAreRefused) {
  const std::string dir = test::tempPath("sweep_duplicate");
  writeSweep(dir);
  core::writeTextAtomic(dir + "/dup.yaml", "scenarios: [room.yaml]\nseeds: [0, 1, 0]\n");
  EXPECT_NE(test::errorOf([&] {
              experiments::loadSweep(dir + "/dup.yaml");
            }).find("run room__base__default__seed0 appears twice"),
            std::string::npos);
}

TEST(Sweep, OnlyTheCompletionMarkerCountsAsFinished) {
  const std::string dir = test::tempPath("sweep_marker");
  const auto spec = experiments::selectRuns(experiments::loadSweep(writeSweep(dir)), {}, {0});
  SweepOptions options;
  options.scx_binary = SCX_BINARY;
  const auto first = experiments::runSweep(spec, options, dir + "/out");
  ASSERT_EQ(first.succeeded, 1u);
  // A run killed after most of its outputs: every file but the marker is there.
  const std::string run = dir + "/out/runs/room__base__default__seed0";
  const std::string metrics = core::readText(run + "/metrics.csv");
  std::filesystem::remove(run + "/complete.json");
  core::writeTextAtomic(run + "/metrics.csv", "half");
  const auto again = experiments::runSweep(spec, options, dir + "/out");
  EXPECT_EQ(again.skipped, 0u);
  EXPECT_EQ(again.succeeded, 1u);
  EXPECT_EQ(core::readText(run + "/metrics.csv"), metrics);
}

TEST(Sweep, ChangedSettingsAreRefusedSubsetsAreNot) {
  const std::string dir = test::tempPath("sweep_settings");
  auto spec = experiments::selectRuns(experiments::loadSweep(writeSweep(dir)), {}, {0});
  spec.runs.resize(1);  // room__base__default__seed0
  SweepOptions options;
  options.scx_binary = SCX_BINARY;
  options.extra_overrides = {"mission.budget_s=3"};
  ASSERT_EQ(experiments::runSweep(spec, options, dir + "/out").succeeded, 1u);
  const std::string manifest = core::readText(dir + "/out/sweep.json");
  options.extra_overrides = {"mission.budget_s=2", "mission.eval_period=1"};
  const std::string error = test::errorOf([&] { experiments::runSweep(spec, options, dir + "/out"); });
  EXPECT_NE(error.find(dir + "/out: its finished runs were made with other settings: "), std::string::npos) << error;
  EXPECT_NE(error.find("mission.budget_s=2 (was 3) (1 run(s), e.g. room__base__default__seed0)"), std::string::npos)
      << error;
  EXPECT_NE(error.find("mission.eval_period=1 (was not set)"), std::string::npos) << error;
  EXPECT_EQ(core::readText(dir + "/out/sweep.json"), manifest);  // refused before anything is written
  options.extra_overrides = {};
  EXPECT_NE(test::errorOf([&] {
              experiments::runSweep(spec, options, dir + "/out");
            }).find("mission.budget_s not set (was 3)"),
            std::string::npos);
  // The same settings over another selection, or one shard of it, resume.
  options.extra_overrides = {"mission.budget_s=3"};
  const auto whole = experiments::loadSweep(dir + "/sweep.yaml");
  options.shard_count = 4;  // shard 0 of 4: the one run above
  const auto subset = experiments::runSweep(experiments::selectRuns(whole, {}, {0}), options, dir + "/out");
  EXPECT_EQ(subset.total, 1u);
  EXPECT_EQ(subset.skipped, 1u);
}

TEST(Sweep, StatusCountsFinishedFailedRunningAndMissing) {
  const std::string dir = test::tempPath("sweep_status");
  const auto spec = experiments::loadSweep(writeSweep(dir));
  SweepOptions options;
  options.scx_binary = SCX_BINARY;
  options.jobs = 2;
  options.shard_count = 2;  // shard 0: seed 0 of both variants (keys 0, 2); shard 1 is not run
  experiments::runSweep(spec, options, dir + "/out");
  auto status = experiments::readSweepStatus(dir + "/out");
  ASSERT_EQ(status.runs.size(), 4u);
  EXPECT_EQ(status.runs[0].state, experiments::RunState::Finished);
  EXPECT_EQ(status.runs[1].state, experiments::RunState::Missing);
  EXPECT_EQ(status.runs[2].state, experiments::RunState::Failed);
  EXPECT_EQ(status.runs[2].error, "scx: error: mission.budget_s: must be in (0, 86400] s, got -1");
  // A run whose log has no ending line, in a shard whose holder runs, is running.
  core::makeDirectories(dir + "/out/runs/room__base__default__seed1");
  core::writeTextAtomic(dir + "/out/runs/room__base__default__seed1/explore.log", "");
  {
    const experiments::ShardLock lock(dir + "/out", 1, 2);
    status = experiments::readSweepStatus(dir + "/out");
    EXPECT_EQ(status.runs[1].state, experiments::RunState::Running);
    EXPECT_EQ(experiments::formatSweepStatus(status).substr(0, 62),
              "sweep tiny: 4 runs: 1 finished, 1 failed, 1 running, 1 missing");
  }
  // Its holder gone, it is missing: a killed run is rerun, never counted.
  EXPECT_EQ(experiments::readSweepStatus(dir + "/out").runs[1].state, experiments::RunState::Missing);
  EXPECT_NE(test::errorOf([&] { experiments::readSweepStatus(dir); }).find(dir + "/sweep.json: missing"),
            std::string::npos);
}

TEST(Sweep, OneSweepPerFolderAndMissionsDieWithTheSweep) {
  // SIGKILL of the sweep process alone (no signal handler runs) must not leave its missions going.
  // Each wait below ends as soon as what it waits for happens; its bound (60 s in 20-ms steps) only
  // has to outlast a machine busy with other missions.
  constexpr int kWaitSteps = 3000;
  const std::string dir = test::tempPath("sweep_orphans");
  writeSweep(dir);
  core::writeTextAtomic(dir + "/long.yaml", "scenarios: [room.yaml]\nseeds: [0]\ncommon: [\"mission.budget_s=600\"]\n");
  const pid_t sweep = experiments::startChild(
      {SCX_BINARY, "sweep", "--config", dir + "/long.yaml", "--out", dir + "/out"}, {dir + "/sweep.log", false});
  const std::string log = dir + "/out/runs/room__base__default__seed0/explore.log";
  for (int i = 0; i < kWaitSteps && !std::filesystem::exists(log); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ASSERT_TRUE(std::filesystem::exists(log));
  // The mission's pid: the sweep's child.
  auto statOf = [](const std::string& pid) {
    std::ifstream in("/proc/" + pid + "/stat");
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  };
  pid_t mission = 0;
  for (int i = 0; i < kWaitSteps && mission == 0; ++i) {
    for (const auto& e : std::filesystem::directory_iterator("/proc")) {
      const std::string pid = e.path().filename().string();
      if (pid.find_first_not_of("0123456789") != std::string::npos) continue;
      const std::string stat = statOf(pid);
      const size_t close = stat.rfind(')');
      if (close != std::string::npos && std::atol(stat.c_str() + close + 4) == sweep) mission = std::stoi(pid);
    }
    if (!mission) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ASSERT_GT(mission, 0);
  // A second sweep onto the same folder meanwhile is refused: it would run the same runs.
  SweepOptions options;
  options.scx_binary = SCX_BINARY;
  const std::string second =
      test::errorOf([&] { experiments::runSweep(experiments::loadSweep(dir + "/long.yaml"), options, dir + "/out"); });
  EXPECT_NE(second.find("cannot take shard 0/1: shard 0/1 held by"), std::string::npos) << second;
  EXPECT_NE(second.find("pid " + std::to_string(sweep)), std::string::npos) << second;
  ::kill(sweep, SIGKILL);
  ::waitpid(sweep, nullptr, 0);
  bool gone = false;
  for (int i = 0; i < kWaitSteps && !gone; ++i) {
    gone = ::kill(mission, 0) != 0 || statOf(std::to_string(mission)).find(") Z") != std::string::npos;
    if (!gone) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  EXPECT_TRUE(gone) << "mission " << mission << " outlived its sweep";
  EXPECT_FALSE(experiments::runFinished(dir + "/out/runs/room__base__default__seed0"));
}

TEST(Sweep, SlurmScriptRunsEachShardWithAbsolutePathsAndSubmitsOnlyWhatIsLeft) {
  const std::string dir = test::tempPath("sweep_slurm");
  const auto spec = experiments::selectRuns(experiments::loadSweep(writeSweep(dir)), {}, {0});
  SweepOptions options;
  options.scx_binary = SCX_BINARY;
  experiments::SlurmOptions slurm;
  slurm.dry_run = true;
  slurm.cpus_per_task = 3;
  slurm.time = "00:10:00";
  slurm.sbatch_args = {"--account=lab"};
  const auto dry = experiments::submitSlurmSweep(spec, options, slurm, dir + "/out", "/opt/scx's/scx",
                                                 {"--config", dir + "/sweep.yaml", "--out", dir + "/out"});
  // Seed 0 holds shard keys 0 and 2 of the whole sweep: index 1 has no run and is not submitted.
  EXPECT_EQ(dry.shard_count, 3);
  EXPECT_EQ(dry.tasks, (std::vector<int>{0, 2}));
  EXPECT_TRUE(dry.job_id.empty());
  const std::string script = core::readText(dir + "/out/slurm/sweep.sbatch");
  EXPECT_NE(script.find("#SBATCH --cpus-per-task=3\n"), std::string::npos) << script;
  EXPECT_NE(script.find("#SBATCH --time='00:10:00'\n#SBATCH --account=lab\n"), std::string::npos) << script;
  EXPECT_NE(script.find("#SBATCH --chdir='" + std::filesystem::current_path().string() + "'"), std::string::npos);
  EXPECT_NE(script.find("exec '/opt/scx'\\''s/scx' sweep '--config' '" + dir + "/sweep.yaml' '--out' '" + dir +
                        "/out' --shard \"${SLURM_ARRAY_TASK_ID}/3\" --jobs \"${SLURM_CPUS_PER_TASK:-1}\"\n"),
            std::string::npos)
      << script;
  // With shard 0's run finished, only shard 2 is left.
  options.shard_count = 3;
  ASSERT_EQ(experiments::runSweep(spec, options, dir + "/out").succeeded, 1u);
  EXPECT_EQ(experiments::submitSlurmSweep(spec, options, slurm, dir + "/out", SCX_BINARY, {}).tasks,
            (std::vector<int>{2}));
  slurm.time = "ten minutes";
  EXPECT_NE(test::errorOf([&] {
              experiments::submitSlurmSweep(spec, options, slurm, dir + "/out", SCX_BINARY, {});
            }).find("--time ten minutes: expected HH:MM:SS"),
            std::string::npos);
}

// A sweep logs each run's start and end with its count, its duration and an ETA for the rest.
TEST(Sweep, LogsEachRunsStartAndEndWithACountAndAnEta) {
  const std::string dir = test::tempPath("sweep_log");
  auto spec = experiments::loadSweep(writeSweep(dir));
  spec.runs.erase(spec.runs.begin() + 2, spec.runs.end());  // the base variant's two seeds
  SweepOptions options;
  options.scx_binary = SCX_BINARY;
  experiments::setUpLogging(experiments::Verbosity::Normal);
  testing::internal::CaptureStderr();
  const auto outcome = experiments::runSweep(spec, options, dir + "/out");
  const std::string log = testing::internal::GetCapturedStderr();
  EXPECT_EQ(outcome.succeeded, 2u);
  for (const char* line : {"info] sweep tiny: 2 runs in this shard, 0 already finished, 2 to run, 1 at once\n",
                           "info] sweep tiny: [1/2] room__base__default__seed0 started\n",
                           "info] sweep tiny: [1/2] room__base__default__seed0 finished after ", "; 1 left, ETA ",
                           "info] sweep tiny: [2/2] room__base__default__seed1 started\n",
                           "info] sweep tiny: [2/2] room__base__default__seed1 finished after "})
    EXPECT_NE(log.find(line), std::string::npos) << line << "\n" << log;
  EXPECT_NE(log.find("; 0 left\n"), std::string::npos) << log;
}
