#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iterator>
#include <set>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "scx/core/error.h"
#include "scx/core/files.h"
#include "scx/experiments/mission.h"
#include "scx/experiments/mission_outputs.h"
#include "scx/experiments/world_collision.h"
#include "scx/learning/recording.h"
#include "scx/sim/world_loader.h"
#include "test_util.h"

using namespace scx;
using experiments::Mission;
using experiments::Scenario;

namespace {

// A single closed room of the generator, mapped with the measured TSDF only (no scene completion).
const char* kRoomScenario = R"(
seed: 1
world:
  seed: 5
  generator: {size: [4.5, 4.0], min_rooms: 1, max_rooms: 1}
map:
  measured: {kind: tsdf, voxel_size: 0.08}
  view: {kind: measured}
predictor: {kind: oracle}
planner:
  gain: {kind: exp}
  collision: {mode: conservative}
mission: {budget_s: 30, predict_rate: 0, eval_period: 10}
)";

Scenario scenario(const std::string& yaml, const std::vector<std::string>& overrides = {}) {
  YAML::Node root = YAML::Load(yaml);
  for (const auto& o : overrides) core::applyOverride(root, o);
  return Scenario::fromYaml(root);
}

// The one-line error a scenario is refused with ("" when it is accepted).
std::string error(const std::string& yaml) {
  return scx::test::errorOf([&] { Scenario::fromYaml(YAML::Load(yaml)); });
}

std::string metricsCsv(const experiments::MissionResult& r, const std::string& name) {
  const std::string path = test::tempPath(name);
  experiments::writeMetricsCsv(r.metrics, path);
  return core::readText(path);
}

}  // namespace

TEST(Mission, SingleClosedRoomIsCoveredWithinItsBudget) {
  Mission mission(scenario(kRoomScenario));
  const auto r = mission.run();
  EXPECT_FALSE(r.collision_time.has_value());
  ASSERT_EQ(r.metrics.size(), 4u);  // 0, 10, 20, 30 s
  EXPECT_DOUBLE_EQ(r.metrics.back().time, 30.0);
  EXPECT_GT(r.metrics.back().all.C, 0.8);
  EXPECT_EQ(r.frames, 151u);  // 5 Hz over 30 s, plus the first frame
  EXPECT_GT(r.motions.size(), 2u);
}

TEST(Mission, TheSummaryNamesTheEvaluatedVolume) {
  Mission mission(scenario(kRoomScenario, {"mission.budget_s=1"}));
  const auto summary = experiments::missionSummary(mission, mission.run());
  const auto& truth = mission.groundTruth();
  const auto& world = summary.at("world");
  EXPECT_EQ(world.at("observable_voxels").get<size_t>(), truth.observableCount());
  EXPECT_GT(truth.observableCount(), 1000u);
  EXPECT_DOUBLE_EQ(world.at("voxel_size_m").get<double>(), truth.voxelSize());
  for (int i = 0; i < 3; ++i) {
    EXPECT_DOUBLE_EQ(world.at("bounds_m").at("min")[i].get<double>(), truth.origin()[i] * truth.voxelSize());
    EXPECT_DOUBLE_EQ(world.at("bounds_m").at("max")[i].get<double>(),
                     (truth.origin()[i] + truth.dims()[i]) * truth.voxelSize());
  }
}

TEST(Mission, SameScenarioAndSeedGiveIdenticalMetrics) {
  const auto overrides = std::vector<std::string>{"mission.budget_s=20"};
  Mission a(scenario(kRoomScenario, overrides)), b(scenario(kRoomScenario, overrides));
  const auto ra = a.run(), rb = b.run();
  EXPECT_EQ(metricsCsv(ra, "a.csv"), metricsCsv(rb, "b.csv"));
  ASSERT_EQ(ra.flown.size(), rb.flown.size());
  for (size_t i = 0; i < ra.flown.size(); ++i) EXPECT_EQ(ra.flown[i].position, rb.flown[i].position);
}

