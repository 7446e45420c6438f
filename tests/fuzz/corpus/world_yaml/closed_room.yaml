units: m
rooms:
  - min: [-0.1, -0.1]
    max: [4.1, 3.1]
    height: 2.5
    wall_thickness: 0.2
    openings:
      - {side: east, kind: window, from: 1.0, to: 2.0}
start: [2.0, 1.5, 1.2]
