# The headline's conditions (factor c): where the prediction volume sits. With oracle
# completions first (the ground truth inside each volume), so that no network has to be retrained
# before the effect is known: scx's placement centred 2.4 m ahead of the camera (the shipped
# network's), 3.4 m ahead (the NYU convention's distance) and the release's, from the minimum corner
# of the frame's back-projected returns. The same worlds, seeds and budget as conditions.yaml,
# whose sc_explorer/oraclevolume runs are the 2.4-m placement and whose Active3D + TSDF runs are the
# baseline: read both with the conditions notebook.
#   build/bin/scx sweep --config experiments/sweeps/conditions_placement.yaml --jobs 2 --out out/conditions_placement
#   build/bin/notebook_conditions --in out/conditions --also out/conditions_placement --out REPORT_DIR
name: conditions_placement
scenarios: [../configs/sc_explorer.yaml]
variants:
  oracleahead34: ["predictor.kind=oracle", "predictor.volume.ahead=3.4"]
  oraclepointsmin: ["predictor.kind=oracle", "predictor.volume.placement=points_min"]
worlds:
  w0: ["world.seed=0"]
  w1: ["world.seed=1"]
  w2: ["world.seed=2"]
seed_count: 5
common: ["mission.budget_s=480", "mission.eval_period=10"]
report:
  title: Where the prediction volume sits (factor c), oracle completions
  tables:
    - {kind: planning}
  figures:
    - {kind: curves, name: placement, metrics: [C, M]}