// An observer sees every evaluation as it happens and changes nothing the mission does.
TEST(Mission, TheObserverSeesEachEvaluationAndChangesNothing) {
  const auto overrides = std::vector<std::string>{"mission.budget_s=20"};
  Mission watched(scenario(kRoomScenario, overrides)), plain(scenario(kRoomScenario, overrides));
  std::vector<double> seen;
  experiments::MissionObserver observer;
  observer.evaluated = [&](const experiments::MissionProgress& p) {
    ASSERT_NE(p.metrics, nullptr);
    EXPECT_DOUBLE_EQ(p.metrics->back().time, p.sim_time);
    EXPECT_DOUBLE_EQ(p.budget, 20.0);
    seen.push_back(p.sim_time);
  };
  observer.stop = [] { return false; };
  const auto rw = watched.run(observer), rp = plain.run();
  EXPECT_EQ(seen, (std::vector<double>{0.0, 10.0, 20.0}));
  EXPECT_TRUE(rw.completed);
  EXPECT_EQ(metricsCsv(rw, "watched.csv"), metricsCsv(rp, "plain.csv"));
}

// A stop (Ctrl-C) ends the flight at once: the metrics evaluated so far, no made-up rest.
TEST(Mission, AStopEndsTheFlightWithWhatWasEvaluated) {
  Mission mission(scenario(kRoomScenario));
  int polls = 0;
  experiments::MissionObserver observer;
  observer.stop = [&] { return ++polls > 60; };  // 60 steps of 0.2 s flown
  const auto r = mission.run(observer);
  EXPECT_FALSE(r.completed);
  EXPECT_DOUBLE_EQ(r.sim_time_s, 12.0);
  ASSERT_EQ(r.metrics.size(), 2u);  // 0 and 10 s
  EXPECT_DOUBLE_EQ(r.metrics.back().time, 10.0);
  EXPECT_EQ(r.frames, 61u);
  EXPECT_FALSE(experiments::missionSummary(mission, r).at("completed").get<bool>());
}

// summary.json's `config` holds every option in force, defaults included, integers as integers;
// `config_given` what the scenario and its overrides said.
TEST(Mission, TheSummaryHoldsTheConfigurationInForce) {
  Mission mission(scenario(kRoomScenario, {"mission.budget_s=1"}));
  const auto summary = experiments::missionSummary(mission, mission.run());
  const auto& config = summary.at("config");
  EXPECT_TRUE(config.at("seed").is_number_integer());
  EXPECT_EQ(config.at("seed").get<int>(), 1);
  EXPECT_DOUBLE_EQ(config.at("mission").at("render_rate").get<double>(), 5.0);  // a default
  EXPECT_DOUBLE_EQ(config.at("camera").at("max_range").get<double>(), 5.0);
  EXPECT_EQ(config.at("map").at("measured").at("voxel_size").get<double>(), 0.08);
  EXPECT_FALSE(summary.at("config_given").at("mission").contains("render_rate"));
  EXPECT_TRUE(summary.at("model").is_null());  // the oracle predicts: no model file
}

TEST(Mission, CollisionEndsTheRunAndFreezesItsMetrics) {
  // A body larger than the start's clearance touches the world at once.
  Mission mission(scenario(kRoomScenario, {"mission.body_radius=1.5", "planner.collision.radius=1.5"}));
  const auto r = mission.run();
  ASSERT_TRUE(r.collision_time.has_value());
  EXPECT_LT(*r.collision_time, 0.5);
  ASSERT_EQ(r.metrics.size(), 4u);
  for (size_t i = 2; i < r.metrics.size(); ++i) EXPECT_EQ(r.metrics[i].all.C, r.metrics[1].all.C);
  EXPECT_DOUBLE_EQ(r.metrics.back().time, 30.0);
}

TEST(Mission, ConservativePlanningFliesFiveSeedsOfTheDefaultWorldWithoutCollision) {
  for (int seed = 0; seed < 5; ++seed) {
    Mission mission(scenario(R"(
world: {seed: 0}
map: {measured: {kind: tsdf}, view: {kind: measured}}
predictor: {kind: oracle}
planner: {gain: {kind: exp}, collision: {mode: conservative}}
mission: {budget_s: 30, predict_rate: 0}
)",
                             {"seed=" + std::to_string(seed)}));
    const auto r = mission.run();
    EXPECT_FALSE(r.collision_time.has_value()) << "seed " << seed << " collided at " << r.collision_time.value_or(0);
    EXPECT_GT(r.metrics.back().all.M, 0.05) << "seed " << seed;
  }
}

