#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <string>
#include <tuple>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <stb/stb_image.h>

#include "scx/core/files.h"
#include "scx/core/ground_truth_grid.h"
#include "scx/core/image_io.h"
#include "scx/core/semantic_class.h"
#include "scx/experiments/cli.h"
#include "test_util.h"

namespace {

int run(std::initializer_list<std::string> args) {
  std::vector<std::string> storage{"scx"};
  storage.insert(storage.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& s : storage) argv.push_back(s.data());
  return scx::experiments::runCli(static_cast<int>(argv.size()), argv.data());
}

// The exit code and what stderr received.
std::pair<int, std::string> runCaptured(std::initializer_list<std::string> args) {
  testing::internal::CaptureStderr();
  const int code = run(args);
  return {code, testing::internal::GetCapturedStderr()};
}

// A user error: exit 2 and one line "scx: error: <expected>".
void expectRefusal(std::initializer_list<std::string> args, const std::string& expected) {
  const auto [code, err] = runCaptured(args);
  EXPECT_EQ(code, 2) << err;
  EXPECT_EQ(err, "scx: error: " + expected + "\n");
}

std::string writeFile(const std::string& name, const std::string& text) {
  const std::string path = scx::test::tempPath(name);
  scx::core::writeTextAtomic(path, text);
  return path;
}

const char* kRoomWorld =
    "units: m\nrooms:\n  - {min: [-0.1, -0.1], max: [4.1, 3.1], height: 2.5, wall_thickness: 0.2}\n"
    "start: [2, 1.5, 1.2]\n";

}  // namespace

// `scx --version` names the version and a commit of this checkout's history (the one it was built
// from; a commit made after the build is newer, so HEAD itself is not required).
TEST(Cli, VersionNamesTheCommitItWasBuiltFrom) {
  const auto run = [](const std::string& command, std::string& text) {
    text.clear();
    FILE* pipe = ::popen(command.c_str(), "r");
    char buffer[256];
    while (pipe && std::fgets(buffer, sizeof buffer, pipe)) text += buffer;
    return pipe ? ::pclose(pipe) : -1;
  };
  std::string version, ignored;
  ASSERT_EQ(run("'" SCX_BINARY "' --version", version), 0);
  EXPECT_EQ(version.rfind("scx ", 0), 0u) << version;
  const size_t at = version.find("(commit ");
  ASSERT_NE(at, std::string::npos) << version;
  const std::string commit = version.substr(at + 8, 40);
  ASSERT_EQ(commit.find_first_not_of("0123456789abcdef"), std::string::npos) << version;
  EXPECT_EQ(run("git -C '" SCX_SOURCE_DIR "' merge-base --is-ancestor " + commit + " HEAD", ignored), 0) << version;
}

TEST(Cli, WorldWritesMeshGroundTruthAndFloorPlan) {
  const std::string out = scx::test::tempPath("cli_world");
  ASSERT_EQ(run({"world", "--seed", "2", "--set", "world.generator.size=6,5", "--set", "world.generator.max_rooms=2",
                 "--set", "world.generator.min_rooms=2", "--out", out}),
            0);
  for (const char* f : {"/world.ply", "/ground_truth.bin", "/floor_plan.png"})
    EXPECT_TRUE(std::filesystem::exists(out + f)) << f;
  const auto grid = scx::core::GroundTruthGrid::load(out + "/ground_truth.bin");
  EXPECT_GT(grid.observableCount(), 0u);
  EXPECT_NEAR(grid.dims().x() * 0.08, 6.0, 0.5);
}

