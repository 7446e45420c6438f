// What a mission writes besides its maps: the scenario as summary.json records it (YAML scalars typed
// as they read back), and the flown poses as trajectory.csv and in TUM format.
#include <cmath>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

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
