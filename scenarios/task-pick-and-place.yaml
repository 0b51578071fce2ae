# A pick-and-place task (docs/file-formats.md, "Targets: a task"): from a ready pose above the
# part, straight down to it and straight up, over a divider to the place, straight down and up
# again, and home. The tool is a gripper on the flange's z axis; its centre point (tcp) is its
# tip, which every target places, pointing down (the quaternion [0, 1, 0, 0] turns the flange's z
# onto -z). The approaches and retreats are the last and first 6 cm of their legs: the tip moves
# in a straight line along the tool's axis there, at a fixed orientation.
description: "Pick and place over a divider: six targets, linear approaches and retreats"
start: {joints_deg: [0, 0, 0, 0, 90, 0]}
tool: {length: 0.08, radius: 0.015, offset: 0.02, tcp: {position: [0, 0, 0.10]}}
floor: true
obstacles:
  - {name: table, cuboid: {center: [0.38, 0, 0.19], size: [0.30, 0.70, 0.02]}}
  - {name: divider, cuboid: {center: [0.38, 0, 0.28], size: [0.20, 0.04, 0.16]}}
targets:
  - {name: ready, joints_deg: [20, 10, 10, 0, 70, 0]}
  - {name: above pick, position: [0.35, 0.15, 0.34], orientation: [0, 1, 0, 0]}
  - {name: pick, position: [0.35, 0.15, 0.25], orientation: [0, 1, 0, 0],
     approach: {distance_m: 0.06}, retreat: {distance_m: 0.06}}
  - {name: above place, position: [0.35, -0.15, 0.34], orientation: [0, 1, 0, 0]}
  - {name: place, position: [0.35, -0.15, 0.25], orientation: [0, 1, 0, 0],
     approach: {distance_m: 0.06}, retreat: {distance_m: 0.06}}
  - {name: home, joints_deg: [0, 0, 0, 0, 90, 0]}
planner:
  seed: 7
