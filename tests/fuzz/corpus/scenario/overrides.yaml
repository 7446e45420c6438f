seed: 3
world: {seed: 2, start: [2, 1.5, 1.2], generator: {style: office, size: [20, 15]}, limits: {max_points: 1000}}
camera: {width: 64, height: 48, hfov_deg: 90, max_range: 5}
map: {measured: {kind: octomap, voxel_size: 0.08}, view: {kind: hierarchical, tau_c: 0.1}}
mission: {budget_s: 10, eval_period: 5}
