#include <filesystem>

#include <gtest/gtest.h>

#include "scx/core/error.h"
#include "scx/experiments/plot.h"
#include "test_util.h"

TEST(Plot, WritesDataScriptAndPicture) {
  const std::string stem = scx::test::tempPath("coverage");
  scx::experiments::plotLines(stem,
                              {{"SC-Explorer", {0, 1, 2}, {0, 0.5, 0.8}, {0, 0.05, 0.02}},
                               {"Active3D's", {0, 1, 2}, {0, 0.3, 0.6}, {}}},
                              {"coverage", "time [min]", "C", 0, 1});
  for (const char* ext : {".dat", ".gp", ".png"}) EXPECT_TRUE(std::filesystem::exists(stem + ext)) << ext;
  EXPECT_GT(std::filesystem::file_size(stem + ".png"), 1000u);
  EXPECT_THROW(scx::experiments::plotLines(stem, {{"bad", {0, 1}, {0}, {}}}, {}), scx::Error);
}
