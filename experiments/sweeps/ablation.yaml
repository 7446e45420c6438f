# Ablation of SC-Explorer (Sec. VI-H, tab:ablation): each component removed (or added) alone.
#   full:  build/bin/scx sweep --config experiments/sweeps/ablation.yaml --jobs 2 --out out/ablation
#   smoke: ... --seeds 0 --worlds w0 --set mission.budget_s=20 --set world.generator.size=6,5
name: ablation
scenarios: [../configs/sc_explorer.yaml]
variants:
  full: []
  nogain: ["planner.gain.kind=exp"]
  nooptimistic: ["planner.collision.mode=conservative"]
  noconfidence: ["map.view.kind=hierarchical"]
  scblocking: ["planner.gain.ray_casting.mode=blocking"]
  perfectnetwork: ["predictor.kind=oracle"]
worlds:
  w0: ["world.seed=0"]
  w1: ["world.seed=1"]
  w2: ["world.seed=2"]
  officemesh: ["world.file=experiments/worlds/office_mesh/world.yaml", "camera.noise.enabled=true"]
seed_count: 5
common: ["mission.budget_s=300", "mission.eval_period=10"]
report:
  title: Ablation of SC-Explorer (Sec. VI-H, tab:ablation)
  labels: {sc_explorer/full: SC-Explorer, sc_explorer/nogain: w/o Information Gain, sc_explorer/nooptimistic: w/o Optimistic Planning,
           sc_explorer/noconfidence: w/o Confidence, sc_explorer/scblocking: w/ SC-blocking, sc_explorer/perfectnetwork: w/ Perfect Network}
  tables:
    - {kind: ablation, reference: sc_explorer/full}
  figures:
    - {kind: curves, name: ablation, metrics: [C, M]}
