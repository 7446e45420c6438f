// Shipped files are found from any working directory: a program of the build tree reads the source
// tree; a path that exists from the working directory, an absolute one, or one found nowhere is
// returned as given (so that errors name what the user wrote).
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "scx/core/data_files.h"
#include "test_util.h"

namespace fs = std::filesystem;

namespace {

// Runs the test body from another directory and comes back.
class FromElsewhere : public ::testing::Test {
 protected:
  void SetUp() override {
    previous_ = fs::current_path();
    const fs::path elsewhere = scx::test::tempPath("data_files_elsewhere");
    fs::create_directories(elsewhere);
    fs::current_path(elsewhere);
  }
  void TearDown() override { fs::current_path(previous_); }

 private:
  fs::path previous_;
};

}  // namespace

TEST_F(FromElsewhere, TheShippedModelIsFoundInTheSourceTree) {
  const std::string model = "learning/models/scx_sc_net.scxnet";
  ASSERT_FALSE(fs::exists(model));
  const std::string found = scx::core::findDataFile(model);
  EXPECT_TRUE(fs::equivalent(found, fs::path(SCX_SOURCE_DIR) / model)) << found;
}

TEST_F(FromElsewhere, PathsThatExistAreAbsoluteOrAreFoundNowhereStayAsGiven) {
  std::ofstream("here.yaml") << "a: 1\n";
  EXPECT_EQ(scx::core::findDataFile("here.yaml"), "here.yaml");
  EXPECT_EQ(scx::core::findDataFile("/no/such/file.yaml"), "/no/such/file.yaml");
  EXPECT_EQ(scx::core::findDataFile("no/such/file.yaml"), "no/such/file.yaml");
  EXPECT_EQ(scx::core::findDataFile(""), "");
}
