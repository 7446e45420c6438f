units: m
meshes:
  - {file: mesh.obj, class: floor, offset: [0, 0, 0.5]}
point_clouds:
  - {file: cloud.pcd, inflation: 0.1, resolution: 0.1, class: wall}
start: [0.5, 0.5, 1.0]
