# Safety: does any shipped system, or any study variant that collided in the catalogue, touch the
# world? Every shipped config, and SC-Explorer's variants that collided in ablation,
# information_gains, planning_on_maps and conditions (planning_on_maps' `optimistic` is
# `noconfidence` here, conditions' `oraclevolume` is `perfectnetwork`), on the default worlds and
# the paper-scale worlds without and with depth noise, and on the conditions study's office worlds
# with depth noise and the apartment-trained network: 15 groups x 13 worlds x 3 seeds = 585
# missions of 300 s. Each run's summary.json holds its collisions and flown clearance; the safety
# table shows them per group. About 6 h on two cores: run it in shards or resume it.
#   build/bin/scx sweep --config experiments/sweeps/safety.yaml --jobs 2 --out out/safety
name: safety
scenarios:
  - ../configs/sc_explorer.yaml
  - ../configs/sc_explorer_exp_gain.yaml
  - ../configs/sc_explorer_continuous.yaml
  - ../configs/active3d_tsdf.yaml
  - ../configs/active3d_tsdf_continuous.yaml
  - ../configs/active3d_scfusion.yaml
  - ../configs/oracle.yaml
  - ../configs/frontier_tsdf.yaml
  - ../configs/frontier_sc.yaml
variants:
  base: []
  noconfidence: {scenarios: [sc_explorer], set: ["map.view.kind=hierarchical"]}
  nooptimistic: {scenarios: [sc_explorer], set: ["planner.collision.mode=conservative"]}
  scblocking: {scenarios: [sc_explorer], set: ["planner.gain.ray_casting.mode=blocking"]}
  perfectnetwork: {scenarios: [sc_explorer], set: ["predictor.kind=oracle"]}
  conforacle: {scenarios: [sc_explorer], set: ["planner.gain.kind=conf", "predictor.kind=oracle"]}
  occoracle: {scenarios: [sc_explorer], set: ["planner.gain.kind=occ", "predictor.kind=oracle"]}
worlds:
  w0: ["world.seed=0"]
  w1: ["world.seed=1"]
  w2: ["world.seed=2"]
  w0noisy: ["world.seed=0", "camera.noise.enabled=true"]
  w1noisy: ["world.seed=1", "camera.noise.enabled=true"]
  w2noisy: ["world.seed=2", "camera.noise.enabled=true"]
  p0: ["world.generator.preset=paper_scale", "world.seed=0"]
  p1: ["world.generator.preset=paper_scale", "world.seed=1"]
  p0noisy: ["world.generator.preset=paper_scale", "world.seed=0", "camera.noise.enabled=true"]
  p1noisy: ["world.generator.preset=paper_scale", "world.seed=1", "camera.noise.enabled=true"]
  o0noisy: ["world.generator.style=office", "world.seed=0", "camera.noise.enabled=true"]
  o1noisy: ["world.generator.style=office", "world.seed=1", "camera.noise.enabled=true"]
  officemeshnoisy: ["world.file=experiments/worlds/office_mesh/world.yaml", "camera.noise.enabled=true"]
seed_count: 3
common: ["mission.budget_s=300", "mission.eval_period=10"]
report:
  title: Safety of every shipped system and of the variants that collided
  labels: {sc_explorer/base: SC-Explorer, sc_explorer_exp_gain/base: SC-Explorer + exp gain,
           sc_explorer_continuous/base: SC-Explorer (continuous), active3d_tsdf/base: Active3D + TSDF,
           active3d_tsdf_continuous/base: Active3D + TSDF (continuous), active3d_scfusion/base: Active3D + SCFusion,
           oracle/base: Oracle, frontier_tsdf/base: Frontier + TSDF, frontier_sc/base: Frontier + SC,
           sc_explorer/noconfidence: SC-Explorer without confidence, sc_explorer/nooptimistic: SC-Explorer without optimistic planning,
           sc_explorer/scblocking: SC-Explorer with SC-blocking rays, sc_explorer/perfectnetwork: SC-Explorer with a perfect network,
           sc_explorer/conforacle: SC-Explorer + conf gain (oracle), sc_explorer/occoracle: SC-Explorer + occ gain (oracle)}
  tables:
    - {kind: safety}
    - {kind: flight}
