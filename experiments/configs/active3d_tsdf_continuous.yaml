# Active3D + TSDF (active3d_tsdf.yaml) flying continuously: each motion is the first 5
# segments of the tree's best branch, less the waypoints a free straight line passes by
# (planner.execution.shortcut), refined into one trajectory by the `ceres` back-end, and the next
# motion is planned while the current one still has planner.execution.horizon seconds to fly, from
# the state the robot will then have. The tree prices each segment as flown without stopping
# (planner.tree.segment_cost: continuous), so that branches which go on cost less than branches
# which turn back. Everything else is active3d_tsdf.yaml's; the horizon is its default
# (experiments/results/replan_horizon/), the segments, shortcut and costs come from
# experiments/results/trajectory_backends/.
seed: 0
world:
  seed: 0
camera: {width: 160, height: 120, hfov_deg: 90, max_range: 5}
map:
  measured: {kind: tsdf, voxel_size: 0.08}
  view: {kind: measured}
predictor:
  kind: oracle        # unused: predict_rate is 0
mission: {budget_s: 900, render_rate: 5, predict_rate: 0, eval_period: 30}
planner:
  kind: nbv
  tree: {path_segments: 5, segment_cost: continuous}
  gain: {kind: exp, ray_casting: {mode: blocking}}
  collision: {mode: conservative}
  trajectory: {backend: ceres}
  execution: {replan: ahead, shortcut: true}
