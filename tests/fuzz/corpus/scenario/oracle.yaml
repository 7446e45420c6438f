# The Oracle (Sec. VI-G, Table VI's upper bound): plans with the full ground truth, gains count the
# observable voxels not yet measured, optimistic; its map is scored as if the network were perfect
# (the oracle predictor writes the ground truth into the SC layer).
seed: 0
world:
  seed: 0
camera: {width: 160, height: 120, hfov_deg: 90, max_range: 5}
map:
  measured: {kind: tsdf, voxel_size: 0.08}
  fusion: {kind: occupancy}
  view: {kind: hierarchical}
predictor:
  kind: oracle
planner:
  kind: oracle
  trajectory: {backend: ramp}
mission: {budget_s: 900, render_rate: 5, predict_rate: 1, eval_period: 30}
