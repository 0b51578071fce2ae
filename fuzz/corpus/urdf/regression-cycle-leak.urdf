<?xml version="1.0"?>
<!-- ABB IRB120 (3 kg / 0.58 m), the same robot as robots/irb120.yaml and the built-in irb120:
     the paper's Table 1 DH model written as URDF joint origins. Speeds: ABB's product
     specification. Accelerations and self-collision pairs: robots/irb120.collision.yaml.

     Link i's frame is DH frame i moved back along its x by a_i onto joint i's axis (its rotation
     is DH frame i's), so joint i's origin is Transx(a_(i-1)) Transz(d_i) Rotz(offset_i) Rotx(alpha_i):
     xyz = (a_(i-1), 0, d_i), rpy = (alpha_i, 0, offset_i), and the DH rotation Rotz(q_i) before
     Rotx(alpha_i) is the rotation about axis (0, sin alpha_i, cos alpha_i) after it. With a6 = 0,
     link_6 is the flange (DH frame 6); tool0 is fixed on it. The capsules of the paper's three
     cylinders (Fig. 3) are the <collision> cylinders, in these link frames. -->
<robot name="irb120">
  <!-- The base column from the floor to the shoulder axis (d1). -->
  <link name="base_link">
    <collision name="base">
      <origin xyz="0 0 0.145" rpy="0 0 0"/>
      <geometry><cylinder radius="0.09" length="0.29"/></geometry>
    </collision>
  </link>
  <link name="link_1">
  </link>
  <joint name="joint_1" type="revolute">
    <parent link="base_link"/>
    <child link="link_1"/>
    <origin xyz="0 0 0.29" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-2.8797932657906435" upper="2.8797932657906435" velocity="4.363323129985824" effort="0"/>
  </joint>
  <link name="link_2">
    <collision name="upper_arm">
      <origin xyz="0.135 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.065" length="0.27"/></geometry>
 0  </collision>
  </link>
  <joint name="joint_2" type="revolute">
    <parent link="link_1"/>
    <child link="link_2"/>
    <origin xyz="0 0 0" rpy="0 0 -1.5707963267948966"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.9198621771937625" upper="1.9198621771937625" velocity="4.363323129985824" effort="0"/>
  </joint>
  <link name="link_3">
    <collision name="forearm">
      <origin xyz="0.07 0 0.151" rpy="0 0 0"/>
      <geometry><cylinder radius="0.055" length="0.302"/></geometry>
    </collision>
  </link>
  <joint name="joint_3" type="revolute">
    <parent link="link_2"/>
    <child link="link_3"/>
    <origin xyz="0.27 0 0" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-1.9198621771937625" upper="1.2217304763960306" velocity="4.363323129985824" effort="0"/>
  </joint>
  <link name="link_4">
  </link>
  <joint name="joint_4" type="revolute">
    <parent link="link_4"/>
    <child link="link_4"/>
    <origin xyz="0.07 0 0.302" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.792526803190927" upper="2.792526803190927" velocity="5.585053606381854" effort="0"/>
  </joint>
  <link name="link_5">
  </link>
  <joint name="joint_5" type="revolute">
    <parent link="link_4"/>
    <child link="link_5"/>
    <origin xyz="0 0 0" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-2.0943951023931953" upper="2.0943951023931953" velocity="5.585053606381854" effort="0"/>
  </joint>
  <link name="link_6">
    <collision name="wrist">
      <origin xyz="0 0 -0.036" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.072"/></geometry>
    </collision>
  </link>
  <joint name="joint_6" type="revolute">
    <parent link="link_5"/>
    <child link="link_6"/>
    <origin xyz="0 0 0.072" rpy="0 0 -3.141592653589793"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.981317007977318" upper="6.981317007977318" velocity="7.3303828583761845" effort="0"/>
  </joint>
  <link name="tool0"/>
  <joint name="joint_6-tool0" type="fixed">
    <parent link="link_6"/>
    <child link="tool0"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
</robot>
