// The contract every registered gain must pass, written once and run over the registry: a new gain
// (one line in planners/src/registry.cpp: its value of a voxel by state and source, and an optional
// weight by the fused probability) is covered without editing this file.
//   - a voxel the sensor measured is worth nothing (every gain of Sec. IV-F counts what is not yet
//     measured), and no voxel is worth less than nothing
//   - a view over a measured map gains nothing; a view over predicted, unmeasured space gains
//   - the gain is a pure function of the map and the position (the same view twice: the same gain)
#include <gtest/gtest.h>

#include "benchmark_map.h"
#include "scx/planners/gain.h"
#include "scx/planners/planning_map.h"

using scx::core::Source;
using scx::core::VoxelState;
using scx::planners::GainEvaluator;
using scx::planners::PlanningMap;

namespace {

PlanningMap uniformMap(VoxelState state, Source source, float probability) {
  scx::planners::PlanningBounds b;
  b.min = {0.0, 0.0, 0.0};
  b.max = {6.0, 6.0, 2.4};
  PlanningMap map(b, 0.08);
  for (size_t i = 0; i < map.size(); ++i) map.set(map.voxelAt(i), state, source, probability);
  return map;
}

class GainContract : public testing::TestWithParam<std::string> {
 protected:
  GainEvaluator evaluator(const PlanningMap& map) const {
    return GainEvaluator(map, scx::test::fittedGain(GetParam(), "non_blocking"));
  }
};

}  // namespace

TEST_P(GainContract, MeasuredVoxelsAreWorthNothingAndNoVoxelLessThanNothing) {
  const auto& entry = scx::planners::gainEntry(GetParam(), "gain");
  for (int c = 0; c < scx::planners::kVoxelCodes; ++c) {
    const auto code = static_cast<scx::planners::VoxelCode>(c);
    EXPECT_GE(entry.value(code), 0.0f) << GetParam() << " code " << c;
    if (scx::planners::codeSource(code) == Source::Measured) {
      EXPECT_EQ(entry.value(code), 0.0f) << GetParam();
    }
  }
  if (!entry.weight) return;
  for (const float p : {0.0f, 0.2f, 0.5f, 0.9f, 1.0f}) EXPECT_GE(entry.weight(p), 0.0) << GetParam() << " p " << p;
}

TEST_P(GainContract, AMeasuredMapGainsNothingAndPredictedSpaceGains) {
  const Eigen::Vector3d position(3.0, 3.0, 1.2);
  const PlanningMap measured = uniformMap(VoxelState::Free, Source::Measured, 0.5f);
  EXPECT_EQ(evaluator(measured).evaluate(position, 0.0).gain, 0.0) << GetParam();
  const PlanningMap predicted = uniformMap(VoxelState::Occupied, Source::Predicted, 0.9f);
  GainEvaluator gain = evaluator(predicted);
  const double g = gain.evaluate(position, 0.0).gain;
  EXPECT_GT(g, 0.0) << GetParam();
  EXPECT_EQ(gain.evaluate(position, 0.0).gain, g) << GetParam() << ": the same view gained differently";
}

INSTANTIATE_TEST_SUITE_P(Registry, GainContract, testing::ValuesIn(scx::planners::gainKinds()),
                         [](const testing::TestParamInfo<std::string>& info) { return info.param; });
