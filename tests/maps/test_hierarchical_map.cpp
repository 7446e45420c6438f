// The hierarchical map: measurements are never overruled, eq:confidence's cut-offs, never-predicted
// voxels, and the Table III variants.
#include <unordered_map>

#include <gtest/gtest.h>

#include "scx/core/error.h"
#include "scx/core/rng.h"
#include "scx/maps/fusion_strategy.h"
#include "scx/maps/hierarchical_map.h"
#include "scx/maps/measured_layer_registry.h"

using scx::core::Source;
using scx::core::VoxelIndex;
using scx::core::VoxelState;
using scx::maps::HierarchicalMap;
using scx::maps::MapVariant;
using scx::maps::ScLayer;

namespace {

// A measured layer by hand: the voxels it lists, with occupancy log-odds as an OctoMap keeps them.
class HandMeasuredLayer : public scx::maps::MeasuredLayer, public scx::maps::MeasuredOccupancy {
 public:
  void set(const VoxelIndex& v, float log_odds) { voxels_[v] = log_odds; }

  std::string kind() const override { return "hand"; }
  double voxelSize() const override { return 0.08; }
  void integrate(const scx::core::DepthFrame&) override {}
  VoxelState state(const VoxelIndex& v) const override {
    const auto it = voxels_.find(v);
    if (it == voxels_.end()) return VoxelState::Unknown;
    return it->second >= 0.0f ? VoxelState::Occupied : VoxelState::Free;
  }
  bool probability(const VoxelIndex& v, double& p) const override {
    const auto it = voxels_.find(v);
    if (it == voxels_.end()) return false;
    p = scx::maps::probabilityOf(it->second);
    return true;
  }
  void save(const std::string&) const override {}

 private:
  std::unordered_map<VoxelIndex, float, scx::core::IndexHash> voxels_;
};

// Sets an SC voxel as if predictions had left log-odds l there.
void setPredicted(ScLayer& layer, const VoxelIndex& v, float l) {
  auto& voxel = layer.allocateVoxel(v);
  voxel.log_odds = l;
  voxel.predictions = 1;
}

scx::maps::FusionStrategy strategy(const std::string& kind) {
  scx::maps::FusionOptions o;
  o.kind = kind;
  return scx::maps::FusionStrategy(o);
}

// A 6 x 5 x 4 prediction from `origin` with random classes (half of them empty) and probabilities.
scx::core::ScPrediction randomPrediction(scx::core::Rng& rng, const VoxelIndex& origin) {
  scx::core::ScPrediction p;
  p.origin = origin;
  p.dims = {6, 5, 4};
  p.probs.assign(p.voxelCount() * scx::core::kNumClasses, 0.0f);
  p.valid.assign(p.voxelCount(), 1);
  for (size_t i = 0; i < p.voxelCount(); ++i) {
    const int label = rng.bernoulli(0.5) ? 0 : rng.uniformInt(1, scx::core::kNumClasses - 1);
    const float q = static_cast<float>(rng.uniform(0.5, 1.0));
    p.classProbs(i)[label] = q;
    if (label != 0) p.classProbs(i)[0] = 1.0f - q;
  }
  return p;
}

}  // namespace

TEST(HierarchicalMap, VariantNames) {
  EXPECT_EQ(scx::maps::mapVariants(),
            (std::vector<std::string>{"measured", "sc_layer", "hierarchical", "confidence", "scfusion"}));
}

TEST(HierarchicalMap, ConfidenceCutoffsAtZero) {
  ScLayer sc(0.08);
  setPredicted(sc, {0, 0, 0}, 0.0f);
  setPredicted(sc, {1, 0, 0}, -1e-6f);
  const HierarchicalMap map(MapVariant::ScLayerOnly, 0.0, nullptr, &sc);
  // tau_c = 0 splits at p = 0.5: p >= 0.5 is occupied, anything below free.
  EXPECT_EQ(map.query({0, 0, 0}).state, VoxelState::Occupied);
  EXPECT_EQ(map.query({1, 0, 0}).state, VoxelState::Free);
  EXPECT_EQ(map.query({0, 0, 0}).source, Source::Predicted);
  EXPECT_FLOAT_EQ(map.query({0, 0, 0}).probability, 0.5f);
}

TEST(HierarchicalMap, ConfidenceCutoffsAtOneTenth) {
  ScLayer sc(0.08);
  const HierarchicalMap map(MapVariant::ScLayerOnly, 0.1, nullptr, &sc);
  // l_o = log(1.1 / 0.9) = 0.2006707, l_f = -l_o.
  EXPECT_NEAR(map.occupiedLogOdds(), 0.2006707f, 1e-6f);
  EXPECT_NEAR(map.freeLogOdds(), -0.2006707f, 1e-6f);
  const std::vector<std::pair<float, VoxelState>> cases = {{0.2006708f, VoxelState::Occupied},
                                                           {0.2f, VoxelState::Unknown},
                                                           {0.0f, VoxelState::Unknown},
                                                           {-0.2f, VoxelState::Unknown},
                                                           {-0.2006708f, VoxelState::Free}};
  for (size_t i = 0; i < cases.size(); ++i) setPredicted(sc, {int(i), 0, 0}, cases[i].first);
  for (size_t i = 0; i < cases.size(); ++i) {
    const auto answer = map.query({int(i), 0, 0});
    EXPECT_EQ(answer.state, cases[i].second) << "l = " << cases[i].first;
    EXPECT_EQ(answer.source, Source::Predicted);
  }
}

