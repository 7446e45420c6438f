# Active3D + SCFusion (Table VI's SC-aware baseline): one occupancy grid merging the OctoMap
# measurements with the occupied predictions of the shipped network (scfusion fusion), the
# volumetric exploration gain, conservative collision checking.
seed: 0
world:
  seed: 0
camera: {width: 160, height: 120, hfov_deg: 90, max_range: 5}
map:
  measured: {kind: octomap, voxel_size: 0.08}
  fusion: {kind: scfusion}
  view: {kind: scfusion}
predictor:
  kind: network
planner:
  kind: nbv
  gain: {kind: exp, ray_casting: {mode: blocking}}
  collision: {mode: conservative}
  trajectory: {backend: ramp}
mission: {budget_s: 900, render_rate: 5, predict_rate: 1, eval_period: 30}
