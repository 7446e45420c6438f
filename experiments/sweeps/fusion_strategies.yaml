# Incremental fusion of scene completions (Sec. VI-B, fig:fusion_quality, fig:fusion_coverage).
# The SC-unaware exploration planner (Active3D on the measured TSDF) is flown once per world and seed
# with the network predicting at 1 Hz and recorded; every fusion strategy then fuses exactly those
# frames and completions (mission.replay). The paper scores fusion on the voxels the sensor has not
# observed: the `unobserved` columns of metrics.csv. The view is the hierarchical map without a
# confidence threshold, so unobserved voxels show the SC layer as fused.
#   full:  build/bin/scx sweep --config experiments/sweeps/fusion_strategies.yaml --jobs 2 --out out/fusion_strategies
#   smoke: ... --seeds 0 --worlds w0 --set mission.budget_s=20 --set world.generator.size=6,5
name: fusion_strategies
record:
  scenario: ../configs/active3d_tsdf.yaml
  overrides: ["predictor.kind=network", "mission.predict_rate=1"]
scenarios: [../configs/sc_explorer.yaml]
variants:
  occupancy: ["map.fusion.kind=occupancy", "map.view.kind=hierarchical"]
  probabilistic: ["map.fusion.kind=probabilistic", "map.view.kind=hierarchical"]
  counting: ["map.fusion.kind=counting", "map.view.kind=hierarchical"]
  scfusion: ["map.fusion.kind=scfusion", "map.view.kind=hierarchical"]
  none: ["map.fusion.kind=none", "map.view.kind=hierarchical"]
worlds:
  w0: ["world.seed=0"]
  w1: ["world.seed=1"]
  w2: ["world.seed=2"]
  officemesh: ["world.file=experiments/worlds/office_mesh/world.yaml", "camera.noise.enabled=true"]
seed_count: 5
common: ["mission.budget_s=300", "mission.eval_period=10"]
report:
  title: Incremental fusion of scene completions (Sec. VI-B)
  labels: {sc_explorer/occupancy: Occupancy (Ours), sc_explorer/probabilistic: Probabilistic,
           sc_explorer/counting: Counting, sc_explorer/scfusion: SCFusion, sc_explorer/none: No Fusion,
           active3d_tsdf/record: Recorded planner (Active3D + TSDF)}
  order: [sc_explorer/occupancy, sc_explorer/probabilistic, sc_explorer/counting, sc_explorer/scfusion, sc_explorer/none]
  tables:
    - {kind: map_types, set: unobserved, title: Fusion on the voxels the sensor did not observe,
       rows: [sc_explorer/occupancy, sc_explorer/probabilistic, sc_explorer/counting,
              sc_explorer/scfusion, sc_explorer/none]}
  figures:
    - {kind: curves, name: fusion_quality, metrics: [R_o, P, P_o], set: unobserved,
       groups: [sc_explorer/occupancy, sc_explorer/probabilistic, sc_explorer/counting, sc_explorer/scfusion, sc_explorer/none]}
    - {kind: curves, name: fusion_coverage, metrics: [C], secondary: E, set: unobserved,
       groups: [sc_explorer/occupancy, sc_explorer/probabilistic, sc_explorer/counting, sc_explorer/scfusion, sc_explorer/none]}
