# Frontier + TSDF (the exploration literature's standard baseline: Yamauchi's frontiers with FUEL's
# clusters, viewpoints and ordering) on the measured TSDF map alone, conservative collision checking,
# no scene completion. Paths to viewpoints out of sight go by A* through measured free space.
# planner.frontier.ordering: greedy (least time to a viewpoint) or tour (FUEL's ATSP over the
# clusters); options in planners/include/scx/planners/frontier_options.h.
seed: 0
world:
  seed: 0
camera: {width: 160, height: 120, hfov_deg: 90, max_range: 5}
map:
  measured: {kind: tsdf, voxel_size: 0.08}
  view: {kind: measured}
predictor:
  kind: oracle        # unused: predict_rate is 0
mission: {budget_s: 900, render_rate: 5, predict_rate: 0, eval_period: 30}
planner:
  kind: frontier
  frontier: {definition: measured, ordering: greedy}
  gain: {ray_casting: {mode: blocking}}
  collision: {mode: conservative}
  trajectory: {backend: ramp}
