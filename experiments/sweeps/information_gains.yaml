# Impact of the information gains (Sec. VI-F, tab:ig, fig:ig): one planner on the hierarchical map
# (conservative, non-blocking, tau_c = 0), only the gain varied, each with the network's completions
# and with both oracles (perfect completions: the gains' potential): `-oracle` the oracle
# predictor's ground truth inside each prediction volume, `-oraclemap` the release's oracle map
# (the whole ground truth of observable space from t = 0, planner.completions: ground_truth).
#   full:  build/bin/scx sweep --config experiments/sweeps/information_gains.yaml --jobs 2 --out out/information_gains
#   smoke: ... --seeds 0 --worlds w0 --set mission.budget_s=20 --set world.generator.size=6,5
name: information_gains
scenarios: [../configs/sc_explorer.yaml]
variants:
  sc-network: ["planner.gain.kind=sc"]
  hybrid-network: ["planner.gain.kind=hybrid"]
  occ-network: ["planner.gain.kind=occ"]
  conf-network: ["planner.gain.kind=conf"]
  exp-network: ["planner.gain.kind=exp"]
  sc-oracle: ["planner.gain.kind=sc", "predictor.kind=oracle"]
  hybrid-oracle: ["planner.gain.kind=hybrid", "predictor.kind=oracle"]
  occ-oracle: ["planner.gain.kind=occ", "predictor.kind=oracle"]
  conf-oracle: ["planner.gain.kind=conf", "predictor.kind=oracle"]
  exp-oracle: ["planner.gain.kind=exp", "predictor.kind=oracle"]
  sc-oraclemap: ["planner.gain.kind=sc", "planner.completions=ground_truth"]
  hybrid-oraclemap: ["planner.gain.kind=hybrid", "planner.completions=ground_truth"]
  occ-oraclemap: ["planner.gain.kind=occ", "planner.completions=ground_truth"]
  conf-oraclemap: ["planner.gain.kind=conf", "planner.completions=ground_truth"]
  exp-oraclemap: ["planner.gain.kind=exp", "planner.completions=ground_truth"]
worlds:
  w0: ["world.seed=0"]
  w1: ["world.seed=1"]
  w2: ["world.seed=2"]
  officemesh: ["world.file=experiments/worlds/office_mesh/world.yaml", "camera.noise.enabled=true"]
seed_count: 5
common: ["mission.budget_s=300", "mission.eval_period=10", "map.view.kind=hierarchical", "planner.collision.mode=conservative",
         "planner.gain.ray_casting.mode=non_blocking"]
report:
  title: Impact of information gains (Sec. VI-F, tab:ig)
  labels: {sc_explorer/sc-network: SC-Gain, sc_explorer/hybrid-network: Hybrid, sc_explorer/occ-network: Occupied,
           sc_explorer/conf-network: Confidence, sc_explorer/exp-network: Exp. Gain,
           sc_explorer/sc-oracle: SC-Gain (oracle volumes), sc_explorer/hybrid-oracle: Hybrid (oracle volumes),
           sc_explorer/occ-oracle: Occupied (oracle volumes), sc_explorer/conf-oracle: Confidence (oracle volumes),
           sc_explorer/exp-oracle: Exp. Gain (oracle volumes),
           sc_explorer/sc-oraclemap: SC-Gain (oracle map), sc_explorer/hybrid-oraclemap: Hybrid (oracle map),
           sc_explorer/occ-oraclemap: Occupied (oracle map), sc_explorer/conf-oraclemap: Confidence (oracle map),
           sc_explorer/exp-oraclemap: Exp. Gain (oracle map)}
  tables:
    - kind: gains
      columns: [Network, Oracle volumes, Oracle map]
      rows:
        - {label: SC-Gain, groups: [sc_explorer/sc-network, sc_explorer/sc-oracle, sc_explorer/sc-oraclemap]}
        - {label: Hybrid, groups: [sc_explorer/hybrid-network, sc_explorer/hybrid-oracle, sc_explorer/hybrid-oraclemap]}
        - {label: Occupied, groups: [sc_explorer/occ-network, sc_explorer/occ-oracle, sc_explorer/occ-oraclemap]}
        - {label: Confidence, groups: [sc_explorer/conf-network, sc_explorer/conf-oracle, sc_explorer/conf-oraclemap]}
        - {label: Exp. Gain, groups: [sc_explorer/exp-network, sc_explorer/exp-oracle, sc_explorer/exp-oraclemap]}
  figures:
    - kind: curves
      name: ig
      metrics: [M]
      groups: [sc_explorer/sc-network, sc_explorer/hybrid-network, sc_explorer/occ-network, sc_explorer/conf-network, sc_explorer/exp-network]
      dashed: [sc_explorer/sc-oraclemap, sc_explorer/hybrid-oraclemap, sc_explorer/occ-oraclemap, sc_explorer/conf-oraclemap,
               sc_explorer/exp-oraclemap]
    # The oracle inside the prediction volumes: SC-Gain and Hybrid fly as with the network there.
    - kind: curves
      name: ig_oracle_volumes
      metrics: [M]
      groups: [sc_explorer/sc-network, sc_explorer/hybrid-network, sc_explorer/occ-network, sc_explorer/conf-network, sc_explorer/exp-network]
      dashed: [sc_explorer/sc-oracle, sc_explorer/hybrid-oracle, sc_explorer/occ-oracle, sc_explorer/conf-oracle, sc_explorer/exp-oracle]
