// Fusion strategies against hand-computed log-odds sequences (eq:fusion_logodds,
// eq:fusion_incremental, eq:fusion_occupancy), and the block-wise fusion of whole predictions.
#include <cmath>

#include <gtest/gtest.h>

#include "scx/core/error.h"
#include "scx/maps/fusion_strategy.h"
#include "scx/maps/hierarchical_map.h"

using scx::core::ScPrediction;
using scx::core::VoxelIndex;
using scx::maps::FusionOptions;
using scx::maps::FusionStrategy;
using scx::maps::ScLayer;
using scx::maps::ScVoxel;

namespace {

constexpr int kEmpty = 0, kFloor = 2, kSofa = 7, kFurniture = 10;
constexpr float kMax = 3.4760987f;   // logit(0.97)
constexpr float kMin = -1.9924302f;  // logit(0.12)
constexpr float kTol = 1e-5f;

FusionStrategy strategy(const std::string& kind) {
  FusionOptions o;
  o.kind = kind;
  return FusionStrategy(o);
}

// Updates an unobserved voxel with (label, occupancy) pairs and returns the log-odds after each.
std::vector<float> sequence(const FusionStrategy& s, ScVoxel& v, const std::vector<std::pair<int, float>>& inputs) {
  std::vector<float> out;
  for (const auto& [label, occupancy] : inputs) {
    s.update(v, label, occupancy, false);
    out.push_back(v.log_odds);
  }
  return out;
}

void expectSequence(const std::vector<float>& actual, const std::vector<float>& expected) {
  ASSERT_EQ(actual.size(), expected.size());
  for (size_t i = 0; i < actual.size(); ++i) EXPECT_NEAR(actual[i], expected[i], kTol) << "step " << i;
}

// A prediction box, every voxel valid, probabilities to be set by setVoxel.
ScPrediction boxPrediction(const VoxelIndex& origin, const Eigen::Vector3i& dims) {
  ScPrediction p;
  p.origin = origin;
  p.dims = dims;
  p.probs.assign(p.voxelCount() * scx::core::kNumClasses, 0.0f);
  p.valid.assign(p.voxelCount(), 1);
  return p;
}
// Class `label` at `probability`, the rest on empty.
void setVoxel(ScPrediction& p, size_t i, int label, float probability) {
  float* c = p.classProbs(i);
  std::fill(c, c + scx::core::kNumClasses, 0.0f);
  c[label] = probability;
  if (label != kEmpty) c[kEmpty] = 1.0f - probability;
}

}  // namespace

TEST(FusionStrategy, NamesAndKinds) {
  EXPECT_EQ(scx::maps::fusionKinds(),
            (std::vector<std::string>{"occupancy", "probabilistic", "counting", "scfusion", "none"}));
  for (const auto& name : scx::maps::fusionKinds()) EXPECT_EQ(strategy(name).name(), name);
  EXPECT_NEAR(strategy("occupancy").maxLogOdds(), kMax, kTol);
  EXPECT_NEAR(strategy("occupancy").minLogOdds(), kMin, kTol);
}

TEST(FusionStrategy, OccupancyAddsClassConfidenceAndConstantFree) {
  const auto s = strategy("occupancy");
  ScVoxel v;
  // furniture: log(1.3 / 0.7); free: log(0.49 / 0.51); floor: log(1.41 / 0.59); sofa: log(1.56 / 0.44).
  // The input probability is ignored: occupied detections only ever add.
  expectSequence(sequence(s, v, {{kFurniture, 0.9f}, {kEmpty, 0.0f}, {kFloor, 0.1f}, {kSofa, 0.6f}, {kSofa, 0.6f}}),
                 {0.6190392f, 0.5790339f, 1.4502563f, 2.7159227f, kMax});
  // Free predictions walk down by 0.04 each until the lower clamp.
  ScVoxel w;
  for (int i = 0; i < 49; ++i) s.update(w, kEmpty, 0.0f, false);
  EXPECT_NEAR(w.log_odds, 49 * -0.0400053f, 1e-4f);
  s.update(w, kEmpty, 0.0f, false);
  EXPECT_NEAR(w.log_odds, kMin, kTol);
  EXPECT_EQ(w.predictions, 50);
  EXPECT_EQ(w.occupied, 0);
}

