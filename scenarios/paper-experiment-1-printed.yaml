# The paper's Experiment I exactly as Table 3 prints it (target y = +0.335).
description: "Paper, Experiment I as printed in Table 3"
robot: irb120
start: {position: [0.0, 0.346, 0.46]}
goal: {position: [0.09, 0.335, 0.297]}
obstacles:
  - {center: [0.35, 0.3, 0.35], radius: 0.10}
  - {center: [0.45, -0.3, 0.25], radius: 0.13}
# The paper keeps no clearance margin (the default is 5 mm; docs/planners.md, "Safety defaults").
planner: {clearance_margin_m: 0}