TEST(Mission, BadScenariosAreRefusedByPath) {
  EXPECT_EQ(error("missio: {budget_s: 10}"), "missio: unknown key");
  EXPECT_EQ(error("planner: {gain: {kind: sc_gian}}").find("planner.gain.kind: unknown value 'sc_gian'"), 0u);
  // The SC volume lies on the map's grid: its voxel size is the measured layer's, not an option.
  EXPECT_EQ(error("predictor: {volume: {voxel_size: 0.1}}"),
            "predictor.volume.voxel_size: is map.measured.voxel_size now (the SC volume lies on the map's grid)");
  EXPECT_EQ(scenario("map: {measured: {voxel_size: 0.1}}").predictor.volume.voxel_size, 0.1);
  EXPECT_NE(error("mission: {budget_s: -5}").find("mission.budget_s"), std::string::npos);
  EXPECT_NE(
      error("map: {view: {kind: scfusion}}").find("map.measured.kind 'tsdf' does not keep (one that does: octomap)"),
      std::string::npos);
  // Conservative planning on the SC layer alone would never leave the clearing radius.
  EXPECT_EQ(error("map: {view: {kind: sc_layer}}\nplanner: {collision: {mode: conservative}}"),
            "planner.collision.mode: 'conservative' traverses measured free space only, and map.view.kind 'sc_layer' "
            "answers no voxel as measured; plan optimistically on it");
  EXPECT_EQ(scenario("map: {view: {kind: sc_layer}}\nplanner: {collision: {mode: optimistic}}").map.view.kind,
            "sc_layer");
  // The planner's sphere holds the simulated body.
  EXPECT_EQ(error("mission: {body_radius: 0.4}"),
            "planner.collision.radius: must be at least mission.body_radius (0.4 m), got 0.35");
  EXPECT_EQ(scenario("mission: {body_radius: 0.35}").mission.body_radius, 0.35);
  // Found by fuzz_scenario: a planner section that is a scalar escaped as yaml-cpp's BadSubscript.
  EXPECT_EQ(error("planner: ramp}").find("planner: expected a mapping"), 0u);
}

TEST(Mission, ThePlannersSensorModelIsTheCamerasUnlessSmaller) {
  // Defaults: range, vertical FoV and the window of the horizontal FoV from `camera`.
  const Scenario wide = scenario("camera: {width: 160, height: 120, hfov_deg: 120, max_range: 4}");
  EXPECT_DOUBLE_EQ(wide.planner.gain.ray_casting.range, 4.0);
  EXPECT_NEAR(wide.planner.gain.ray_casting.vertical_fov_deg,
              2.0 * std::atan(std::tan(M_PI / 3.0) * 0.75) * 180.0 / M_PI, 1e-9);
  EXPECT_EQ(wide.planner.gain.yaw_window, 4);  // 120 deg of 30-deg sections
  EXPECT_EQ(scenario("{}").planner.gain.yaw_window, 3);
  // Smaller is allowed; larger is refused naming both keys.
  EXPECT_DOUBLE_EQ(scenario("planner: {gain: {ray_casting: {range: 3}}}").planner.gain.ray_casting.range, 3.0);
  EXPECT_EQ(error("planner: {gain: {ray_casting: {range: 6}}}"),
            "planner.gain.ray_casting.range: 6 exceeds camera.max_range 5; the planner cannot see farther or wider "
            "than the camera");
  EXPECT_NE(error("planner: {gain: {ray_casting: {vertical_fov_deg: 90}}}").find("camera.hfov_deg"), std::string::npos);
  EXPECT_EQ(error("planner: {gain: {yaw_window: 4}}"),
            "planner.gain.yaw_window: 4 sections of 30 deg exceed camera.hfov_deg 90 (at most 3)");
  // Regressions: a non-finite range and rays denser than a quarter voxel.
  EXPECT_NE(error("planner: {gain: {ray_casting: {range: .inf}}}").find("planner.gain.ray_casting.range"),
            std::string::npos);
  EXPECT_EQ(error("planner: {gain: {ray_casting: {ray_spacing: 1e-9}}}"),
            "planner.gain.ray_casting.ray_spacing: must be at least 0.25 voxels, got 1e-09");
}

TEST(Mission, NoKindChangesAnotherPartsSettings) {
  EXPECT_EQ(error("planner: {kind: oracle, gain: {kind: sc}, collision: {mode: conservative}}"),
            "planner.kind: 'oracle' needs planner.collision.mode: optimistic (the true free space is known), not "
            "'conservative'");
  const Scenario oracle = scenario("planner: {kind: oracle, gain: {kind: sc}, collision: {mode: optimistic}}");
  EXPECT_EQ(oracle.planner.gain.kind, "sc");
}

