# Exploration on scene-completed maps (Sec. VI-E, tab:map_exp, fig:map_exp): the classical
# volumetric gain eq:gain_exploration on every map type, closed loop. Optimistic and Confidence plan
# optimistically on the hierarchical map (Confidence with tau_c = 0.1), SC-Blocking lets predicted
# occupied voxels block the gain's rays, SC Layer plans on the SC layer's own free space (it holds no
# measurements, so conservative checking could not leave the start), SCFusion plans conservatively
# on its map, Exploration is Active3D on the measured TSDF alone.
#   full:  build/bin/scx sweep --config experiments/sweeps/planning_on_maps.yaml --jobs 2 --out out/planning_on_maps
#   smoke: ... --seeds 0 --worlds w0 --set mission.budget_s=20 --set world.generator.size=6,5
name: planning_on_maps
scenarios: [../configs/sc_explorer.yaml]
variants:
  optimistic: ["map.view.kind=hierarchical", "planner.collision.mode=optimistic"]
  confidence: ["map.view.kind=confidence", "map.view.tau_c=0.1", "planner.collision.mode=optimistic"]
  scblocking: ["map.view.kind=hierarchical", "planner.gain.ray_casting.mode=blocking", "planner.collision.mode=conservative"]
  sclayer: ["map.view.kind=sc_layer", "planner.collision.mode=optimistic"]
  scfusion: ["map.measured.kind=octomap", "map.fusion.kind=scfusion", "map.view.kind=scfusion",
             "planner.gain.ray_casting.mode=blocking", "planner.collision.mode=conservative"]
  exploration: ["map.view.kind=measured", "mission.predict_rate=0", "planner.gain.ray_casting.mode=blocking",
                "planner.collision.mode=conservative"]
worlds:
  w0: ["world.seed=0"]
  w1: ["world.seed=1"]
  w2: ["world.seed=2"]
  officemesh: ["world.file=experiments/worlds/office_mesh/world.yaml", "camera.noise.enabled=true"]
seed_count: 5
common: ["mission.budget_s=300", "mission.eval_period=10", "planner.gain.kind=exp"]
report:
  title: Exploration on scene-completed maps (Sec. VI-E, tab:map_exp)
  labels: {sc_explorer/optimistic: Optimistic (Ours), sc_explorer/confidence: Confidence (Ours), sc_explorer/scblocking: SC-Blocking (Ours),
           sc_explorer/sclayer: SC Layer, sc_explorer/scfusion: SCFusion, sc_explorer/exploration: Exploration}
  tables:
    - {kind: planning, baseline: sc_explorer/exploration}
  figures:
    - {kind: curves, name: map_exp, metrics: [C, M]}
