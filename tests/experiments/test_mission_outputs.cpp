// What a mission writes: the scenario as summary.json records it (YAML scalars typed as they read
// back), the flown poses as trajectory.csv and in TUM format, and its maps in standard formats.
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <octomap/OcTree.h>

#include "scx/core/files.h"
#include "scx/experiments/mission_outputs.h"
#include "test_util.h"

TEST(MissionOutputs, ConfigNumbersKeepTheirKind) {
  const nlohmann::json j = scx::experiments::yamlToJson(
      YAML::Load("{seed: 3, voxel: 0.08, big: 1e3, neg: -2, on: true, name: sc, list: [1, 2.5], empty: ~}"));
  EXPECT_TRUE(j["seed"].is_number_integer());
  EXPECT_EQ(j["seed"], 3);
  EXPECT_TRUE(j["voxel"].is_number_float());
  EXPECT_EQ(j["voxel"], 0.08);
  EXPECT_TRUE(j["big"].is_number_float());
  EXPECT_EQ(j["neg"], -2);
  EXPECT_EQ(j["on"], true);
  EXPECT_EQ(j["name"], "sc");
  EXPECT_TRUE(j["list"][0].is_number_integer());
  EXPECT_TRUE(j["list"][1].is_number_float());
  EXPECT_TRUE(j["empty"].is_null());
  // Reads back as the same YAML numbers.
  EXPECT_EQ(j["seed"].dump(), "3");
}

TEST(MissionOutputs, TumPosesEqualTheTrajectoryCsvs) {
  std::vector<scx::dynamics::MavState> flown(3);
  for (int i = 0; i < 3; ++i) {
    flown[i].time = 0.2 * i;
    flown[i].position = Eigen::Vector3d(1.0 + i, -2.5, 1.2);
    flown[i].yaw = -3.0 + 2.9 * i;  // through -pi .. pi
  }
  const std::string csv = scx::test::tempPath("trajectory.csv"), tum = scx::test::tempPath("trajectory.tum");
  scx::experiments::writeTrajectoryCsv(flown, csv);
  scx::experiments::writeTumTrajectory(flown, tum);
  std::ifstream c(csv), t(tum);
  std::string row;
  std::getline(c, row);  // header
  for (int i = 0; i < 3; ++i) {
    ASSERT_TRUE(std::getline(c, row));
    for (char& ch : row)
      if (ch == ',') ch = ' ';
    std::istringstream r(row);
    double time, x, y, z, yaw;
    r >> time >> x >> y >> z >> yaw;
    double ts, tx, ty, tz, qx, qy, qz, qw;
    ASSERT_TRUE(static_cast<bool>(t >> ts >> tx >> ty >> tz >> qx >> qy >> qz >> qw));
    EXPECT_EQ(ts, time);
    EXPECT_EQ(Eigen::Vector3d(tx, ty, tz), Eigen::Vector3d(x, y, z));
    EXPECT_EQ(qx, 0.0);
    EXPECT_EQ(qy, 0.0);
    EXPECT_NEAR(qx * qx + qy * qy + qz * qz + qw * qw, 1.0, 1e-8);
    EXPECT_NEAR(std::remainder(2.0 * std::atan2(qz, qw) - yaw, 2.0 * M_PI), 0.0, 1e-4);  // csv yaw has 4 decimals
  }
  double extra;
  EXPECT_FALSE(static_cast<bool>(t >> extra));
}

// What a mission writes in standard formats, for both measured layer kinds: measured.bt read back
// by the OctoMap library with the layer's occupied voxels; trajectory.tum one pose per
// trajectory.csv row; a measured_mesh.ply; sc_voxels.ply with its voxel size and only voxels inside
// the world.
TEST(MissionOutputs, AMissionsStandardFormatsReadBack) {
  for (const std::string kind : {"tsdf", "octomap"}) {
    YAML::Node root = YAML::Load(R"(
seed: 1
world: {seed: 5, generator: {size: [4.5, 4.0], min_rooms: 1, max_rooms: 1}}
predictor: {kind: oracle}
planner: {gain: {kind: exp}, collision: {mode: conservative}}
mission: {budget_s: 4, eval_period: 2}
)");
    root["map"]["measured"]["kind"] = kind;
    scx::experiments::Mission mission(scx::experiments::Scenario::fromYaml(root));
    const auto result = mission.run();
    const std::string dir = scx::test::tempPath("standard_formats_" + kind);
    scx::experiments::writeMissionOutputs(mission, result, dir);

    octomap::OcTree tree(0.1);
    ASSERT_TRUE(tree.readBinary(dir + "/measured.bt")) << kind;
    const auto& truth = mission.groundTruth();
    size_t occupied = 0, differing = 0;
    for (int z = 0; z < truth.dims().z(); ++z)
      for (int y = 0; y < truth.dims().y(); ++y)
        for (int x = 0; x < truth.dims().x(); ++x) {
          const scx::core::VoxelIndex v = truth.origin() + scx::core::VoxelIndex(x, y, z);
          const Eigen::Vector3d c = scx::core::voxelCenter(v, truth.voxelSize());
          const octomap::OcTreeNode* node = tree.search(c.x(), c.y(), c.z());
          const bool in_tree = node && tree.isNodeOccupied(node);
          const bool in_layer = mission.measured().state(v) == scx::core::VoxelState::Occupied;
          occupied += in_layer;
          differing += in_tree != in_layer;
        }
    EXPECT_GT(occupied, 500u) << kind;
    EXPECT_EQ(differing, 0u) << kind;

    std::ifstream csv(dir + "/trajectory.csv"), tum(dir + "/trajectory.tum");
    size_t csv_rows = 0, tum_rows = 0;
    for (std::string line; std::getline(csv, line);) ++csv_rows;
    for (std::string line; std::getline(tum, line);) ++tum_rows;
    EXPECT_EQ(tum_rows + 1, csv_rows) << kind;  // the CSV has a header
    EXPECT_EQ(tum_rows, result.flown.size());

    EXPECT_GT(std::filesystem::file_size(dir + "/measured_mesh.ply"), 1000u) << kind;
    const auto ply = scx::core::readFileBytes(dir + "/sc_voxels.ply");
    const std::string text(ply.begin(), ply.end());
    EXPECT_NE(text.find("comment voxel_size 0.08 "), std::string::npos);
    const size_t body = text.find("end_header\n") + 11;
    const size_t n = std::stoul(text.substr(text.find("element vertex ") + 15));
    ASSERT_EQ(ply.size(), body + 15 * n);
    const Eigen::AlignedBox3d bounds = mission.world().bounds();
    for (size_t i = 0; i < n; ++i) {
      float p[3];
      std::memcpy(p, ply.data() + body + 15 * i, 12);
      EXPECT_TRUE(bounds.contains(Eigen::Vector3d(p[0], p[1], p[2]))) << kind << " point " << i;
    }
  }
}
