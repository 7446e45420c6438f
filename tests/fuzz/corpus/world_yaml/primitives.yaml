units: cm
name: prims
walls:
  - from: [400, 0]
    to: [400, 300]
    thickness: 20
    height: 250
    openings:
      - {kind: doorway, from: 100, to: 190}
      - {kind: closed_door, from: 200, to: 280}
boxes:
  - {min: [0, 0, 0], max: [100, 50, 80], class: table}
cylinders:
  - {center: [200, 0], radius: 10, z: [0, 30], class: objects}
start: [50, 150, 100]
