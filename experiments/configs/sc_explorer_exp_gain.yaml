# SC-Explorer's map and flight with Active3D's volumetric gain (eq:gain_exploration) in place of
# the SC-aware one: not the paper's system (that is sc_explorer.yaml), but the configuration of the
# conditions study (factor a: experiments/results/conditions/) that reached C = 80 %
# sooner than Active3D + TSDF in most pairs and M = 80 % as soon. Everything but the gain is
# sc_explorer.yaml's: the hierarchical map with tau_c = 0.1, occupancy fusion of the shipped
# network's completions, optimistic collision checking, non-blocking ray casting.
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
  gain: {kind: exp, ray_casting: {mode: non_blocking}}
  collision: {mode: optimistic}
  trajectory: {backend: ramp}
mission: {budget_s: 900, render_rate: 5, predict_rate: 1, eval_period: 30}
