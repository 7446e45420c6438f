# The headline's conditions (factor f's control): depth noise alone. The worlds, seeds,
# budget and grid of conditions.yaml (generated apartments, the shipped network's training family)
# with camera.noise.enabled, SC-Explorer against Active3D + TSDF and Active3D + SCFusion: beside
# conditions_domain_shift.yaml (offices and noise), it separates what the noise does from what the
# other world family does.
#   build/bin/scx sweep --config experiments/sweeps/conditions_noise.yaml --jobs 2 --out out/conditions_noise
#   build/bin/notebook_conditions --in out/conditions --also out/conditions_noise --out REPORT_DIR
name: conditions_noise
scenarios:
  - ../configs/sc_explorer.yaml
  - ../configs/active3d_tsdf.yaml
  - ../configs/active3d_scfusion.yaml
variants:
  noisy: ["camera.noise.enabled=true"]
worlds:
  w0: ["world.seed=0"]
  w1: ["world.seed=1"]
  w2: ["world.seed=2"]
seed_count: 5
common: ["mission.budget_s=480", "mission.eval_period=10"]
report:
  title: Depth noise on the training family's worlds (factor f's control)
  labels: {sc_explorer/noisy: SC-Explorer, active3d_tsdf/noisy: Active3D + TSDF, active3d_scfusion/noisy: Active3D + SCFusion}
  tables:
    - {kind: planning, baseline: active3d_tsdf/noisy}
  figures:
    - {kind: curves, name: noise, metrics: [C, M]}
