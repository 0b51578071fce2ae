# What URDF does not hold for robots/irb120.urdf (read because it sits beside it, named
# irb120.collision.yaml; see docs/file-formats.md, "URDF robots"). The capsules and the base
# column come from the URDF's <collision> cylinders.
# Accelerations: docs/paper-notes.md ("Joint acceleration limits"), as robots/irb120.yaml.
max_acceleration_deg_s2: [1000, 1000, 1000, 1500, 1500, 2000]
# Eq. (6): no self_collision list, so every pair of bodies that is neither rigid nor joined is
# checked, as for robots/irb120.yaml.
