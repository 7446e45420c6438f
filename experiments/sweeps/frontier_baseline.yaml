# The frontier baseline beside the NBV systems on the default world (issue 13's closed-loop check):
# Frontier + TSDF and Frontier + SC map against SC-Explorer and Active3D + TSDF, 5 seeds, 900 s.
#   full:  nice -n 10 build/bin/scx sweep --config experiments/sweeps/frontier_baseline.yaml --jobs 1 --out out/frontier_baseline
name: frontier_baseline
scenarios:
  - ../configs/frontier_tsdf.yaml
  - ../configs/frontier_sc.yaml
  - ../configs/sc_explorer.yaml
  - ../configs/active3d_tsdf.yaml
worlds:
  w0: ["world.seed=0"]
seed_count: 5
common: ["mission.budget_s=900"]
report:
  title: The frontier baseline on the default world (issue 13)
  labels: {frontier_tsdf/base: Frontier + TSDF, frontier_sc/base: Frontier + SC map, sc_explorer/base: SC-Explorer,
           active3d_tsdf/base: Active3D + TSDF}
  tables:
    - {kind: planning, baseline: active3d_tsdf/base}
  figures:
    - {kind: curves, name: frontier, metrics: [C, M]}
