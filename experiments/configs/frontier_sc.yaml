# Frontier + SC map: the FUEL-class frontier planner of frontier_tsdf.yaml on SC-Explorer's map
# stack (the hierarchical map with tau_c = 0.1 and occupancy fusion of the shipped network's
# completions), optimistic collision checking, so that paths may cross space the completion predicts
# free; where a leg enters space the sensor has not measured the camera faces the way it flies
# (turning only near the leg's ends), so that space is in view when it is entered. Frontiers stay those of the measured layer (planner.frontier.definition:
# measured; `predicted` would also drop the frontiers whose unknown side the completion filled in).
# Rays stop at measured and predicted surfaces.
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
  kind: frontier
  frontier: {definition: measured, ordering: rate}
  gain: {ray_casting: {mode: blocking}}
  collision: {mode: optimistic}
  trajectory: {backend: ceres}
  execution: {replan: ahead, replan_period: 1.5}
mission: {budget_s: 900, render_rate: 5, predict_rate: 1, eval_period: 30}
