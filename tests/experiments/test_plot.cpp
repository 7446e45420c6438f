#include <cstdlib>
#include <filesystem>

#include <gtest/gtest.h>

#include "scx/core/error.h"
#include "scx/experiments/plot.h"
#include "test_util.h"

TEST(Plot, WritesDataScriptAndPicture) {
  const std::string stem = scx::test::tempPath("coverage");
  scx::experiments::plotLines(
      stem, {{"SC-Explorer", {0, 1, 2}, {0, 0.5, 0.8}, {0, 0.05, 0.02}}, {"Active3D's", {0, 1, 2}, {0, 0.3, 0.6}, {}}},
      {"coverage", "time [min]", "C", 0, 1});
  for (const char* ext : {".dat", ".gp", ".png", ".pdf"}) EXPECT_TRUE(std::filesystem::exists(stem + ext)) << ext;
  EXPECT_GT(std::filesystem::file_size(stem + ".png"), 1000u);
  EXPECT_GT(std::filesystem::file_size(stem + ".pdf"), 1000u);
  // The script names its files relative to itself: moved with them, it draws them again.
  const std::string moved = scx::test::tempPath("moved_plot");
  std::filesystem::create_directories(moved);
  for (const char* ext : {".dat", ".gp"})
    std::filesystem::copy_file(stem + ext, moved + "/coverage" + ext,
                               std::filesystem::copy_options::overwrite_existing);
  ASSERT_EQ(std::system(("cd '" + moved + "' && gnuplot coverage.gp").c_str()), 0);
  EXPECT_GT(std::filesystem::file_size(moved + "/coverage.png"), 1000u);
  EXPECT_THROW(scx::experiments::plotLines(stem, {{"bad", {0, 1}, {0}, {}}}, {}), scx::Error);
}
