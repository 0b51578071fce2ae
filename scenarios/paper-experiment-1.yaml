# The paper's Experiment I (Table 3), two obstacles far apart; classical APF is not trapped (Fig. 7).
# Target read as (0.09, -0.335, 0.297): the printed +0.335 lies 0.19 m from the start and is
# reached by a straight motion, which contradicts Table 4's 1.363 m path. See docs/paper-notes.md;
# the printed version is paper-experiment-1-printed.yaml.
description: "Paper, Experiment I (Table 3; target y sign corrected)"
robot: irb120
start: {position: [0.0, 0.346, 0.46]}
goal: {position: [0.09, -0.335, 0.297]}
obstacles:
  - {center: [0.35, 0.3, 0.35], radius: 0.10}
  - {center: [0.45, -0.3, 0.25], radius: 0.13}
# The paper keeps no clearance margin (the default is 5 mm; docs/planners.md, "Safety defaults").
planner: {clearance_margin_m: 0}
