# The scale check of the full-system study (experiments/results/full_systems): SC-Explorer against
# Active3D + TSDF on generated worlds of 20 x 15 m (the generator's largest; the study's are
# 12 x 10 m), 900-s missions evaluated every 10 s. Does SC-Explorer's deficit shrink with the world?
#   build/bin/scx sweep --config experiments/sweeps/full_systems_large.yaml --jobs 2 --out out/full_systems_large
name: full_systems_large
scenarios:
  - ../configs/sc_explorer.yaml
  - ../configs/active3d_tsdf.yaml
worlds:
  L0: ["world.seed=0", "world.generator.size=20,15"]
  L1: ["world.seed=1", "world.generator.size=20,15"]
seed_count: 2
common: ["mission.budget_s=900", "mission.eval_period=10"]
report:
  title: Complete systems on larger worlds (scale check of the full-system table, Sec. VI-G, tab:full)
  labels: {sc_explorer/base: SC-Explorer (Ours), active3d_tsdf/base: Active3D + TSDF}
  tables:
    - {kind: planning, baseline: active3d_tsdf/base}
  figures:
    - {kind: curves, name: full_large, metrics: [C, M]}
