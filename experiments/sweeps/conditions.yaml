# The headline's conditions, on the default worlds: under which conditions does
# SC-Explorer explore faster than Active3D + TSDF? Every run of one (world, seed) is paired with the
# baseline's of the same (world, seed) and variant; notebooks_cpp/conditions.cpp reports the paired
# speed-ups per factor:
#   (a) the gain on SC-Explorer's own stack (exp, sc, hybrid, occ, conf: eq:gain_exploration ...
#       eq:gain_conf), against Active3D + TSDF as released;
#   (b) both oracle definitions under the `sc` gain: the oracle predictor's ground truth inside each
#       prediction volume (oraclevolume) and the release's oracle map, the whole ground truth of
#       observable space from t = 0 (oraclemap, planner.completions: ground_truth);
#   (d) Active3D-faithful recovery and collision checking (release: the defaults) against scx's
#       own earlier choices (variant scx), for all three systems.
# The default worlds are explored within about 3 minutes: 8-minute missions, evaluated every 10 s.
#   full:  build/bin/notebook_conditions --run --jobs 2 --in out/conditions --out experiments/results/conditions
#   smoke: ... --run --smoke (the first world and seed, 10-second missions in a small world)
name: conditions
scenarios:
  - ../configs/sc_explorer.yaml
  - ../configs/active3d_tsdf.yaml
  - ../configs/active3d_scfusion.yaml
variants:
  release: []
  scx: ["planner.tree.execute_zero_utility=false", "planner.execution.recovery_turns=3",
        "planner.execution.backtrack_depth=1000000", "planner.tree.update_range=5",
        "planner.tree.crop_segments=false", "planner.collision.check=sphere"]
  exp: {scenarios: [sc_explorer], set: ["planner.gain.kind=exp"]}
  hybrid: {scenarios: [sc_explorer], set: ["planner.gain.kind=hybrid"]}
  occ: {scenarios: [sc_explorer], set: ["planner.gain.kind=occ"]}
  conf: {scenarios: [sc_explorer], set: ["planner.gain.kind=conf"]}
  oraclevolume: {scenarios: [sc_explorer], set: ["predictor.kind=oracle"]}
  oraclemap: {scenarios: [sc_explorer], set: ["planner.completions=ground_truth"]}
worlds:
  w0: ["world.seed=0"]
  w1: ["world.seed=1"]
  w2: ["world.seed=2"]
seed_count: 5
common: ["mission.budget_s=480", "mission.eval_period=10"]
report:
  title: Under which conditions SC-Explorer explores faster, default worlds
  labels: {sc_explorer/release: SC-Explorer, active3d_tsdf/release: Active3D + TSDF,
           active3d_scfusion/release: Active3D + SCFusion, sc_explorer/scx: SC-Explorer (scx recovery),
           active3d_tsdf/scx: Active3D + TSDF (scx recovery), active3d_scfusion/scx: Active3D + SCFusion (scx recovery),
           sc_explorer/exp: SC-Explorer + exp gain, sc_explorer/hybrid: SC-Explorer + hybrid gain,
           sc_explorer/occ: SC-Explorer + occ gain, sc_explorer/conf: SC-Explorer + conf gain,
           sc_explorer/oraclevolume: SC-Explorer + oracle volumes, sc_explorer/oraclemap: SC-Explorer + oracle map}
  tables:
    - {kind: planning, baseline: active3d_tsdf/release}
  figures:
    - {kind: curves, name: systems, metrics: [C, M],
       groups: [sc_explorer/release, active3d_tsdf/release, active3d_scfusion/release, sc_explorer/scx, active3d_tsdf/scx, active3d_scfusion/scx]}
    - {kind: curves, name: gains, metrics: [C, M],
       groups: [sc_explorer/release, sc_explorer/exp, sc_explorer/hybrid, sc_explorer/occ, sc_explorer/conf, active3d_tsdf/release]}
    - {kind: curves, name: oracles, metrics: [C, M],
       groups: [sc_explorer/release, sc_explorer/oraclevolume, sc_explorer/oraclemap, active3d_tsdf/release]}
