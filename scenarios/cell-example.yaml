# A worked robot cell (docs/file-formats.md, "Scenario file"): the IRB120 on the floor beside a
# table, moving the flange from one side of a fixture to the other. Every shape is exact: the
# table top is a 2 cm slab 0.2 m above the floor, which as the paper's bounding sphere (Eq. 3)
# would swallow the robot's base. The clamp block is a CAD mesh in millimetres
# (scenarios/fixture.stl, written by scripts/make-fixture-mesh.py).
description: "A robot cell: floor, table with a fixture, a clamp and a mesh clamp block, two fences, a pillar"
start: {position: [0.40, 0.30, 0.36]}
goal: {position: [0.40, -0.30, 0.36]}
floor: true
obstacles:
  - {name: table top, cuboid: {center: [0.45, 0, 0.19], size: [0.30, 0.90, 0.02]}}
  - {name: table leg, cylinder: {from: [0.33, 0.40, 0], to: [0.33, 0.40, 0.18], radius: 0.02}}
  - {name: fixture, cuboid: {center: [0.42, 0, 0.30], size: [0.12, 0.08, 0.20], orientation: [0.9238795, 0, 0, 0.3826834]}}
  - {name: clamp, capsule: {from: [0.36, -0.12, 0.22], to: [0.52, -0.12, 0.22], radius: 0.02}}
  - {name: fence back, cuboid: {center: [-0.45, 0, 0.6], size: [0.02, 1.4, 1.2]}}
  - {name: fence side, plane: {point: [0, -0.65, 0], normal: [0, 1, 0]}}
  - {name: pillar, cylinder: {from: [-0.25, 0.45, 0], to: [-0.25, 0.45, 1.2], radius: 0.06}}
  - {name: clamp block, mesh: {file: fixture.stl, position: [0.52, 0.14, 0.20], scale: 0.001}}
