# Tuning the FUEL-class frontier planner (frontier_tsdf.yaml) on paper-scale flats that no reported
# comparison uses (world seeds 10-14; fast_exploration.yaml reports on seeds 0-2), one mission each,
# the paper's 900-s budget, evaluated every 5 s. Each variant changes one option against the
# shipped config (base); tour8 the tour's two sizes together.
#   build/bin/scx sweep --config experiments/sweeps/fast_exploration_tuning.yaml --jobs 2 --out out/fast_exploration_tuning
name: fast_exploration_tuning
scenarios: [../configs/frontier_tsdf.yaml]
variants:
  base: []
  mincluster50: ["planner.frontier.min_cluster_size=50"]
  noperiod: ["planner.execution.replan_period=0"]
  greedy: ["planner.frontier.ordering=greedy"]
  tour: ["planner.frontier.ordering=tour"]
  looks2: ["planner.frontier.max_looks=2"]
  tour8: ["planner.frontier.tour_size=8", "planner.frontier.max_targets=8"]
  period3: ["planner.execution.replan_period=3"]
worlds:
  t10: ["world.generator.preset=paper_scale", "world.seed=10"]
  t11: ["world.generator.preset=paper_scale", "world.seed=11"]
  t12: ["world.generator.preset=paper_scale", "world.seed=12"]
  t13: ["world.generator.preset=paper_scale", "world.seed=13"]
  t14: ["world.generator.preset=paper_scale", "world.seed=14"]
seed_count: 1
common: ["mission.budget_s=900", "mission.eval_period=5"]
report:
  title: Tuning the FUEL-class frontier planner on paper-scale flats no comparison uses
  labels: {frontier_tsdf/base: shipped, frontier_tsdf/mincluster50: min_cluster_size 50,
           frontier_tsdf/noperiod: no periodic replan, frontier_tsdf/greedy: greedy ordering, frontier_tsdf/tour: FUEL's tour ordering,
           frontier_tsdf/looks2: max_looks 2, frontier_tsdf/tour8: tour_size and max_targets 8,
           frontier_tsdf/period3: replan_period 3 s}
  tables:
    - {kind: planning, baseline: frontier_tsdf/base}
    - {kind: flight}
  figures:
    - {kind: curves, name: tuning, metrics: [C, M]}