TEST(FusionStrategy, OccupancyUsesConfiguredClassConfidences) {
  FusionOptions o;
  o.read(scx::core::ConfigNode(YAML::Load("class_confidence: {wall: 0.5}\nfree_probability: 0.4"), "fusion"));
  const FusionStrategy s(o);
  ScVoxel v;
  expectSequence(sequence(s, v, {{3, 0.9f}, {kEmpty, 0.1f}}), {1.0986123f /* log 3 */, 0.6931472f /* + log(2/3) */});
}

TEST(FusionStrategy, ProbabilisticIsTheBayesianProduct) {
  const auto s = strategy("probabilistic");
  ScVoxel v;
  // eq:fusion_bayes: 0.8 * 0.3 * 0.9 / (0.8 * 0.3 * 0.9 + 0.2 * 0.7 * 0.1) = 0.216 / 0.23.
  expectSequence(sequence(s, v, {{kFurniture, 0.8f}, {kEmpty, 0.3f}, {kSofa, 0.9f}, {kSofa, 0.99f}}),
                 {1.3862944f, 0.5389965f, 2.7362211f, kMax});
  // Certain inputs (the oracle's) stay finite and land on the bounds.
  expectSequence(sequence(s, v, {{kEmpty, 0.0f}, {kFurniture, 1.0f}}), {kMin, kMax});
}

TEST(FusionStrategy, MeasurementLogOddsAreAccurate) {
  // `none` leaves logit(p) itself, for every p inside the clamp (0.12, 0.97).
  const auto s = strategy("none");
  for (double p = 0.1201; p < 0.97; p += 0.0007) {
    ScVoxel v;
    s.update(v, kEmpty, static_cast<float>(p), false);
    const double expected = std::log(static_cast<float>(p) / (1.0 - static_cast<float>(p)));
    EXPECT_NEAR(v.log_odds, expected, 4e-7 * std::max(1.0, std::abs(expected))) << p;
  }
}

TEST(FusionStrategy, CountingIsTheOccupiedFraction) {
  const auto s = strategy("counting");
  ScVoxel v;
  // 1/1 (clamped), 1/2, 2/3, 3/4, 3/5: logit = log(occupied / free)
  expectSequence(sequence(s, v, {{kFurniture, 0.2f}, {kEmpty, 0.9f}, {kFloor, 0.6f}, {kSofa, 0.7f}, {kEmpty, 0.0f}}),
                 {kMax, 0.0f, 0.6931472f, 1.0986123f, 0.4054651f});
  EXPECT_EQ(v.predictions, 5);
  EXPECT_EQ(v.occupied, 3);
  ScVoxel w;
  expectSequence(sequence(s, w, {{kEmpty, 0.9f}}), {kMin});
}

TEST(FusionStrategy, ScFusionAddsOnceForUnobservedOccupied) {
  const auto s = strategy("scfusion");
  ScVoxel v;
  // Free predictions are discarded (the voxel stays unpredicted); logit(0.51) once, then marked.
  expectSequence(sequence(s, v, {{kEmpty, 0.0f}}), {0.0f});
  EXPECT_FALSE(v.predicted());
  expectSequence(sequence(s, v, {{kFurniture, 0.9f}, {kSofa, 1.0f}, {kEmpty, 0.0f}}),
                 {0.0400053f, 0.0400053f, 0.0400053f});
  EXPECT_EQ(v.predictions, 1);
  ScVoxel observed;
  s.update(observed, kFurniture, 0.9f, true);
  EXPECT_FALSE(observed.predicted());
  EXPECT_EQ(observed.log_odds, 0.0f);
}

TEST(FusionStrategy, NoneOverwrites) {
  const auto s = strategy("none");
  ScVoxel v;
  expectSequence(sequence(s, v, {{kFurniture, 0.8f}, {kEmpty, 0.3f}, {kSofa, 1.0f}, {kEmpty, 0.0f}}),
                 {1.3862944f, -0.8472979f, kMax, kMin});
  EXPECT_EQ(v.predictions, 4);
}

