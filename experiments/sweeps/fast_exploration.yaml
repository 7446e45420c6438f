# Fast exploration: the FUEL-class frontier planner (frontier_tsdf.yaml, frontier_sc.yaml: flying
# without stopping, replanning while it flies) against the NBV systems, rest-to-rest (the paper's
# execution) and continuous, at one commit: on generated flats of the paper's size (p0-p2,
# world.generator.preset: paper_scale, the paper's 900-s budget) and on the default 12 x 10 m
# worlds (w0-w2, 300 s), 5 seeds each, evaluated every 5 s (the stall count's grid). The frontier
# planner's parameters were tuned on paper-scale seeds 10-14 (fast_exploration_tuning.yaml), which
# no comparison here uses.
#   build/bin/scx sweep --config experiments/sweeps/fast_exploration.yaml --jobs 2 --out out/fast_exploration
#   build/bin/notebook_fast_exploration --in out/fast_exploration --out experiments/results/fast_exploration
name: fast_exploration
scenarios:
  - ../configs/frontier_tsdf.yaml
  - ../configs/frontier_sc.yaml
  - ../configs/active3d_tsdf.yaml
  - ../configs/active3d_tsdf_continuous.yaml
  - ../configs/sc_explorer.yaml
  - ../configs/sc_explorer_continuous.yaml
worlds:
  p0: ["world.generator.preset=paper_scale", "world.seed=0", "mission.budget_s=900"]
  p1: ["world.generator.preset=paper_scale", "world.seed=1", "mission.budget_s=900"]
  p2: ["world.generator.preset=paper_scale", "world.seed=2", "mission.budget_s=900"]
  w0: ["world.seed=0", "mission.budget_s=300"]
  w1: ["world.seed=1", "mission.budget_s=300"]
  w2: ["world.seed=2", "mission.budget_s=300"]
seed_count: 5
common: ["mission.eval_period=5"]
report:
  title: Fast exploration, the FUEL-class frontier planner against the NBV systems
  labels: {frontier_tsdf/base: Frontier + TSDF, frontier_sc/base: Frontier + SC map, active3d_tsdf/base: Active3D + TSDF,
           active3d_tsdf_continuous/base: Active3D + TSDF continuous, sc_explorer/base: SC-Explorer,
           sc_explorer_continuous/base: SC-Explorer continuous}
  tables:
    - {kind: planning, baseline: active3d_tsdf/base}
    - {kind: flight}
  figures:
    - {kind: curves, name: fast_exploration, metrics: [C, M]}
