# ABB IRB120 (3 kg / 0.58 m) in standard DH, the paper's Table 1.
# T(i-1,i) = Rotz(q_i + offset_i) * Transz(d_i) * Transx(a_i) * Rotx(alpha_i); metres.
# Speeds: ABB's product specification. Accelerations and capsule radii: docs/paper-notes.md.
name: irb120
joints:
  - {name: joint_1, d: 0.290, a: 0.00, alpha_deg: -90, offset_deg: 0,    limits_deg: [-165, 165], max_velocity_deg_s: 250, max_acceleration_deg_s2: 1000}
  - {name: joint_2, d: 0.000, a: 0.27, alpha_deg: 0,   offset_deg: -90,  limits_deg: [-110, 110], max_velocity_deg_s: 250, max_acceleration_deg_s2: 1000}
  - {name: joint_3, d: 0.000, a: 0.07, alpha_deg: -90, offset_deg: 0,    limits_deg: [-110, 70],  max_velocity_deg_s: 250, max_acceleration_deg_s2: 1000}
  - {name: joint_4, d: 0.302, a: 0.00, alpha_deg: 90,  offset_deg: 0,    limits_deg: [-160, 160], max_velocity_deg_s: 320, max_acceleration_deg_s2: 1500}
  - {name: joint_5, d: 0.000, a: 0.00, alpha_deg: -90, offset_deg: 0,    limits_deg: [-120, 120], max_velocity_deg_s: 320, max_acceleration_deg_s2: 1500}
  - {name: joint_6, d: 0.072, a: 0.00, alpha_deg: 0,   offset_deg: -180, limits_deg: [-400, 400], max_velocity_deg_s: 420, max_acceleration_deg_s2: 2000}
# The paper's three cylinders (Fig. 3) as capsules: a segment fixed in a DH frame and a radius.
capsules:
  - {name: upper_arm, frame: 2, from: [-0.27, 0, 0], to: [0, 0, 0],     radius: 0.065}
  - {name: forearm,   frame: 3, from: [0, 0, 0],     to: [0, 0, 0.302], radius: 0.055}
  - {name: wrist,     frame: 6, from: [0, 0, -0.072], to: [0, 0, 0],    radius: 0.045}
# Eq. (6): no self_collision list, so every pair of bodies (base column, capsules, tool) that is
# neither rigid nor joined is checked (docs/file-formats.md, "Self-collision").
# Fixed column from the floor to the shoulder axis; obstacles may not intersect it.
base_column: {from: [0, 0, 0], to: [0, 0, 0.29], radius: 0.09}
