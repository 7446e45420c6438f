// `scx plan`: one planning step of a fresh planner on the maps a run saved, and on the map a
// recording had at a time, written as plan.json (README: "Planners on identical maps").
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "run_cli.h"
#include "scx/planners/frontier_options.h"
#include "test_util.h"

using scx::test::runCliWith;

namespace {

nlohmann::json readJson(const std::string& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

const std::vector<std::string> kSmallWorld{"--set", "world.generator.size=6,5",
                                           "--set", "world.generator.max_rooms=2",
                                           "--set", "world.generator.min_rooms=2"};
const char* kConfig = "experiments/configs/frontier_tsdf.yaml";

// One recorded 8-s frontier mission in a small world, shared by the tests.
const std::string& recordedRun() {
  static const std::string dir = [] {
    const std::string out = scx::test::tempPath("plan_run");
    std::vector<std::string> args{
        "explore", "--config", kConfig,  "--set", "mission.budget_s=8", "--record", out + "/recording.screc",
        "--out",   out,        "--force"};
    args.insert(args.end(), kSmallWorld.begin(), kSmallWorld.end());
    EXPECT_EQ(runCliWith(args), 0);
    return out;
  }();
  return dir;
}

std::vector<double> lastTrajectoryRow(const std::string& run_dir) {
  std::ifstream in(run_dir + "/trajectory.csv");
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  std::vector<double> row;
  std::stringstream s(last);
  for (std::string cell; std::getline(s, cell, ',');) row.push_back(std::stod(cell));
  return row;
}

}  // namespace

TEST(Plan, OnTheMapsARunSavedFromWhereItEnded) {
  const std::string out = scx::test::tempPath("plan_maps");
  std::vector<std::string> args{"plan", "--config", kConfig, "--maps", recordedRun(), "--budget-s", "3", "--out", out};
  args.insert(args.end(), kSmallWorld.begin(), kSmallWorld.end());
  ASSERT_EQ(runCliWith(args), 0);
  const nlohmann::json plan = readJson(out + "/plan.json");
  EXPECT_EQ(plan["kind"], "frontier");
  EXPECT_EQ(plan["source"]["maps"], recordedRun());
  EXPECT_EQ(plan["budget"]["unit"], "viewpoint evaluations");
  const int units = static_cast<int>(3 * scx::planners::FrontierOptions().evaluations_per_second);  // 3 s of budget
  EXPECT_EQ(plan["budget"]["units"], units);
  EXPECT_LE(plan["budget"]["spent"].get<int>(), units);
  const std::vector<double> end = lastTrajectoryRow(recordedRun());
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(plan["state"]["position"][i].get<double>(), end[1 + i], 1e-3);
  EXPECT_EQ(plan["parameters"]["ordering"], "rate");  // frontier_tsdf.yaml's
  if (!plan["target"].is_null()) {
    const auto& path = plan["target"]["path"];
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(path[0][i].get<double>(), end[1 + i], 1e-3);
    EXPECT_GE(plan["target"]["true_gain"].get<double>(), 0.0);
  }
  // candidates.ply holds one vertex per candidate.
  std::ifstream ply(out + "/candidates.ply");
  std::string line;
  size_t vertices = 0;
  while (std::getline(ply, line))
    if (line.rfind("element vertex ", 0) == 0) vertices = std::stoul(line.substr(15));
  EXPECT_EQ(vertices, plan["candidates"].size());
}

TEST(Plan, OnARecordingAtATimeWithAnotherKind) {
  const std::string out = scx::test::tempPath("plan_replay");
  std::vector<std::string> args{"plan", "--config", kConfig, "--replay",         recordedRun() + "/recording.screc",
                                "--at", "4",        "--set", "planner.kind=nbv", "--out",
                                out};
  args.insert(args.end(), kSmallWorld.begin(), kSmallWorld.end());
  ASSERT_EQ(runCliWith(args), 0);
  const nlohmann::json plan = readJson(out + "/plan.json");
  EXPECT_EQ(plan["kind"], "nbv");
  EXPECT_EQ(plan["source"]["at_s"], 4.0);
  EXPECT_EQ(plan["budget"]["unit"], "sampling attempts");
  // The robot where the recording was at 4 s (its frames come at the render rate of 5 Hz).
  EXPECT_NEAR(plan["state"]["time_s"].get<double>(), 4.0, 0.2 + 1e-9);
  EXPECT_FALSE(plan["candidates"].empty());  // the tree has grown from the root
}

TEST(Plan, RefusesAMissingOrAmbiguousSource) {
  const std::string out = scx::test::tempPath("plan_bad");
  EXPECT_EQ(runCliWith({"plan", "--config", kConfig, "--out", out}), 2);
  EXPECT_EQ(runCliWith({"plan", "--config", kConfig, "--replay", "r.screc", "--out", out}), 2);  // no --at
  EXPECT_EQ(runCliWith({"plan", "--config", kConfig, "--maps", "/nonexistent", "--out", out}), 2);
}