TEST(Mission, TheFrontierPlannerCoversAClosedRoom) {
  Mission mission(scenario(kRoomScenario, {"planner.kind=frontier"}));
  const auto r = mission.run();
  EXPECT_FALSE(r.collision_time.has_value());
  EXPECT_GT(r.metrics.back().all.C, 0.8);
  EXPECT_GT(r.motions.size(), 2u);
}

// The planning data of a step: ids are unique, every parent is a candidate of the step.
void expectConsistentTree(const planners::PlanningData& d) {
  std::set<int> ids;
  for (const auto& c : d.candidates) EXPECT_TRUE(ids.insert(c.id).second) << "candidate id " << c.id << " twice";
  for (const auto& c : d.candidates)
    EXPECT_TRUE(c.parent == -1 || ids.count(c.parent)) << "parent " << c.parent << " is not a candidate";
}

TEST(Mission, RecordsWhatThePlannerChoseAtEachMotion) {
  for (const std::string kind : {"nbv", "frontier"}) {
    SCOPED_TRACE(kind);
    const auto r = Mission(scenario(kRoomScenario, {"mission.budget_s=15", "planner.kind=" + kind})).run();
    ASSERT_EQ(r.planner_steps.size(), r.motions.size());
    size_t explored = 0;
    for (size_t i = 0; i < r.motions.size(); ++i) {
      const planners::PlanningData& d = r.planner_steps[i].data;
      EXPECT_EQ(r.planner_steps[i].time, r.motions[i].time);
      EXPECT_EQ(d.kind, kind);
      expectConsistentTree(d);
      if (r.motions[i].kind != planners::MotionKind::Explore) continue;
      ++explored;
      const auto chosen = std::find_if(d.candidates.begin(), d.candidates.end(),
                                       [&](const planners::PlanningCandidate& c) { return c.id == d.chosen; });
      ASSERT_NE(chosen, d.candidates.end()) << "the chosen candidate " << d.chosen << " is not among the step's";
      if (kind == "nbv") {  // the tree flies to the chosen node itself (the frontier planner a horizon of the way)
        EXPECT_LT((chosen->position - r.motions[i].target.position).norm(), 1e-9);
        EXPECT_EQ(chosen->parent, -1);  // the tree is re-rooted at its choice
      } else {
        EXPECT_FALSE(d.clusters.empty());
      }
    }
    EXPECT_GT(explored, 1u);
  }
}

TEST(Mission, RecordPlannerFalseWritesNoPlannerFile) {
  const std::string on = test::tempPath("planner_on"), off = test::tempPath("planner_off");
  for (const auto& [dir, value] : {std::pair{on, "true"}, std::pair{off, "false"}}) {
    Mission m(scenario(kRoomScenario, {"mission.budget_s=3", std::string("mission.record_planner=") + value}));
    const auto r = m.run();
    EXPECT_EQ(r.planner_steps.empty(), std::string(value) == "false");
    experiments::writeMissionOutputs(m, r, dir);
  }
  EXPECT_TRUE(std::filesystem::exists(on + "/viewer_planner.bin.gz"));
  EXPECT_FALSE(std::filesystem::exists(off + "/viewer_planner.bin.gz"));
  EXPECT_NE(error("mission: {record_planner: maybe}").find("mission.record_planner"), std::string::npos);
}

TEST(Mission, PlannerViewOfSavedMapsIsTheRunsView) {
  // A run's saved maps, loaded into a fresh mission, give the planner the map the run ended with.
  const auto overrides = std::vector<std::string>{"mission.budget_s=10"};
  Mission run(scenario(kRoomScenario, overrides));
  const auto result = run.run();
  const std::string dir = test::tempPath("saved_run");
  experiments::writeMissionOutputs(run, result, dir);
  Mission loaded(scenario(kRoomScenario, overrides));
  loaded.loadMaps(dir);
  const planners::MapView a = run.plannerView(), b = loaded.plannerView();
  ASSERT_NE(b.esdf, nullptr);
  EXPECT_EQ(b.ground_truth, nullptr);  // the nbv kind plans on the hierarchical map
  size_t compared = 0;
  for (size_t i = 0; i < run.groundTruth().size(); i += 13) {
    const core::VoxelIndex v = run.groundTruth().voxelAt(i);
    EXPECT_EQ(a.map->query(v).state, b.map->query(v).state);
    EXPECT_EQ(a.map->query(v).source, b.map->query(v).source);
    ++compared;
  }
  EXPECT_GT(compared, 1000u);
  EXPECT_THROW(loaded.loadMaps(dir + "/missing"), Error);
}

