# Fixes planner.execution.horizon and the segments per motion of the continuous configs:
# SC-Explorer with the `ceres` back-end planning ahead, on the default world, 3 seeds, 300-s
# missions evaluated every 10 s (the default world is explored within about 3 minutes).
#   build/bin/scx sweep --config experiments/sweeps/replan_horizon.yaml --jobs 2 --out out/replan_horizon
name: replan_horizon
scenarios: [../configs/sc_explorer_continuous.yaml]
variants:
  s1h1: ["planner.tree.path_segments=1", "planner.execution.horizon=1"]
  s1h2: ["planner.tree.path_segments=1", "planner.execution.horizon=2"]
  s3h1: ["planner.tree.path_segments=3", "planner.execution.horizon=1"]
  s3h2: ["planner.tree.path_segments=3", "planner.execution.horizon=2"]
  s3h3: ["planner.tree.path_segments=3", "planner.execution.horizon=3"]
seed_count: 3
common: ["mission.budget_s=300", "mission.eval_period=10"]
report:
  title: Segments per motion and replanning horizon of continuous flight
  labels: {sc_explorer_continuous/s1h1: 1 segment / 1 s, sc_explorer_continuous/s1h2: 1 segment / 2 s,
           sc_explorer_continuous/s3h1: 3 segments / 1 s, sc_explorer_continuous/s3h2: 3 segments / 2 s,
           sc_explorer_continuous/s3h3: 3 segments / 3 s}
  tables:
    - {kind: planning}
    - {kind: flight}
  figures:
    - {kind: curves, name: horizon, metrics: [C, M]}
