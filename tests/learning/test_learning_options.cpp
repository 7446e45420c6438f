// The learning commands' option structs (scx dataset, scx train, the geometric predictor) validate
// by their field lists: every number just outside its range is refused naming its key, and every
// key set to its own listed value is accepted.
#include <string>

#include <gtest/gtest.h>

#include "out_of_range.h"
#include "scx/learning/dataset.h"
#include "scx/learning/geometric_predictor.h"
#include "scx/learning/training.h"

namespace {

using scx::test::outOfRange;

template <class O>
void expectFieldListValidation(O o, const std::string& path) {
  o.validate(path);
  size_t numbers = 0;
  for (const auto& info : scx::core::describeOptions(o)) {
    if (info.value.empty()) continue;
    EXPECT_NO_THROW(scx::core::setOption(o, info.key, info.value, path)) << path << "." << info.key;
    if (info.type != "number" && info.type != "integer") continue;
    ++numbers;
    try {
      scx::core::setOption(o, info.key, outOfRange(info), path);
      ADD_FAILURE() << path << "." << info.key << "=" << outOfRange(info) << " was accepted";
    } catch (const scx::Error& e) {
      EXPECT_EQ(std::string(e.what()).rfind(path + "." + info.key + ":", 0), 0u) << e.what();
    }
  }
  EXPECT_GT(numbers, 0u) << path;
}

}  // namespace

TEST(LearningOptions, EveryNumberIsValidatedByItsKey) {
  scx::learning::TrainOptions train;
  train.data = "shards/train";
  train.val = "shards/val";
  train.out = "model.pt";
  expectFieldListValidation(train, "train");
  expectFieldListValidation(scx::learning::DatasetOptions{}, "dataset");
  expectFieldListValidation(scx::learning::GeometricOptions{}, "geometric");
}

TEST(LearningOptions, RulesBetweenFieldsAreNamed) {
  scx::learning::TrainOptions train;
  EXPECT_THROW(train.validate("train"), scx::Error);  // data, val and out are required
  scx::learning::DatasetOptions dataset;
  dataset.split = "val";
  dataset.worlds = 101;  // val has 100 seeds
  try {
    dataset.validate("dataset");
    ADD_FAILURE() << "101 val worlds accepted";
  } catch (const scx::Error& e) {
    EXPECT_EQ(std::string(e.what()), "dataset.worlds: must be in 1..100 for split 'val'");
  }
  scx::learning::NetworkConfig network;
  network.trunk_channels = 15;
  EXPECT_THROW(network.validate("network"), scx::Error);
}
