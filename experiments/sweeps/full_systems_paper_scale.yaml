# The full-system study at the paper's scale (Sec. VI-G, tab:full, fig:full): the four systems of
# full_systems.yaml on generated flats of the paper's size (world.generator.preset: paper_scale, a
# 24 x 16 m flat of 12-18 rooms along a corridor; no training data came from them), 5 seeds each,
# the paper's 15-minute budget, evaluated every 10 s. The default worlds' network, whose training
# worlds (seeds >= 1000, 12 x 10 m apartments) are smaller than these.
#   build/bin/scx sweep --config experiments/sweeps/full_systems_paper_scale.yaml --jobs 2 --out out/full_systems_paper_scale
name: full_systems_paper_scale
scenarios:
  - ../configs/sc_explorer.yaml
  - ../configs/active3d_tsdf.yaml
  - ../configs/active3d_scfusion.yaml
  - ../configs/oracle.yaml
worlds:
  p0: ["world.generator.preset=paper_scale", "world.seed=0"]
  p1: ["world.generator.preset=paper_scale", "world.seed=1"]
  p2: ["world.generator.preset=paper_scale", "world.seed=2"]
seed_count: 5
common: ["mission.budget_s=900", "mission.eval_period=10"]
report:
  title: Complete SC-aware mapping and planning systems at the paper's scale (Sec. VI-G, tab:full)
  labels: {sc_explorer/base: SC-Explorer (Ours), active3d_tsdf/base: Active3D + TSDF, active3d_scfusion/base: Active3D + SCFusion,
           oracle/base: Oracle}
  tables:
    - {kind: planning, baseline: active3d_tsdf/base, bound: oracle/base}
  figures:
    - {kind: curves, name: full_paper_scale, metrics: [C, M]}
