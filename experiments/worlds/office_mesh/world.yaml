# Written by scx world --mesh-world from world 'office-seed-7'.
units: m
name: office-seed-7
meshes:
  - {file: ceiling.ply, class: ceiling}
  - {file: floor.ply, class: floor}
  - {file: wall.ply, class: wall}
  - {file: window.ply, class: window}
  - {file: chair.ply, class: chair}
  - {file: table.ply, class: table}
  - {file: tvs.ply, class: tvs}
  - {file: furniture.ply, class: furniture}
  - {file: objects.ply, class: objects}
start: [11.192873979281934, 6.53290510559459, 1.2]