TEST(Mission, RecordedRunReplaysToIdenticalMetrics) {
  // The room with scene completion by the oracle, recorded, then flown again from the recording.
  const std::vector<std::string> with_sc = {"mission.budget_s=10", "mission.predict_rate=1",
                                            "map.view.kind=hierarchical", "planner.gain.kind=sc"};
  const std::string record = test::tempPath("room.rec");
  Mission recorded(scenario(kRoomScenario, with_sc), record);
  const auto r = recorded.run();
  const auto recording = learning::Recording::load(record);
  EXPECT_EQ(recording.frameCount(), r.frames);
  EXPECT_EQ(recording.predictionCount(), r.predictions);
  EXPECT_EQ(recording.header().predictor, "oracle");

  auto replay = with_sc;
  replay.push_back("predictor.kind=replay");
  replay.push_back("predictor.replay.file=" + record);
  Mission replayed(scenario(kRoomScenario, replay));
  EXPECT_EQ(metricsCsv(replayed.run(), "replayed.csv"), metricsCsv(r, "recorded.csv"));
}

TEST(Mission, ReplayFollowsTheRecordedFramesAndReproducesTheRun) {
  // mission.replay takes the recorded poses instead of the planner's: the same map setup then gives
  // the recorded metrics bit for bit, whatever the planner section says.
  const std::vector<std::string> with_sc = {"mission.budget_s=10", "mission.predict_rate=1",
                                            "map.view.kind=hierarchical", "planner.gain.kind=sc"};
  const std::string record = test::tempPath("followed.rec");
  const auto r = Mission(scenario(kRoomScenario, with_sc), record).run();

  auto follow = with_sc;
  follow.push_back("mission.replay=" + record);
  follow.push_back("planner.gain.kind=exp");
  const auto f = Mission(scenario(kRoomScenario, follow)).run();
  EXPECT_EQ(metricsCsv(f, "followed.csv"), metricsCsv(r, "recorded_run.csv"));
  EXPECT_EQ(f.frames, r.frames);
  EXPECT_EQ(f.predictions, r.predictions);
  ASSERT_EQ(f.flown.size(), r.flown.size());
  for (size_t i = 0; i < f.flown.size(); ++i) EXPECT_LT((f.flown[i].position - r.flown[i].position).norm(), 1e-12);
  EXPECT_TRUE(f.motions.empty());

  // A longer budget than the recording: the metrics stay frozen after its last frame.
  follow.push_back("mission.budget_s=30");
  const auto longer = Mission(scenario(kRoomScenario, follow)).run();
  EXPECT_DOUBLE_EQ(longer.sim_time_s, 10.0);
  EXPECT_DOUBLE_EQ(longer.metrics.back().time, 30.0);
  EXPECT_DOUBLE_EQ(longer.metrics.back().all.C, r.metrics.back().all.C);
}

TEST(Mission, ReplayRefusesARecordingOfAnotherSetup) {
  const std::string record = test::tempPath("setup.rec");
  Mission(scenario(kRoomScenario, {"mission.budget_s=2", "mission.predict_rate=1"}), record).run();
  auto error = [&](std::vector<std::string> overrides) {
    overrides.push_back("mission.replay=" + record);
    return test::errorOf([&] { Mission m(scenario(kRoomScenario, overrides)); });
  };
  EXPECT_NE(error({"world.seed=6"}).find("another `world` section"), std::string::npos);
  EXPECT_NE(error({"camera.width=80"}).find("another `camera` section"), std::string::npos);
  EXPECT_NE(error({"predictor.kind=replay", "predictor.replay.file=" + record}).find("holds predictions of 'oracle'"),
            std::string::npos);
  EXPECT_NE(test::errorOf([&] {
              Mission m(scenario(kRoomScenario, {"mission.replay=" + record}), test::tempPath("again.rec"));
            }).find("records nothing new"),
            std::string::npos);
  EXPECT_EQ(error({}), "");  // the recorded setup itself is accepted
  // A recording whose run never ran (only its header was written) is refused, not replayed.
  const std::string empty = test::tempPath("empty.rec");
  { Mission never_run(scenario(kRoomScenario), empty); }
  EXPECT_NE(
      test::errorOf([&] { Mission m(scenario(kRoomScenario, {"mission.replay=" + empty})); }).find("holds no frames"),
      std::string::npos);
  EXPECT_NE(test::errorOf([&] {
              Mission m(scenario(kRoomScenario, {"mission.replay=/nonexistent.rec"}));
            }).find("/nonexistent.rec"),
            std::string::npos);
}

