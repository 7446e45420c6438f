# SC-Explorer, the paper's full system (Table VI): the hierarchical map with tau_c = 0.1, occupancy
# fusion of the shipped network's completions, optimistic collision checking, non-blocking ray
# casting and the SC-aware gain eq:gain_sc.
seed: 0
world:
  seed: 0
camera: {width: 160, height: 120, hfov_deg: 90, max_range: 5}
map:
  measured: {kind: tsdf, voxel_size: 0.08}
  fusion: {kind: occupancy}
  view: {kind: confidence, tau_c: 0.1}
predictor:
  kind: network
planner:
  kind: nbv
  gain: {kind: sc, ray_casting: {mode: non_blocking}}
  collision: {mode: optimistic}
  trajectory: {backend: ramp}
mission: {budget_s: 900, render_rate: 5, predict_rate: 1, eval_period: 30}
