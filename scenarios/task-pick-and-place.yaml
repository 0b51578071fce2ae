# A pick-and-place task (docs/file-formats.md, "Targets: a task"): from home above the part, down
# to it, up, over a divider to the place, down, up, and home. The tool is a 10 cm gripper on the
# flange's z axis; its centre point (tcp) is its tip, which every target places, pointing down
# (the quaternion [0, 1, 0, 0] turns the flange's z onto -z).
description: "Pick and place over a divider: eight targets with the tool pointing down"
start: {joints_deg: [0, 0, 0, 0, 90, 0]}
tool: {length: 0.08, radius: 0.015, offset: 0.02, tcp: {position: [0, 0, 0.10]}}
floor: true
obstacles:
  - {name: table, cuboid: {center: [0.38, 0, 0.19], size: [0.30, 0.70, 0.02]}}
  - {name: divider, cuboid: {center: [0.38, 0, 0.28], size: [0.20, 0.04, 0.16]}}
targets:
  - {name: above pick, position: [0.35, 0.15, 0.32], orientation: [0, 1, 0, 0]}
  - {name: pick, position: [0.35, 0.15, 0.25], orientation: [0, 1, 0, 0]}
  - {name: lift, position: [0.35, 0.15, 0.32], orientation: [0, 1, 0, 0]}
  - {name: above place, position: [0.35, -0.15, 0.32], orientation: [0, 1, 0, 0]}
  - {name: place, position: [0.35, -0.15, 0.25], orientation: [0, 1, 0, 0]}
  - {name: retreat, position: [0.35, -0.15, 0.32], orientation: [0, 1, 0, 0]}
  - {name: home, joints_deg: [0, 0, 0, 0, 90, 0]}
planner:
  seed: 7
