# The paper's Experiment II (Table 3), two obstacles nearby; classical APF is trapped (Fig. 8),
# the modified APF with A* escapes (Fig. 9). Obstacle z read as 0.4 m: the printed 4 m is out of
# reach (z max 0.942 m); with 0.4 the straight joint motion collides, the trap the paper describes.
# See docs/paper-notes.md; the printed version is paper-experiment-2-printed.yaml.
description: "Paper, Experiment II (Table 3; obstacle z = 0.4 m)"
robot: irb120
start: {position: [0.0, 0.346, 0.46]}
goal: {position: [0.09, -0.335, 0.297]}
obstacles:
  - {center: [0.38, 0.2, 0.4], radius: 0.10}
  - {center: [0.4, -0.2, 0.4], radius: 0.13}
# The paper keeps no clearance margin (the default is 5 mm; docs/planners.md, "Safety defaults").
planner: {clearance_margin_m: 0}
