// The studies scx ships read and validate as they are: every scenario of experiments/configs and
// every run of every sweep of experiments/sweeps (its scenario with the run's overrides), so that a
// typo in a sweep nobody has run yet is found here, not an hour into a study.
#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "scx/core/config.h"
#include "scx/experiments/scenario.h"
#include "scx/experiments/sweep.h"

using namespace scx;

namespace {

std::vector<std::string> yamlFilesIn(const std::string& folder) {
  std::vector<std::string> files;
  for (const auto& entry : std::filesystem::directory_iterator(std::string(SCX_SOURCE_DIR) + "/" + folder))
    if (entry.path().extension() == ".yaml") files.push_back(entry.path().string());
  std::sort(files.begin(), files.end());
  return files;
}

// Paths inside the configs (models, world files) are relative to the repository root.
class ShippedStudies : public ::testing::Test {
 protected:
  void SetUp() override {
    cwd_ = std::filesystem::current_path();
    std::filesystem::current_path(SCX_SOURCE_DIR);
  }
  void TearDown() override { std::filesystem::current_path(cwd_); }
  std::filesystem::path cwd_;
};

TEST_F(ShippedStudies, EveryScenarioValidates) {
  const auto files = yamlFilesIn("experiments/configs");
  ASSERT_FALSE(files.empty());
  for (const std::string& file : files)
    EXPECT_NO_THROW(experiments::Scenario::fromYaml(core::loadYamlFile(file))) << file;
}

TEST_F(ShippedStudies, EveryRunOfEverySweepValidates) {
  const auto files = yamlFilesIn("experiments/sweeps");
  ASSERT_FALSE(files.empty());
  for (const std::string& file : files) {
    const experiments::SweepSpec spec = experiments::loadSweep(file);
    EXPECT_FALSE(spec.runs.empty()) << file;
    for (const experiments::SweepRun& run : spec.runs) {
      YAML::Node root = core::loadYamlFile(run.scenario);
      for (const std::string& o : run.overrides) core::applyOverride(root, o);
      try {
        experiments::Scenario::fromYaml(root);
      } catch (const std::exception& e) {
        ADD_FAILURE() << file << ": run " << run.id << ": " << e.what();
      }
    }
  }
}

}  // namespace