TEST(Cli, RenderWritesDepthInMillimetres) {
  const std::string world = scx::test::tempPath("cli_room.yaml");
  scx::core::writeTextAtomic(world,
                             "units: m\nrooms:\n  - {min: [-0.1, -0.1], max: [4.1, 3.1], height: 2.5, "
                             "wall_thickness: 0.2}\nstart: [2, 1.5, 1.2]\n");
  const std::string out = scx::test::tempPath("cli_render");
  ASSERT_EQ(run({"render", "--world", world, "--pose", "3,1.5,1.25,0", "--out", out}), 0);
  const auto depth = scx::core::readPngGray16(out + "/depth.png");
  ASSERT_EQ(depth.width, 160);
  ASSERT_EQ(depth.height, 120);
  EXPECT_EQ(depth.values[60 * 160 + 80], 1000);  // the wall at x = 4 is 1 m ahead
  for (const char* f : {"/depth.pfm", "/labels.png", "/camera.yaml"}) EXPECT_TRUE(std::filesystem::exists(out + f));
  // class_ids.png: one 8-bit channel of class ids.
  int w = 0, h = 0, channels = 0;
  unsigned char* ids = stbi_load((out + "/class_ids.png").c_str(), &w, &h, &channels, 0);
  ASSERT_NE(ids, nullptr);
  EXPECT_EQ(channels, 1);
  EXPECT_EQ(w * h, 160 * 120);
  EXPECT_EQ(ids[60 * 160 + 80], static_cast<int>(scx::core::SemanticClass::Wall));
  stbi_image_free(ids);
}

TEST(Cli, UserErrorsExitWithTwo) {
  const std::string out = scx::test::tempPath("cli_errors");
  EXPECT_EQ(run({"render", "--world", "seed:0", "--pose", "1,2,3", "--out", out}), 2);
  EXPECT_EQ(run({"render", "--world", "/nonexistent.yaml", "--pose", "1,2,1,0", "--out", out}), 2);
  EXPECT_EQ(run({"world", "--seed", "1", "--set", "world.generator.stlye=office", "--out", out}), 2);
  EXPECT_EQ(run({"world", "--seed", "1", "--set", "world.generator.size=1,1", "--out", out}), 2);
  EXPECT_EQ(run({"nosuchcommand"}), 2);
}

TEST(Cli, EvalScJsonLeadsWithSscnetsInRoomProtocol) {
  // The headline figures count the camera's room only, a subset of all labelled voxels.
  const std::string data = scx::test::tempPath("cli_sc_data");
  ASSERT_EQ(run({"dataset", "--split", "test", "--worlds", "1", "--views", "2", "--out", data}), 0);
  testing::internal::CaptureStdout();
  ASSERT_EQ(run({"eval-sc", "--model", "geometric", "--data", data, "--json"}), 0);
  const auto j = nlohmann::json::parse(testing::internal::GetCapturedStdout());
  for (const char* key : {"precision", "recall", "iou"}) {
    EXPECT_GE(j[key].get<double>(), 0.0) << key;
    EXPECT_LE(j[key].get<double>(), 1.0) << key;
  }
  EXPECT_EQ(j["frames"], 2);
  for (const char* count : {"tp", "fp", "fn"}) {
    EXPECT_LE(j[count].get<long>(), j["all_labelled"][count].get<long>()) << count;
    EXPECT_LE(j["outside_frustum"][count].get<long>(), j["all_labelled"]["outside_frustum"][count].get<long>())
        << count;
  }
  EXPECT_GT(j["all_labelled"]["tp"].get<long>() + j["all_labelled"]["fn"].get<long>(), 0);
}

TEST(Cli, WorldConfigTakesAScenarioOrAWorldFileByContent) {
  const std::string out = scx::test::tempPath("cli_world_kinds");
  const std::string world = writeFile("kinds_room.yaml", kRoomWorld);
  const std::string cloud =
      writeFile("kinds_cloud.pcd", "# .PCD v0.7\nFIELDS x y z\nPOINTS 2\nDATA ascii\n0 0 0\n1 1 1\n");
  const std::string scenario =
      writeFile("kinds_scenario.yaml", "world: {file: " + world + "}\nmap: {measured: {voxel_size: 0.1}}\n");
  for (const std::string& config : {world, cloud, scenario}) {
    ASSERT_EQ(run({"world", "--config", config, "--out", out}), 0) << config;
    EXPECT_TRUE(std::filesystem::exists(out + "/ground_truth.bin"));
  }
  // The scenario's map.measured.voxel_size is the ground truth's voxel size.
  EXPECT_EQ(scx::core::GroundTruthGrid::load(out + "/ground_truth.bin").voxelSize(), 0.1);
  // A world file stands for `world: {file: F}`: --set reaches its section.
  ASSERT_EQ(run({"world", "--config", world, "--set", "world.start=1,1,1", "--out", out}), 0);
  // render --world takes the same.
  EXPECT_EQ(run({"render", "--world", scenario, "--width", "32", "--height", "24", "--out", out}), 0);
  EXPECT_EQ(run({"render", "--world", cloud, "--width", "32", "--height", "24", "--out", out}), 0);
}