TEST(FusionStrategy, OccupancyKeepsAFurnitureDetectionThroughFifteenFreePredictions) {
  // One furniture detection (occupancy 0.7), then 15 confident free predictions (occupancy 0.1).
  std::vector<std::pair<int, float>> inputs = {{kFurniture, 0.7f}};
  for (int i = 0; i < 15; ++i) inputs.push_back({kEmpty, 0.1f});
  for (const std::string kind : {"occupancy", "probabilistic", "none"}) {
    ScLayer layer(0.08);
    ScVoxel& v = layer.allocateVoxel({0, 0, 0});
    sequence(strategy(kind), v, inputs);
    const scx::maps::HierarchicalMap map(scx::maps::MapVariant::ScLayerOnly, 0.0, nullptr, &layer);
    const auto state = map.query({0, 0, 0}).state;
    if (kind == "occupancy") {
      EXPECT_NEAR(v.log_odds, 0.0189592f, kTol);  // log(1.3/0.7) + 15 log(0.49/0.51)
      EXPECT_EQ(state, scx::core::VoxelState::Occupied) << kind;
    } else {
      EXPECT_EQ(state, scx::core::VoxelState::Free) << kind;
    }
  }
}

TEST(FusionStrategy, FusesValidVoxelsBlockByBlock) {
  // 4 x 3 x 2 voxels from (-2, 14, 15): spans blocks x -1..0, y 0..1, z 0..1.
  ScPrediction p = boxPrediction({-2, 14, 15}, {4, 3, 2});
  for (size_t i = 0; i < p.voxelCount(); ++i) setVoxel(p, i, i % 3 == 0 ? kFurniture : kEmpty, 0.8f);
  // Nothing valid in block (-1, 0, 0): x -2..-1, y 14..15, z 15.
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 2; ++x) p.valid[p.linear(x, y, 0)] = 0;
  for (const auto& kind : scx::maps::fusionKinds()) {
    const auto s = strategy(kind);
    ScLayer layer(0.08);
    s.fuse(p, layer);
    s.fuse(p, layer);
    EXPECT_EQ(layer.blockCount(), 7u) << kind;
    EXPECT_EQ(layer.block({-1, 0, 0}), nullptr) << kind;
    for (size_t i = 0; i < p.voxelCount(); ++i) {
      ScVoxel expected;
      if (p.valid[i]) {
        s.update(expected, p.argmax(i), p.occupancy(i), false);
        s.update(expected, p.argmax(i), p.occupancy(i), false);
      }
      const ScVoxel* v = layer.voxel(p.voxelAt(i));
      const ScVoxel actual = v ? *v : ScVoxel{};
      EXPECT_EQ(actual.log_odds, expected.log_odds) << kind << " voxel " << i;
      EXPECT_EQ(actual.predictions, expected.predictions) << kind << " voxel " << i;
    }
  }
}

TEST(FusionStrategy, WritesAtClampBounds) {
  ScPrediction p = boxPrediction({0, 0, 0}, {2, 1, 1});
  setVoxel(p, 0, kSofa, 1.0f);
  setVoxel(p, 1, kEmpty, 1.0f);
  ScLayer layer(0.08);
  const auto s = strategy("occupancy");
  s.writeAtClampBounds(p, layer);
  EXPECT_EQ(layer.voxel({0, 0, 0})->log_odds, s.maxLogOdds());
  EXPECT_EQ(layer.voxel({1, 0, 0})->log_odds, s.minLogOdds());
  EXPECT_TRUE(layer.voxel({1, 0, 0})->predicted());
}

TEST(FusionStrategy, OptionsAreValidatedByName) {
  FusionOptions o;
  EXPECT_THROW(o.read(scx::core::ConfigNode(YAML::Load("kind: occupncy"), "fusion")), scx::Error);
  EXPECT_THROW(o.read(scx::core::ConfigNode(YAML::Load("class_confidence: {sofaa: 0.5}"), "fusion")), scx::Error);
  o = FusionOptions();
  o.class_confidence[7] = 1.0;
  try {
    o.validate("fusion");
    FAIL();
  } catch (const scx::Error& e) {
    EXPECT_EQ(std::string(e.what()), "fusion.class_confidence.sofa: must be in [0, 1), got 1");
  }
  o = FusionOptions();
  o.clamp = {0.6, 0.97};
  EXPECT_THROW(FusionStrategy{o}, scx::Error);
}
