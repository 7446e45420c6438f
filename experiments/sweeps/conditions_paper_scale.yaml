# The headline on worlds of the paper's scale (factor e): tab:full's four systems on two
# paper_scale worlds (world.generator.preset: paper_scale, a 24 x 16 m flat of 12-18 rooms along a
# corridor), 5 seeds each, the paper's 15-minute budget, evaluated every 10 s. The default world's
# network, whose training worlds (seeds >= 1000, 12 x 10 m apartments) are smaller than these.
#   build/bin/scx sweep --config experiments/sweeps/conditions_paper_scale.yaml --jobs 2 --out out/conditions_paper_scale
#   build/bin/scx report --in out/conditions_paper_scale --out experiments/results/conditions_paper_scale
name: conditions_paper_scale
scenarios:
  - ../configs/sc_explorer.yaml
  - ../configs/active3d_tsdf.yaml
  - ../configs/active3d_scfusion.yaml
  - ../configs/oracle.yaml
worlds:
  p0: ["world.generator.preset=paper_scale", "world.seed=0"]
  p1: ["world.generator.preset=paper_scale", "world.seed=1"]
seed_count: 5
common: ["mission.budget_s=900", "mission.eval_period=10"]
report:
  title: Complete systems on paper-scale worlds (tab:full's rows)
  labels: {sc_explorer/base: SC-Explorer (Ours), active3d_tsdf/base: Active3D + TSDF, active3d_scfusion/base: Active3D + SCFusion,
           oracle/base: Oracle}
  tables:
    - {kind: planning, baseline: active3d_tsdf/base, bound: oracle/base}
  figures:
    - {kind: curves, name: full_paper_scale, metrics: [C, M]}