TEST(HierarchicalMap, ConfidenceCutoffsAtOne) {
  ScLayer sc(0.08);
  const auto fusion = strategy("occupancy");
  setPredicted(sc, {0, 0, 0}, fusion.maxLogOdds());
  setPredicted(sc, {1, 0, 0}, fusion.minLogOdds());
  const HierarchicalMap map(MapVariant::ScLayerOnly, 1.0, nullptr, &sc);
  // Only p = 1 (0) would be occupied (free): every clamped voxel is unknown.
  EXPECT_EQ(map.query({0, 0, 0}).state, VoxelState::Unknown);
  EXPECT_EQ(map.query({1, 0, 0}).state, VoxelState::Unknown);
  EXPECT_EQ(map.query({1, 0, 0}).source, Source::Predicted);
}

TEST(HierarchicalMap, NeverPredictedAnswersNoneAtEveryThreshold) {
  ScLayer sc(0.08);
  setPredicted(sc, {0, 0, 0}, 1.0f);  // allocates the block around {1, 0, 0} with l = 0
  HandMeasuredLayer measured;
  for (const double tau_c : {0.0, 0.1, 0.5, 1.0}) {
    for (const auto variant : {MapVariant::ScLayerOnly, MapVariant::Hierarchical}) {
      const HierarchicalMap map(variant, tau_c, &measured, &sc);
      for (const VoxelIndex& v : {VoxelIndex(1, 0, 0), VoxelIndex(100, 0, 0)}) {
        const auto answer = map.query(v);
        EXPECT_EQ(answer.state, VoxelState::Unknown) << tau_c;
        EXPECT_EQ(answer.source, Source::None) << tau_c;
        EXPECT_EQ(answer.probability, 0.5f);
      }
    }
  }
}

TEST(HierarchicalMap, PredictionsNeverChangeObservedVoxels) {
  HandMeasuredLayer measured;
  scx::core::Rng rng(7);
  std::vector<VoxelIndex> observed;
  for (int z = 0; z < 4; ++z)
    for (int y = 0; y < 5; ++y)
      for (int x = 0; x < 6; ++x)
        if ((x + y + z) % 2 == 0) {
          observed.emplace_back(x, y, z);
          measured.set(observed.back(), rng.bernoulli(0.3) ? 2.0f : -1.5f);
        }
  for (const auto& kind : scx::maps::fusionKinds()) {
    ScLayer sc(0.08);
    const auto fusion = strategy(kind);
    const HierarchicalMap hierarchical(MapVariant::Hierarchical, 0.0, &measured, &sc);
    const HierarchicalMap confidence(MapVariant::Confidence, 0.1, &measured, &sc);
    for (int t = 0; t < 20; ++t) {
      fusion.fuse(randomPrediction(rng, {rng.uniformInt(-2, 2), rng.uniformInt(-2, 2), 0}), sc, &measured);
      for (const auto& v : observed)
        for (const auto* map : {&hierarchical, &confidence}) {
          const auto answer = map->query(v);
          EXPECT_EQ(answer.state, measured.state(v)) << kind;
          EXPECT_EQ(answer.source, Source::Measured) << kind;
          EXPECT_EQ(answer.probability, measured.state(v) == VoxelState::Occupied ? 1.0f : 0.0f) << kind;
        }
    }
    // The SC layer itself still fuses there (the sc_layer variant reads it alone), except scfusion.
    size_t fused_observed = 0;
    for (const auto& v : observed) fused_observed += sc.voxel(v) && sc.voxel(v)->predicted();
    if (kind == "scfusion")
      EXPECT_EQ(fused_observed, 0u);
    else
      EXPECT_EQ(fused_observed, observed.size()) << kind;
  }
}

TEST(HierarchicalMap, MeasuredAndScLayerVariantsReadOneLayer) {
  HandMeasuredLayer measured;
  measured.set({0, 0, 0}, -1.0f);
  ScLayer sc(0.08);
  setPredicted(sc, {0, 0, 0}, 2.0f);
  setPredicted(sc, {1, 0, 0}, 2.0f);
  const HierarchicalMap only_measured(MapVariant::Measured, 0.0, &measured, &sc);
  const HierarchicalMap only_sc(MapVariant::ScLayerOnly, 0.0, &measured, &sc);
  EXPECT_EQ(only_measured.query({0, 0, 0}).state, VoxelState::Free);
  EXPECT_EQ(only_measured.query({1, 0, 0}).source, Source::None);
  EXPECT_EQ(only_sc.query({0, 0, 0}).state, VoxelState::Occupied);
  EXPECT_EQ(only_sc.query({0, 0, 0}).source, Source::Predicted);
}

