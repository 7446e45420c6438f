# The Oracle (Sec. VI-G, Table VI's upper bound): the NBV tree on the ground truth as its map view
# (planner.kind: oracle); `sc` then counts the observable voxels not yet measured, rays stop at the
# true surfaces and collision checking is optimistic on the known free space (the kind refuses other
# settings of these three keys). Its map is scored as if the network were perfect (the oracle
# predictor writes the ground truth into the SC layer).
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
  gain: {kind: sc, ray_casting: {mode: blocking}}
  collision: {mode: optimistic}
  trajectory: {backend: ramp}
mission: {budget_s: 900, render_rate: 5, predict_rate: 1, eval_period: 30}