// Continuous flight (planner.execution.replan: ahead with the `ceres` back-end) on the default
// world: the tree with and without shortcut paths, and the frontier planner replanning while it flies
// (as frontier_tsdf.yaml). At every switch the new trajectory starts where the robot's reference is,
// and the velocity jumps no more than a_max allows between the samples on either side; every
// trajectory keeps the limits by its own samples; no sample touches the world.
struct FlightCase {
  const char* name;
  std::vector<std::string> sets;
};
class FlyingAhead : public ::testing::TestWithParam<FlightCase> {};

TEST_P(FlyingAhead, IsContinuousWithinTheLimitsAndCollisionFree) {
  const Scenario sc = scenario(R"(
world: {seed: 0}
map: {measured: {kind: tsdf}, view: {kind: measured}}
predictor: {kind: oracle}
planner:
  gain: {kind: exp}
  collision: {mode: conservative}
  tree: {path_segments: 3}
  trajectory: {backend: ceres}
  execution: {replan: ahead}
mission: {budget_s: 40, predict_rate: 0, eval_period: 10}
)",
                               GetParam().sets);
  const auto r = Mission(sc).run();
  ASSERT_FALSE(r.collision_time.has_value());
  const auto& limits = sc.planner.limits;
  const experiments::WorldCollision world(sim::loadWorld(sc.world));
  constexpr double kSlack = 1e-6;
  int switches = 0, refined = 0;
  for (size_t m = 0; m < r.motions.size(); ++m) {
    const auto& samples = r.motions[m].trajectory.samples();
    refined += r.motions[m].trajectory_backend == "ceres";
    for (size_t i = 1; i < samples.size(); ++i) {
      const double dt = samples[i].time - samples[i - 1].time;
      ASSERT_GT(dt, 0.0);
      EXPECT_LE(samples[i].velocity.norm(), limits.v_max + kSlack);
      EXPECT_LE((samples[i].velocity - samples[i - 1].velocity).norm(), limits.a_max * dt + kSlack)
          << "motion " << m << " sample " << i;
      EXPECT_LE(std::abs(samples[i].yaw_rate), limits.yaw_rate_max + kSlack);
    }
    // What was flown of it: a motion replaced ahead ends where the next one starts.
    const double flown_until = m + 1 < r.motions.size() ? r.motions[m + 1].time : samples.back().time;
    for (const auto& s : samples)
      if (s.time <= flown_until) {
        EXPECT_FALSE(world.collides(s.position, sc.mission.body_radius)) << "motion " << m << " at " << s.time;
      }
    if (m == 0) continue;
    const auto& before = r.motions[m - 1].trajectory;
    const double t = r.motions[m].time;
    if (t >= before.endTime()) continue;  // the last motion was flown to its end: no switch
    ++switches;
    const std::string what =
        fmt::format("switch at {} to a {} motion by {} (fallback {})", t, planners::toString(r.motions[m].kind),
                    r.motions[m].trajectory_backend, planners::toString(r.motions[m].fallback));
    EXPECT_TRUE(samples.front().position.isApprox(before.sample(t).position, 1e-9)) << what;
    // The last sample of the old trajectory before t and the first of the new one after it.
    const auto& old_samples = before.samples();
    const auto last = std::prev(std::upper_bound(old_samples.begin(), old_samples.end(), t,
                                                 [](double x, const auto& s) { return x < s.time; }));
    const auto next = std::find_if(samples.begin(), samples.end(), [&](const auto& s) { return s.time > t; });
    ASSERT_NE(next, samples.end());
    EXPECT_LE((next->velocity - last->velocity).norm(), limits.a_max * (next->time - last->time) + kSlack) << what;
  }
  EXPECT_GT(switches, 3) << "the robot planned ahead";
  EXPECT_GT(refined, 3) << "the ceres back-end flew";
}

INSTANTIATE_TEST_SUITE_P(
    Mission, FlyingAhead,
    ::testing::Values(FlightCase{"TreeThroughEveryNode", {"planner.execution.shortcut=false"}},
                      FlightCase{"TreeShortcut", {"planner.execution.shortcut=true"}},
                      FlightCase{"Frontier", {"planner.kind=frontier", "planner.execution.replan_period=1.5"}}),
    [](const auto& info) { return std::string(info.param.name); });