TEST(Cli, WorldRefusesEveryUnknownKeyWithItsPath) {
  const std::string out = scx::test::tempPath("cli_world_keys");
  expectRefusal({"world", "--seed", "1", "--set", "foo=1", "--out", out}, "foo: unknown key");
  expectRefusal({"world", "--set", "map.measured.voxel_sise=0.1", "--out", out},
                "map.measured.voxel_sise: unknown key");
  const std::string bogus = writeFile("bogus.yaml", "world: {seed: 1}\nbogus_section: {a: 1}\n");
  expectRefusal({"world", "--config", bogus, "--out", out}, "bogus_section: unknown key");
  const std::string foo = writeFile("foo.yaml", "foo: 1\n");
  expectRefusal({"world", "--config", foo, "--out", out}, "foo: unknown key");
  const std::string world = writeFile("keys_room.yaml", kRoomWorld);
  expectRefusal({"world", "--config", world, "--set", "world.strat=1,1,1", "--out", out}, "world.strat: unknown key");
  expectRefusal({"render", "--world", world, "--set", "camera.widht=3", "--out", out}, "camera.widht: unknown key");
}

// `scx config` prints the resolved configuration: what was given, and every default beside it.
TEST(Cli, ConfigPrintsTheResolvedConfigurationWithDefaults) {
  const std::string scenario = writeFile("config_cmd.yaml", "seed: 3\nplanner: {collision: {radius: 0.4}}\n");
  testing::internal::CaptureStdout();
  const int code = run({"config", "--config", scenario, "--set", "mission.budget_s=60"});
  const std::string out = testing::internal::GetCapturedStdout();
  ASSERT_EQ(code, 0);
  const nlohmann::json j = nlohmann::json::parse(out);
  EXPECT_EQ(j.at("seed"), 3);
  EXPECT_EQ(j.at("planner").at("collision").at("radius"), 0.4);
  EXPECT_EQ(j.at("mission").at("budget_s"), 60);
  EXPECT_EQ(j.at("mission").at("eval_period"), 30);  // a default
  expectRefusal({"config", "--config", scenario, "--set", "mission.budget=1"}, "mission.budget: unknown key");
}

TEST(Cli, NegativeSeedsAreRefused) {
  const std::string out = scx::test::tempPath("cli_seeds");
  const auto [code, err] = runCaptured({"world", "--seed", "-1", "--out", out});
  EXPECT_EQ(code, 2) << err;
  EXPECT_EQ(err.find("18446744073709551615"), std::string::npos) << err;
  expectRefusal({"render", "--world", "seed:-1", "--out", out},
                "world.seed: expected a non-negative integer, got '-1'");
  EXPECT_EQ(runCaptured({"render", "--world", "seed:1", "--noise-seed", "-1", "--out", out}).first, 2);
}

TEST(Cli, DuplicateKeysInAConfigAreRefused) {
  const std::string out = scx::test::tempPath("cli_dup");
  const std::string dup = writeFile("dup.yaml", "seed: 0\nworld: {seed: 1}\nseed: 5\n");
  expectRefusal({"world", "--config", dup, "--out", out}, dup + ":3: seed: duplicate key");
}

TEST(Cli, UnknownSubcommandAndCameraSizeAreNamed) {
  expectRefusal({"wrold"},
                "unknown subcommand 'wrold'; expected one of world, render, explore, sweep, report, "
                "dataset, train, eval-sc, calibrate, view, plan, config");
  const std::string out = scx::test::tempPath("cli_camera");
  expectRefusal({"render", "--world", "seed:0", "--height", "0", "--out", out},
                "camera.height: must be in [1, 8192] px, got 0");
}

