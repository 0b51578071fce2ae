# A trap that traps (issue 17; docs/paper-notes.md, "The trap scene"): the paper's intent for
# Experiment II (Figs. 8-9), two spheres nearby between the start and the target, built so
# that it holds with our geometry. Classical APF stops in a local minimum 0.37-0.46 m from the
# target; the hybrid stops in one too, escapes by A* toward a virtual target and finishes with
# APF, in both variants (robust and paper). Constructed: a seeded search over two spheres between
# the flange's start and target (scripts/find-trap.py)
# kept a scene meeting all four conditions, unrounded (rounded to 0.01 m the paper variant runs
# out of its 500 iterations).
description: "Constructed trap: classical APF trapped, the hybrid escapes (Figs. 8-9's intent)"
robot: irb120
start: {position: [0.3, 0.3, 0.4]}
goal: {position: [0.3, -0.3, 0.4]}
obstacles:
  - {center: [0.39, -0.039, 0.419], radius: 0.061}
  - {center: [0.447, 0.038, 0.617], radius: 0.128}
# The paper keeps no clearance margin, and caps the iterations at 500.
planner: {clearance_margin_m: 0, max_iterations: 500}
