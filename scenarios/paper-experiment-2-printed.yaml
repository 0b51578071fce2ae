# The paper's Experiment II exactly as Table 3 prints it (obstacles at z = 4 m, out of reach).
description: "Paper, Experiment II as printed in Table 3"
robot: irb120
start: {position: [0.0, 0.346, 0.46]}
goal: {position: [0.09, -0.335, 0.297]}
obstacles:
  - {center: [0.38, 0.2, 4], radius: 0.10}
  - {center: [0.4, -0.2, 4], radius: 0.13}
# The paper keeps no clearance margin (the default is 5 mm; docs/planners.md, "Safety defaults").
planner: {clearance_margin_m: 0}
