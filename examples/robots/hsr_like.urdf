<?xml version="1.0"?>
<!-- rhap example: an HSR-like kinematic tree built from the DH table and offsets of the authors'
     GPMP2 HSR model (reference §1.4), not from Toyota's URDF. The planar base (x, y, θ) is added
     under base_link by hsr_like_spheres.yaml. Each DH row T_i = Rz(θ_i)·Tz(d_i)·Tx(a_i)·Rx(α_i)
     is a revolute joint about z ("*_rot" link) followed by a fixed joint with xyz = (a_i, 0, d_i)
     and rpy = (α_i, 0, 0), so the "*_link" frames are the DH link frames of rhap::robot::hsr().
     Limits are the real HSR's position limits and the planner's velocity limits.
     The <collision> shapes (boxes, cylinders, a sphere and an STL mesh of the two fingers) are a
     rough HSR-sized body, inside the hand-written spheres of hsr_like_spheres.yaml, for
     `rhap robot spherize` (docs/robots.md); the planner itself only reads spheres. -->
<robot name="hsr_like">
  <link name="base_link">
    <collision>  <!-- the round base -->
      <origin xyz="0 0 0.15" rpy="0 0 0"/>
      <geometry><cylinder radius="0.2" length="0.3"/></geometry>
    </collision>
    <collision>  <!-- the body column behind the lift -->
      <origin xyz="-0.07 0 0.54" rpy="0 0 0"/>
      <geometry><box size="0.22 0.26 0.48"/></geometry>
    </collision>
  </link>
  <link name="torso_link">
    <collision>  <!-- the lifting torso -->
      <origin xyz="0 0 0.2" rpy="0 0 0"/>
      <geometry><box size="0.14 0.14 0.34"/></geometry>
    </collision>
    <collision>  <!-- the head -->
      <origin xyz="-0.04 0 0.53" rpy="0 0 0"/>
      <geometry><sphere radius="0.13"/></geometry>
    </collision>
  </link>
  <link name="arm_flex_rot"/>
  <link name="arm_flex_link">
    <collision>  <!-- the upper arm, along z to the roll joint -->
      <origin xyz="0 0 0.15" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.3"/></geometry>
    </collision>
  </link>
  <link name="arm_roll_rot"/>
  <link name="arm_roll_link">
    <collision>  <!-- the forearm end and the wrist housing -->
      <origin xyz="0.01 -0.035 0" rpy="0 0 0"/>
      <geometry><box size="0.09 0.16 0.09"/></geometry>
    </collision>
  </link>
  <link name="wrist_flex_rot"/>
  <link name="wrist_flex_link"/>
  <link name="wrist_roll_rot"/>
  <link name="wrist_roll_link">
    <collision>  <!-- the palm -->
      <origin xyz="-0.01 0 0.08" rpy="0 0 0"/>
      <geometry><box size="0.08 0.12 0.1"/></geometry>
    </collision>
    <collision>  <!-- the two fingers, a binary STL mesh -->
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/hsr_like_fingers.stl"/></geometry>
    </collision>
  </link>

  <!-- base_T_torso = Tz(0.34), then the vertical lift -->
  <joint name="arm_lift_joint" type="prismatic">
    <parent link="base_link"/>
    <child link="torso_link"/>
    <origin xyz="0 0 0.34" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="0.69" effort="100" velocity="0.1"/>
  </joint>

  <!-- torso_T_arm = ((0.141, 0.078, 0), Rx(1.57)); DH row 0: a 0, d 0, α −1.57 -->
  <joint name="arm_flex_joint" type="revolute">
    <parent link="torso_link"/>
    <child link="arm_flex_rot"/>
    <origin xyz="0.141 0.078 0" rpy="1.57 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.62" upper="0" effort="100" velocity="0.3"/>
  </joint>
  <joint name="arm_flex_dh" type="fixed">
    <parent link="arm_flex_rot"/>
    <child link="arm_flex_link"/>
    <origin xyz="0 0 0" rpy="-1.57 0 0"/>
  </joint>

  <!-- DH row 1: a 0.005, d 0.345, α 1.57 -->
  <joint name="arm_roll_joint" type="revolute">
    <parent link="arm_flex_link"/>
    <child link="arm_roll_rot"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.09" upper="3.84" effort="100" velocity="1.0"/>
  </joint>
  <joint name="arm_roll_dh" type="fixed">
    <parent link="arm_roll_rot"/>
    <child link="arm_roll_link"/>
    <origin xyz="0.005 0 0.345" rpy="1.57 0 0"/>
  </joint>

  <!-- DH row 2: a 0, d 0, α −1.57 -->
  <joint name="wrist_flex_joint" type="revolute">
    <parent link="arm_roll_link"/>
    <child link="wrist_flex_rot"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.92" upper="1.22" effort="100" velocity="1.0"/>
  </joint>
  <joint name="wrist_flex_dh" type="fixed">
    <parent link="wrist_flex_rot"/>
    <child link="wrist_flex_link"/>
    <origin xyz="0 0 0" rpy="-1.57 0 0"/>
  </joint>

  <!-- DH row 3: identity -->
  <joint name="wrist_roll_joint" type="revolute">
    <parent link="wrist_flex_link"/>
    <child link="wrist_roll_rot"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.92" upper="3.67" effort="100" velocity="1.0"/>
  </joint>
  <joint name="wrist_roll_dh" type="fixed">
    <parent link="wrist_roll_rot"/>
    <child link="wrist_roll_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
</robot>