TEST(Cli, HostileWorldFilesGiveOneLineAndExitTwo) {
  const std::string out = scx::test::tempPath("cli_hostile");
  const std::string huge = writeFile("huge.pcd", "FIELDS x y z\nPOINTS 1000000000000000\nDATA ascii\n1 2 3\n");
  expectRefusal({"world", "--config", huge, "--out", out},
                huge + ": 1000000000000000 points exceed world.limits.max_points = 50000000");
  const std::string count = writeFile("count.pcd", "FIELDS x y z\nCOUNT 1 1 2000000000\nPOINTS 1\nDATA ascii\n1 2 3\n");
  expectRefusal({"render", "--world", count, "--out", out},
                count + ": invalid COUNT of field z 2000000000 (expected 1..65536)");
  const std::string noend = writeFile("noend.ply", "ply\nformat ascii 1.0\n");
  expectRefusal({"world", "--config", noend, "--out", out}, noend + ": PLY header has no end_header line");
  const std::string room = writeFile("start_room.yaml", kRoomWorld);
  const auto [code, err] = runCaptured({"world", "--config", room, "--set", "world.start=100,100,1", "--out", out});
  EXPECT_EQ(code, 2);
  EXPECT_EQ(err.rfind("scx: error: world.start: (100.000000, 100.000000, 1.000000) lies outside the world's bounds", 0),
            0u)
      << err;
}

// Ctrl-C in a mission: the flight ends, the outputs are written with "completed": false, no
// completion marker (a sweep reruns it), exit 2; --progress printed a line per evaluation before.
TEST(Cli, SigintEndsAMissionCleanlyAndUnfinished) {
  const std::string dir = scx::test::tempPath("cli_sigint");
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string world = writeFile("sigint_room.yaml", kRoomWorld);
  const std::string config = writeFile("sigint_scenario.yaml", "world: {file: " + world +
                                                                   "}\npredictor: {kind: oracle}\n"
                                                                   "mission: {budget_s: 900, eval_period: 1}\n");
  const std::string out = dir + "/run", log = dir + "/stderr.txt";
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    std::freopen(log.c_str(), "w", stderr);
    std::freopen("/dev/null", "w", stdout);
    ::execl(SCX_BINARY, "scx", "explore", "--config", config.c_str(), "--progress", "--out", out.c_str(),
            static_cast<char*>(nullptr));
    std::_Exit(127);
  }
  // Stop it once two evaluations are in metrics.csv (a header and two rows).
  for (int i = 0; i < 1200; ++i) {
    std::ifstream csv(out + "/metrics.csv");
    int lines = 0;
    for (std::string line; std::getline(csv, line);) ++lines;
    if (lines >= 3) break;
    ::usleep(50000);
  }
  ASSERT_EQ(::kill(pid, SIGINT), 0);
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  const std::string err = scx::core::readText(log);
  ASSERT_TRUE(WIFEXITED(status)) << err;
  EXPECT_EQ(WEXITSTATUS(status), 2) << err;
  EXPECT_NE(err.find("scx: error: mission stopped by SIGINT at "), std::string::npos) << err;
  EXPECT_NE(err.find("info] explore: 1 / 900 s, C "), std::string::npos) << err;
  const auto summary = nlohmann::json::parse(scx::core::readText(out + "/summary.json"));
  EXPECT_FALSE(summary.at("completed").get<bool>());
  EXPECT_LT(summary.at("sim_time_s").get<double>(), 900.0);
  EXPECT_FALSE(std::filesystem::exists(out + "/complete.json"));
  for (const char* f : {"/metrics.csv", "/trajectory.csv", "/measured.bt", "/sc_voxels.ply"})
    EXPECT_TRUE(std::filesystem::exists(out + f)) << f;
}

// --help shows each option's default; --quiet keeps the set-up lines off stderr, which shows them otherwise.
TEST(Cli, HelpShowsDefaultsAndQuietSilencesTheLog) {
  testing::internal::CaptureStdout();
  EXPECT_EQ(run({"render", "--help"}), 0);
  const std::string help = testing::internal::GetCapturedStdout();
  EXPECT_NE(help.find("--width INT=160"), std::string::npos) << help;
  EXPECT_NE(help.find("--hfov FLOAT=90"), std::string::npos) << help;
  const std::string world = writeFile("quiet_room.yaml", kRoomWorld), out = scx::test::tempPath("cli_quiet");
  testing::internal::CaptureStdout();
  auto [code, err] = runCaptured({"world", "--config", world, "--out", out});
  EXPECT_EQ(code, 0);
  EXPECT_NE(err.find("info] set-up: ground truth built in "), std::string::npos) << err;
  std::tie(code, err) = runCaptured({"--quiet", "world", "--config", world, "--out", out});
  testing::internal::GetCapturedStdout();
  EXPECT_EQ(code, 0);
  EXPECT_EQ(err, "");
}
