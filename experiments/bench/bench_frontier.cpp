// BM_FrontierReplan/<cached>: one replanning step of the frontier planner (FrontierStrategy::next) on
// a recorded paper-scale map: the map of experiments/configs/frontier_tsdf.yaml on the paper-scale
// world of seed 10 (a tuning world) after 120 s of its mission, the robot where it then is.
//   cached:0  the step of a planner that has just taken in the whole map (every cluster's viewpoints
//             evaluated, no path or pair cost cached: the most a step searches)
//   cached:1  the same step again with nothing changed since (the pair costs cached: the least)
// A mission's steps lie between: each map update drops the pair costs whose searches it touched.
// Counters: clusters, and the A* expansions of the step. Run from the repository root:
//   build/bin/scx_bench --benchmark_filter=BM_FrontierReplan
#include <benchmark/benchmark.h>

#include <memory>

#include "../../planners/src/frontier_strategy.h"
#include "scx/core/config.h"
#include "scx/experiments/mission.h"
#include "scx/planners/ompl_space.h"

namespace {

// The recorded map and the robot's state at its end.
struct Recorded {
  std::unique_ptr<scx::experiments::Mission> mission;
  std::unique_ptr<scx::planners::PlanningMap> map;
  scx::experiments::Scenario scenario;
  scx::dynamics::TrajectoryPoint robot;
};

const Recorded& recorded() {
  static const Recorded r = [] {
    Recorded out;
    YAML::Node yaml = scx::core::loadYamlFile("experiments/configs/frontier_tsdf.yaml");
    for (const char* set : {"world.generator.preset=paper_scale", "world.seed=10", "mission.budget_s=120",
                            "mission.record_planner=false"})
      scx::core::applyOverride(yaml, set);
    out.scenario = scx::experiments::Scenario::fromYaml(yaml);
    out.mission = std::make_unique<scx::experiments::Mission>(out.scenario);
    const scx::experiments::MissionResult result = out.mission->run();
    const scx::dynamics::MavState& last = result.flown.back();
    out.robot = scx::dynamics::TrajectoryPoint::atRest(result.sim_time_s, last.position, last.yaw);
    const scx::planners::MapView view = out.mission->plannerView();
    out.map = std::make_unique<scx::planners::PlanningMap>(out.scenario.planner.bounds, view.map->voxelSize());
    out.map->updateFromMap(*view.map, view.esdf, out.robot.position);
    return out;
  }();
  return r;
}

// A frontier planner on the recorded map, the whole map taken in and every viewpoint evaluated.
struct Planner {
  explicit Planner(const Recorded& r)
      : options(r.scenario.planner),
        checker(*r.map, options.collision),
        gain(*r.map, options.gain),
        rng(r.scenario.seed) {
    checker.setRobotPosition(r.robot.position);
    si = scx::planners::makeSpaceInformation(options.bounds, rng, checker);
    frontier = std::make_unique<scx::planners::FrontierStrategy>(scx::planners::StrategyContext{
        options, options.kindOptions(), *r.map, checker, gain, rng, si, "planner.frontier"});
    frontier->mapChanged(r.robot.position, INFINITY);
    frontier->spend(1 << 30);
  }
  scx::planners::ExplorationPlannerOptions options;
  scx::planners::CollisionChecker checker;
  scx::planners::GainEvaluator gain;
  scx::core::Rng rng;
  ompl::base::SpaceInformationPtr si;
  std::unique_ptr<scx::planners::FrontierStrategy> frontier;
};

void BM_FrontierReplan(benchmark::State& state) {
  const bool cached = state.range(0) != 0;
  const Recorded* r = nullptr;
  try {
    r = &recorded();
  } catch (const std::exception& e) {
    state.SkipWithError((std::string(e.what()) + " (run from the repository root)").c_str());
    return;
  }
  std::unique_ptr<Planner> p;
  size_t expansions = 0, clusters = 0;
  for (auto _ : state) {
    state.PauseTiming();
    if (!cached || !p) {
      p = std::make_unique<Planner>(*r);
      if (cached) p->frontier->next(r->robot);
    }
    const size_t before = p->frontier->pathExpansions();
    state.ResumeTiming();
    benchmark::DoNotOptimize(p->frontier->next(r->robot));
    expansions += p->frontier->pathExpansions() - before;
    clusters = p->frontier->clusters().size();
  }
  state.counters["clusters"] = static_cast<double>(clusters);
  state.counters["expansions"] = static_cast<double>(expansions) / static_cast<double>(state.iterations());
}

}  // namespace

BENCHMARK(BM_FrontierReplan)->ArgName("cached")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
