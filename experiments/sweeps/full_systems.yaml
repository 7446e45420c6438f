# The full-system study (Sec. VI-G, Table VI, fig:full): SC-Explorer, Active3D + TSDF, Active3D +
# SCFusion and the Oracle, with the frontier baseline on the TSDF and on the SC map stack and both NBV
# systems in continuous flight, on generated worlds that no training data came from (the
# network's data uses world seeds >= 1000), 5 seeds each. The paper's budget is 15 minutes on its
# larger scenes; these 12 x 10 m worlds are explored within 4 (full_systems_paper_scale.yaml: the
# paper's scale and budget).
#   full:  build/bin/scx sweep --config experiments/sweeps/full_systems.yaml --jobs 2 --out out/full_systems
#   smoke: ... --set mission.budget_s=30 --set world.generator.size=6,5 (one seed: tests/experiments)
name: full_systems
scenarios:
  - ../configs/sc_explorer.yaml
  - ../configs/active3d_tsdf.yaml
  - ../configs/active3d_scfusion.yaml
  - ../configs/oracle.yaml
  - ../configs/frontier_tsdf.yaml
  - ../configs/frontier_sc.yaml
  - ../configs/sc_explorer_continuous.yaml
  - ../configs/active3d_tsdf_continuous.yaml
worlds:
  w0: ["world.seed=0"]
  w1: ["world.seed=1"]
  w2: ["world.seed=2"]
seed_count: 5
common: ["mission.budget_s=300", "mission.eval_period=10"]
report:
  title: Complete SC-aware mapping and planning systems (Sec. VI-G, tab:full)
  labels: {sc_explorer/base: SC-Explorer (Ours), active3d_tsdf/base: Active3D + TSDF, active3d_scfusion/base: Active3D + SCFusion,
           oracle/base: Oracle, frontier_tsdf/base: Frontier + TSDF, frontier_sc/base: Frontier + SC map,
           sc_explorer_continuous/base: SC-Explorer continuous, active3d_tsdf_continuous/base: Active3D + TSDF continuous}
  tables:
    - {kind: planning, baseline: active3d_tsdf/base, bound: oracle/base}
  figures:
    - {kind: curves, name: full, metrics: [C, M]}
