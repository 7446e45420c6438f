# Impact of the confidence threshold tau_c (Sec. VI-C, fig:confidence): the setup of
# fusion_strategies.yaml (identical recorded frames and completions) with occupancy fusion and the
# confidence map (eq:confidence) at several tau_c; the figure reads the metrics at t = 1 min and
# 10 min on the unobserved voxels.
#   full:  build/bin/scx sweep --config experiments/sweeps/confidence_threshold.yaml --jobs 2 --out out/confidence_threshold
#   smoke: ... --seeds 0 --worlds w0 --set mission.budget_s=20 --set world.generator.size=6,5
name: confidence_threshold
record:
  scenario: ../configs/active3d_tsdf.yaml
  overrides: ["predictor.kind=network", "mission.predict_rate=1"]
scenarios: [../configs/sc_explorer.yaml]
variants:
  tau0: ["map.view.kind=confidence", "map.view.tau_c=0"]
  tau10: ["map.view.kind=confidence", "map.view.tau_c=0.1"]
  tau20: ["map.view.kind=confidence", "map.view.tau_c=0.2"]
  tau30: ["map.view.kind=confidence", "map.view.tau_c=0.3"]
  tau50: ["map.view.kind=confidence", "map.view.tau_c=0.5"]
  tau70: ["map.view.kind=confidence", "map.view.tau_c=0.7"]
  tau90: ["map.view.kind=confidence", "map.view.tau_c=0.9"]
worlds:
  w0: ["world.seed=0"]
  w1: ["world.seed=1"]
  w2: ["world.seed=2"]
  officemesh: ["world.file=experiments/worlds/office_mesh/world.yaml", "camera.noise.enabled=true"]
seed_count: 5
common: ["mission.budget_s=300", "mission.eval_period=10"]
report:
  title: Impact of the confidence threshold (Sec. VI-C)
  tables:
    - {kind: map_types, set: unobserved, title: Confidence map on the voxels the sensor did not observe,
       rows: [sc_explorer/tau0, sc_explorer/tau10, sc_explorer/tau20, sc_explorer/tau30,
              sc_explorer/tau50, sc_explorer/tau70, sc_explorer/tau90]}
  figures:
    - {kind: at_times, name: confidence_quality, metrics: [R_o, P, P_o, P_f], times: [60, 300], set: unobserved, x_label: tau_c,
       x: {sc_explorer/tau0: 0, sc_explorer/tau10: 0.1, sc_explorer/tau20: 0.2, sc_explorer/tau30: 0.3, sc_explorer/tau50: 0.5,
           sc_explorer/tau70: 0.7, sc_explorer/tau90: 0.9}}
    - {kind: at_times, name: confidence_coverage, metrics: [E, C], times: [60, 300], set: unobserved, x_label: tau_c,
       x: {sc_explorer/tau0: 0, sc_explorer/tau10: 0.1, sc_explorer/tau20: 0.2, sc_explorer/tau30: 0.3, sc_explorer/tau50: 0.5,
           sc_explorer/tau70: 0.7, sc_explorer/tau90: 0.9}}
