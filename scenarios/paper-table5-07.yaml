# Table 5 scene 7, constructed (the paper prints no scenes for Table 5): an obstacle close to
# the target (its surface 0.07 m from the target point,
# inside the repulsion range d_o = 0.15 m), the start of the paper's Table 3.
description: "Paper, Table 5 scene 7, constructed (obstacle beside the target)"
robot: irb120
start: {position: [0.0, 0.346, 0.46]}
goal: {position: [0.3, 0.2, 0.15]}
obstacles:
  - {center: [0.43, 0.2, 0.15], radius: 0.06}
# The paper keeps no clearance margin (the default is 5 mm; docs/planners.md, "Safety defaults").
planner: {clearance_margin_m: 0}
