# Frontier + TSDF: FUEL-class frontier exploration on the measured TSDF map alone, conservative
# collision checking, no scene completion. Frontier clusters are kept incrementally, each with its
# best viewpoints on rings around it; the next goal is the cluster whose viewpoint sees most frontier
# per second of the way there (ordering: rate; FUEL's `tour` lets the least-time tour pick it, which
# serves every small cluster near the way first), an open ATSP over the clusters (costs cached
# between map updates) orders those after it, and the viewpoints of the next few are refined
# together; paths go by A* through measured free space. The robot flies without stopping: each
# motion is at most planner.frontier.horizon metres of the path, refined into one trajectory by the
# `ceres` back-end from the robot's moving state, and the next one is planned while it flies (at its
# last planner.execution.horizon seconds, every replan_period seconds, and when the map changed the
# target cluster). Options: planners/include/scx/planners/frontier_options.h.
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
  frontier: {definition: measured, ordering: rate}
  gain: {ray_casting: {mode: blocking}}
  collision: {mode: conservative}
  trajectory: {backend: ceres}
  execution: {replan: ahead, replan_period: 1.5}
