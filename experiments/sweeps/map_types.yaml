# Scene-completed mapping performance (Sec. VI-D, tab:map_type, fig:map_type): identical recorded
# frames and completions (as in fusion_strategies.yaml) fused into each map type, scored on the
# whole observable volume. SCFusion is its full pipeline: OctoMap measurements, occupied
# completions added where unobserved.
#   full:  build/bin/scx sweep --config experiments/sweeps/map_types.yaml --jobs 2 --out out/map_types
#   smoke: ... --seeds 0 --worlds w0 --set mission.budget_s=20 --set world.generator.size=6,5
name: map_types
record:
  scenario: ../configs/active3d_tsdf.yaml
  overrides: ["predictor.kind=network", "mission.predict_rate=1"]
scenarios: [../configs/sc_explorer.yaml]
variants:
  hierarchical: ["map.view.kind=hierarchical"]
  confidence: ["map.view.kind=confidence", "map.view.tau_c=0.1"]
  sclayer: ["map.view.kind=sc_layer"]
  measured: ["map.view.kind=measured"]
  scfusion: ["map.measured.kind=octomap", "map.fusion.kind=scfusion", "map.view.kind=scfusion"]
worlds:
  w0: ["world.seed=0"]
  w1: ["world.seed=1"]
  w2: ["world.seed=2"]
  officemesh: ["world.file=experiments/worlds/office_mesh/world.yaml", "camera.noise.enabled=true"]
seed_count: 5
common: ["mission.budget_s=300", "mission.eval_period=10"]
report:
  title: Scene-completed mapping performance (Sec. VI-D, tab:map_type)
  labels: {sc_explorer/hierarchical: Hierarchical (Ours), sc_explorer/confidence: Confidence (Ours), sc_explorer/sclayer: SC Layer,
           sc_explorer/measured: Measured, sc_explorer/scfusion: SCFusion}
  tables:
    - {kind: map_types, rows: [sc_explorer/hierarchical, sc_explorer/confidence, sc_explorer/sclayer,
                               sc_explorer/measured, sc_explorer/scfusion]}
  figures:
    - {kind: curves, name: map_type, metrics: [E, P, C],
       groups: [sc_explorer/hierarchical, sc_explorer/confidence, sc_explorer/sclayer, sc_explorer/measured, sc_explorer/scfusion]}
