# Active3D + voxblox (Table VI's classical baseline): the measured TSDF map alone, the volumetric
# exploration gain eq:gain_exploration, conservative collision checking. No scene completion.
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
  gain: {kind: exp, ray_casting: {mode: blocking}}
  collision: {mode: conservative}
  trajectory: {backend: ramp}
