// The learning-rate schedule of `scx train`: constant by default; cosine from --lr at the first step
// to --lr-final x --lr after the last, halfway at the middle; an unknown schedule is a named error.
#include <gtest/gtest.h>

#include "scx/core/error.h"
#include "scx/learning/training.h"

namespace {

scx::learning::TrainOptions options(const std::string& schedule) {
  scx::learning::TrainOptions o;
  o.data = o.val = o.out = "unused";
  o.epochs = 4;
  o.trainer.learning_rate = 2e-3;
  o.lr_schedule = schedule;
  o.lr_final_fraction = 0.05;
  return o;
}

TEST(LrSchedule, ConstantKeepsTheRate) {
  const auto o = options("constant");
  EXPECT_DOUBLE_EQ(o.learningRate(0, 0, 10), 2e-3);
  EXPECT_DOUBLE_EQ(o.learningRate(3, 9, 10), 2e-3);
}

TEST(LrSchedule, CosineDecaysToTheFinalFraction) {
  const auto o = options("cosine");
  EXPECT_DOUBLE_EQ(o.learningRate(0, 0, 10), 2e-3);
  EXPECT_NEAR(o.learningRate(2, 0, 10), 2e-3 * (1.0 + 0.05) / 2.0, 1e-12);
  EXPECT_NEAR(o.learningRate(3, 9, 10), 2e-3 * 0.05, 2e-3 * 0.01);
  EXPECT_GT(o.learningRate(1, 5, 10), o.learningRate(1, 6, 10));
}

TEST(LrSchedule, UnknownScheduleIsANamedError) {
  try {
    options("step").validate("train");
    FAIL() << "no error";
  } catch (const scx::Error& e) {
    EXPECT_NE(std::string(e.what()).find("train.lr_schedule"), std::string::npos) << e.what();
  }
}

}  // namespace
