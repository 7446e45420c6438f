# The headline's conditions (factor f): domain shift. The shipped network was trained on
# noise-free depth of generated apartments (training seeds 1000-1999, learning/README.md); here it
# completes noisy depth (camera.noise.enabled) of office floors, a world family it never saw:
# two generated offices and the office mesh world (experiments/worlds/office_mesh, read through
# assimp), SC-Explorer against Active3D + TSDF and Active3D + SCFusion (whose map fuses the same
# network's completions), 5 seeds each, the budget and evaluation grid of conditions.yaml. The
# network's eval-sc figures on both families are in experiments/results/conditions/README.md.
#   build/bin/scx sweep --config experiments/sweeps/conditions_domain_shift.yaml --jobs 2 --out out/conditions_domain_shift
#   build/bin/notebook_conditions --in out/conditions --also out/conditions_domain_shift --out REPORT_DIR
name: conditions_domain_shift
scenarios:
  - ../configs/sc_explorer.yaml
  - ../configs/active3d_tsdf.yaml
  - ../configs/active3d_scfusion.yaml
variants:
  shift: ["camera.noise.enabled=true"]
worlds:
  o0: ["world.generator.style=office", "world.seed=0"]
  o1: ["world.generator.style=office", "world.seed=1"]
  officemesh: ["world.file=experiments/worlds/office_mesh/world.yaml"]
seed_count: 5
common: ["mission.budget_s=480", "mission.eval_period=10"]
report:
  title: A network deployed on another world family, with depth noise (factor f)
  labels: {sc_explorer/shift: SC-Explorer, active3d_tsdf/shift: Active3D + TSDF, active3d_scfusion/shift: Active3D + SCFusion}
  tables:
    - {kind: planning, baseline: active3d_tsdf/shift}
  figures:
    - {kind: curves, name: domain_shift, metrics: [C, M]}
