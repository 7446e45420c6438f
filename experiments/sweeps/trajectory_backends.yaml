# Rest-to-rest against continuous flight: SC-Explorer and Active3D + TSDF, each with the
# paper's execution (ramp back-end, one tree segment per motion, replanning on arrival), the ceres
# back-end on arrival (one segment), and continuous flight (the *_continuous.yaml configs as they
# are: ceres, 5 segments shortcut, continuous segment costs, replanning ahead). The variants undo
# what the continuous configs add, so `ramp` is sc_explorer.yaml / active3d_tsdf.yaml exactly.
# 300-s missions (the default worlds are explored within about 3 minutes), evaluated every 10 s.
#   build/bin/notebook_trajectory_backends --run --jobs 2 --in out/trajectory_backends --out experiments/results/trajectory_backends
name: trajectory_backends
scenarios:
  - ../configs/sc_explorer_continuous.yaml
  - ../configs/active3d_tsdf_continuous.yaml
variants:
  ramp: ["planner.trajectory.backend=ramp", "planner.execution.replan=on_arrival", "planner.tree.path_segments=1",
         "planner.tree.segment_cost=ramp", "planner.execution.shortcut=false"]
  ceres: ["planner.execution.replan=on_arrival", "planner.tree.path_segments=1", "planner.tree.segment_cost=ramp",
          "planner.execution.shortcut=false"]
  continuous: []
worlds:
  w0: ["world.seed=0"]
  w1: ["world.seed=1"]
  w2: ["world.seed=2"]
seed_count: 5
common: ["mission.budget_s=300", "mission.eval_period=10"]
report:
  title: Rest-to-rest and continuous flight
  labels: {sc_explorer_continuous/ramp: SC-Explorer ramp / on arrival (paper),
           sc_explorer_continuous/ceres: SC-Explorer ceres / on arrival,
           sc_explorer_continuous/continuous: SC-Explorer ceres / ahead,
           active3d_tsdf_continuous/ramp: Active3D + TSDF ramp / on arrival (paper),
           active3d_tsdf_continuous/ceres: Active3D + TSDF ceres / on arrival,
           active3d_tsdf_continuous/continuous: Active3D + TSDF ceres / ahead}
  tables:
    - {kind: planning, baseline: sc_explorer_continuous/ramp,
       rows: [sc_explorer_continuous/ramp, sc_explorer_continuous/ceres, sc_explorer_continuous/continuous]}
    - {kind: planning, baseline: active3d_tsdf_continuous/ramp,
       rows: [active3d_tsdf_continuous/ramp, active3d_tsdf_continuous/ceres, active3d_tsdf_continuous/continuous]}
    - {kind: flight}
  figures:
    - {kind: curves, name: trajectory_backends, metrics: [C, M]}