TEST(HierarchicalMap, ScFusionMergesMeasuredAndPredictedLogOdds) {
  HandMeasuredLayer measured;
  ScLayer sc(0.08);
  const auto fusion = strategy("scfusion");
  // Predicted occupied while unobserved: l = logit(0.51).
  for (const VoxelIndex& v : {VoxelIndex(0, 0, 0), VoxelIndex(1, 0, 0), VoxelIndex(2, 0, 0)})
    fusion.update(sc.allocateVoxel(v), 10, 0.9f, false);
  // Then measured: at -0.02 the prediction's +0.04 keeps voxel 0 occupied; -0.05 turns voxel 1 free.
  measured.set({0, 0, 0}, -0.02f);
  measured.set({1, 0, 0}, -0.05f);
  measured.set({3, 0, 0}, 0.5f);
  const HierarchicalMap map(MapVariant::ScFusion, 0.0, &measured, &sc, &measured);
  EXPECT_EQ(map.query({0, 0, 0}).state, VoxelState::Occupied);
  EXPECT_EQ(map.query({0, 0, 0}).source, Source::Measured);
  EXPECT_NEAR(map.query({0, 0, 0}).probability, scx::maps::probabilityOf(0.0200053f), 1e-6f);
  EXPECT_EQ(map.query({1, 0, 0}).state, VoxelState::Free);
  EXPECT_EQ(map.query({2, 0, 0}).state, VoxelState::Occupied);
  EXPECT_EQ(map.query({2, 0, 0}).source, Source::Predicted);
  EXPECT_EQ(map.query({3, 0, 0}).state, VoxelState::Occupied);
  EXPECT_EQ(map.query({3, 0, 0}).source, Source::Measured);
  EXPECT_EQ(map.query({4, 0, 0}).source, Source::None);
}

TEST(HierarchicalMap, VariantsByNameAndTheirRequirements) {
  HandMeasuredLayer measured;
  ScLayer sc(0.08);
  scx::maps::MapOptions o;
  EXPECT_EQ(HierarchicalMap(o, &measured, &sc).name(), "confidence");
  EXPECT_DOUBLE_EQ(HierarchicalMap(o, &measured, &sc).tauC(), 0.1);
  o.read(scx::core::ConfigNode(YAML::Load("kind: hierarchical\ntau_c: 0.3"), "map"));
  EXPECT_EQ(HierarchicalMap(o, &measured, &sc).variant(), MapVariant::Hierarchical);
  EXPECT_DOUBLE_EQ(HierarchicalMap(o, &measured, &sc).tauC(), 0.0);  // Table III: hierarchical is tau_c = 0
  EXPECT_THROW(o.read(scx::core::ConfigNode(YAML::Load("kind: hierarchicl"), "map")), scx::Error);
  o = scx::maps::MapOptions();
  o.tau_c = 1.5;
  EXPECT_THROW(o.validate("map"), scx::Error);
  EXPECT_THROW(HierarchicalMap(MapVariant::ScFusion, 0.0, &measured, &sc), scx::Error);
  EXPECT_THROW(HierarchicalMap(MapVariant::Hierarchical, 0.0, nullptr, &sc), scx::Error);
  EXPECT_THROW(HierarchicalMap(MapVariant::ScLayerOnly, 0.0, nullptr, nullptr), scx::Error);
  ScLayer coarse(0.1);
  EXPECT_THROW(HierarchicalMap(MapVariant::Hierarchical, 0.0, &measured, &coarse), scx::Error);
}

TEST(HierarchicalMap, AViewNeedingOccupancyIsRefusedOnALayerWithoutIt) {
  scx::maps::MapOptions view;
  view.kind = "scfusion";
  scx::maps::MeasuredLayerOptions measured;
  measured.kind = "tsdf";
  try {
    scx::maps::checkViewOnLayer(view, measured, "map");
    ADD_FAILURE() << "scfusion on a TSDF was accepted";
  } catch (const scx::Error& e) {
    const std::string m = e.what();
    EXPECT_EQ(m.rfind("map.view.kind: 'scfusion'", 0), 0u) << m;
    EXPECT_NE(m.find("map.measured.kind 'tsdf'"), std::string::npos) << m;
    EXPECT_NE(m.find("octomap"), std::string::npos) << m;
  }
  measured.kind = "octomap";
  EXPECT_NO_THROW(scx::maps::checkViewOnLayer(view, measured, "map"));
  for (const std::string& kind : scx::maps::mapVariants()) {
    if (scx::maps::mapVariantNeedsOccupancy(kind)) continue;
    view.kind = kind;
    measured.kind = "tsdf";
    EXPECT_NO_THROW(scx::maps::checkViewOnLayer(view, measured, "map")) << kind;
  }
}
