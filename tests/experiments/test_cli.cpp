#include <cstdio>
#include <filesystem>
#include <initializer_list>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "scx/core/files.h"
#include "scx/core/ground_truth_grid.h"
#include "scx/core/image_io.h"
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
  scx::core::writeTextAtomic(world, "units: m\nrooms:\n  - {min: [-0.1, -0.1], max: [4.1, 3.1], height: 2.5, "
                                    "wall_thickness: 0.2}\nstart: [2, 1.5, 1.2]\n");
  const std::string out = scx::test::tempPath("cli_render");
  ASSERT_EQ(run({"render", "--world", world, "--pose", "3,1.5,1.25,0", "--out", out}), 0);
  const auto depth = scx::core::readPngGray16(out + "/depth.png");
  ASSERT_EQ(depth.width, 160);
  ASSERT_EQ(depth.height, 120);
  EXPECT_EQ(depth.values[60 * 160 + 80], 1000);  // the wall at x = 4 is 1 m ahead
  for (const char* f : {"/depth.pfm", "/labels.png", "/camera.yaml"}) EXPECT_TRUE(std::filesystem::exists(out + f));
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
    EXPECT_LE(j["outside_frustum"][count].get<long>(), j["all_labelled"]["outside_frustum"][count].get<long>()) << count;
  }
  EXPECT_GT(j["all_labelled"]["tp"].get<long>() + j["all_labelled"]["fn"].get<long>(), 0);
}
