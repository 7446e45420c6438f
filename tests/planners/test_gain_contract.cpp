// The contract every registered gain must pass, written once and run over the registry: a new gain
// (one line in planners/src/registry.cpp: its value of a voxel by state and source, and an optional
// weight by the fused probability) is covered without editing this file.
//   - a voxel the sensor measured is worth nothing (every gain of Sec. IV-F counts what is not yet
//     measured), and no voxel is worth less than nothing
//   - a view over a map of one voxel state gains exactly where the gain values that state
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

// A view over a map of one voxel state gains exactly where the gain values that state.
TEST_P(GainContract, AViewGainsWhereItsVoxelsAreWorthSomething) {
  const auto& entry = scx::planners::gainEntry(GetParam(), "gain");
  const Eigen::Vector3d position(3.0, 3.0, 1.2);
  const float probability = 0.9f;
  // The answers a map gives: occupied or free, measured or predicted, or unknown in both layers.
  const std::pair<VoxelState, Source> answers[] = {{VoxelState::Occupied, Source::Measured},
                                                   {VoxelState::Free, Source::Measured},
                                                   {VoxelState::Occupied, Source::Predicted},
                                                   {VoxelState::Free, Source::Predicted},
                                                   {VoxelState::Unknown, Source::None}};
  for (const auto& [state, source] : answers) {
    const PlanningMap map = uniformMap(state, source, probability);
    const double value =
        entry.value(scx::planners::voxelCode(state, source)) * (entry.weight ? entry.weight(probability) : 1.0);
    GainEvaluator gain = evaluator(map);
    const double g = gain.evaluate(position, 0.0).gain;
    EXPECT_EQ(g > 0.0, value > 0.0) << GetParam() << " state " << int(state) << " source " << int(source);
    EXPECT_EQ(gain.evaluate(position, 0.0).gain, g) << GetParam() << ": the same view gained differently";
  }
}

INSTANTIATE_TEST_SUITE_P(Registry, GainContract, testing::ValuesIn(scx::planners::gainKinds()),
                         [](const testing::TestParamInfo<std::string>& info) { return info.param; });
