// The planner's hot paths on the benchmark map (the default world half explored, with SC
// predictions: tests/planners/benchmark_map.h), one thread, default options:
//   BM_GainEvaluation   one yaw-optimised gain (hybrid, blocking ray casting over the full circle,
//                       then the best 3-section window), at positions cycling through free space
//   BM_PlannerIteration NBV tree expansions: each iteration grows a fresh tree from the start to 60
//                       nodes; items/s = expansions per second (an expansion = one accepted node
//                       with its gain, best parent and rewiring; rejected attempts included in the time)
//   BM_PlanningMapRefresh/<changed> the snapshot refresh of the voxels within the default
//                       map_update_radius (7 m) of the start, from the hierarchical map and the ESDF:
//                       changed:1 a first refresh (every block answered), changed:0 a refresh with
//                       nothing changed since the last (every block skipped by its revisions)
#include <benchmark/benchmark.h>

#include <memory>

#include "../../planners/src/nbv_tree_search.h"
#include "../../tests/planners/benchmark_map.h"
#include "scx/planners/exploration_planner.h"
#include "scx/planners/ompl_space.h"

namespace {

const scx::test::BenchmarkMap& benchmarkMap() {
  static const scx::test::BenchmarkMap map = scx::test::makeBenchmarkMap();
  return map;
}

const scx::planners::PlanningMap& planningMap() {
  static const scx::planners::PlanningMap map = [] {
    const auto& b = benchmarkMap();
    scx::planners::PlanningMap m(b.bounds, b.measured->voxelSize());
    m.updateFromMap(*b.map, &b.measured->esdf(), b.world.start);
    return m;
  }();
  return map;
}

void BM_GainEvaluation(benchmark::State& state) {
  const auto& map = planningMap();
  scx::planners::GainEvaluator gain(map, scx::test::fittedGain());
  // Measured free voxels within 3 m of the start, in a fixed order.
  std::vector<Eigen::Vector3d> positions;
  scx::core::Rng rng(3);
  const Eigen::Vector3d start = benchmarkMap().world.start;
  while (positions.size() < 64) {
    const Eigen::Vector3d p = start + Eigen::Vector3d(rng.uniform(-3, 3), rng.uniform(-3, 3), rng.uniform(-0.5, 0.5));
    if (!map.containsPoint(p)) continue;
    const auto code = map.code(map.linear(map.index(p)));
    if (code == scx::planners::voxelCode(scx::core::VoxelState::Free, scx::core::Source::Measured))
      positions.push_back(p);
  }
  size_t i = 0;
  double total = 0.0;
  for (auto _ : state) {
    const scx::planners::ViewGain view = gain.evaluate(positions[i++ % positions.size()], 0.0);
    total += view.gain;
    benchmark::DoNotOptimize(view);
  }
  state.counters["mean_gain"] = total / static_cast<double>(state.iterations());
  state.counters["rays"] = static_cast<double>(gain.rayCaster().raysCast()) / static_cast<double>(state.iterations());
}

void BM_PlannerIteration(benchmark::State& state) {
  const auto& map = planningMap();
  const Eigen::Vector3d start = benchmarkMap().world.start;
  scx::planners::ExplorationPlannerOptions options;
  options.gain = scx::test::fittedGain();
  scx::planners::CollisionChecker checker(map, options.collision);
  checker.setRobotPosition(start);
  scx::planners::GainEvaluator gain(map, options.gain);
  scx::core::Rng rng(11);
  auto si = scx::planners::makeSpaceInformation(map.bounds(), rng, checker);
  scx::planners::NbvTreeSearch planner(si, checker, options.kindOptions<scx::planners::NbvTreeOptions>(), gain,
                                       options.limits, rng, "planner.tree");
  planner.setup();
  constexpr size_t kNodes = 60;
  size_t expansions = 0, attempts = 0;
  for (auto _ : state) {
    planner.reset({start, 0.0});
    const size_t before = planner.attempts();
    while (planner.tree().size() < kNodes + 1 && planner.attempts() - before < 20000) planner.expand();
    expansions += planner.tree().size() - 1;
    attempts += planner.attempts() - before;
  }
  state.SetItemsProcessed(static_cast<int64_t>(expansions));
  state.counters["expansions_per_s"] = benchmark::Counter(static_cast<double>(expansions), benchmark::Counter::kIsRate);
  state.counters["attempts_per_expansion"] = static_cast<double>(attempts) / static_cast<double>(expansions);
}

void BM_PlanningMapRefresh(benchmark::State& state) {
  const auto& b = benchmarkMap();
  const bool changed = state.range(0) != 0;
  const double radius = scx::planners::ExecutionOptions{}.map_update_radius;
  auto map = std::make_unique<scx::planners::PlanningMap>(b.bounds, b.measured->voxelSize());
  map->updateFromMap(*b.map, &b.measured->esdf(), b.world.start, radius);
  for (auto _ : state) {
    if (changed) {  // a fresh snapshot: no block refreshed before
      state.PauseTiming();
      map = std::make_unique<scx::planners::PlanningMap>(b.bounds, b.measured->voxelSize());
      state.ResumeTiming();
    }
    map->updateFromMap(*b.map, &b.measured->esdf(), b.world.start, radius);
  }
  state.counters["voxels"] = static_cast<double>(map->size());
}

}  // namespace

BENCHMARK(BM_GainEvaluation)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PlannerIteration)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PlanningMapRefresh)->ArgName("changed")->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond);
