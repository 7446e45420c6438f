# Fixes the planner's default budget (the planner and missions issues): the lowest number of
# sampling attempts per simulated second at which doubling it changes T_C80 on the default worlds by
# under 5 %. T_C80 is reached within 5 minutes on them, so the runs stop at 300 s and evaluate every
# 10 s for resolution.
#   build/bin/scx sweep --config experiments/sweeps/planner_budget.yaml --jobs 1 --out out/planner_budget
name: planner_budget
scenarios: [../configs/sc_explorer.yaml]
variants:
  r12: ["planner.tree.sampling_attempts_per_second=12"]
  r25: ["planner.tree.sampling_attempts_per_second=25"]
  r50: ["planner.tree.sampling_attempts_per_second=50"]
  r100: ["planner.tree.sampling_attempts_per_second=100"]
  r200: ["planner.tree.sampling_attempts_per_second=200"]
  r400: ["planner.tree.sampling_attempts_per_second=400"]
  r800: ["planner.tree.sampling_attempts_per_second=800"]
worlds:
  w0: ["world.seed=0"]
  w1: ["world.seed=1"]
  w2: ["world.seed=2"]
seed_count: 5
common: ["mission.budget_s=300", "mission.eval_period=10"]
report:
  title: The planner's sampling budget (scx's doubling rule)
  labels: {sc_explorer/r12: 12 attempts/s, sc_explorer/r25: 25 attempts/s, sc_explorer/r50: 50 attempts/s,
           sc_explorer/r100: 100 attempts/s, sc_explorer/r200: 200 attempts/s, sc_explorer/r400: 400 attempts/s,
           sc_explorer/r800: 800 attempts/s}
  tables:
    - {kind: planning}
  figures:
    - {kind: curves, name: budget, metrics: [C]}
