<?xml version="1.0"?>
<!-- A human-proportioned 7-DoF right arm, written for a2ml-tamp: upper arm 0.30 m,
     forearm 0.27 m (elbow to wrist centre), hand 0.09 m to the palm frame, no elbow
     offset, joint ranges from human ranges of motion. At q = 0 the arm hangs with the
     palm to the thigh (the descriptor's palm axis: y), the forearm mid-way between
     pronation and supination. Its wrist turns pronation (z), flexion (x: the axis across
     the palm) and deviation (y: the palm normal), COMAN's axes in the other order (z, y, x:
     RWrj1, the narrow one, about the palm normal) and unlike Centauro (z, y, z). The
     elbow stops 0.05 rad short of straight, so the arm triangle never degenerates.
     Mount: the torso at shoulder height (x forward, y left, z up). -->
<robot name="human_right_arm">
  <link name="torso">
    <inertial><origin xyz="0 0 -0.2"/><mass value="20.0"/>
      <inertia ixx="0.5" ixy="0" ixz="0" iyy="0.5" iyz="0" izz="0.2"/></inertial>
    <collision name="torso">
      <origin xyz="0 0 -0.22"/>
      <geometry><box size="0.22 0.26 0.50"/></geometry>
    </collision>
  </link>

  <joint name="shoulder_flexion" type="revolute">
    <parent link="torso"/><child link="shoulder_1"/>
    <origin xyz="0 -0.12 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.0" upper="1.0" velocity="3.0" effort="60"/>
  </joint>
  <link name="shoulder_1">
    <inertial><origin xyz="0 -0.04 0"/><mass value="0.5"/>
      <inertia ixx="0.0005" ixy="0" ixz="0" iyy="0.0005" iyz="0" izz="0.0005"/></inertial>
  </link>

  <joint name="shoulder_abduction" type="revolute">
    <parent link="shoulder_1"/><child link="shoulder_2"/>
    <origin xyz="0 -0.07 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2.6" upper="0.35" velocity="3.0" effort="60"/>
  </joint>
  <link name="shoulder_2">
    <inertial><origin xyz="0 0 -0.05"/><mass value="0.5"/>
      <inertia ixx="0.0005" ixy="0" ixz="0" iyy="0.0005" iyz="0" izz="0.0005"/></inertial>
  </link>

  <joint name="shoulder_rotation" type="revolute">
    <parent link="shoulder_2"/><child link="upper_arm"/>
    <origin xyz="0 0 -0.10" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.4" upper="1.3" velocity="3.5" effort="40"/>
  </joint>
  <link name="upper_arm">
    <inertial><origin xyz="0 0 -0.07"/><mass value="2.0"/>
      <inertia ixx="0.012" ixy="0" ixz="0" iyy="0.012" iyz="0" izz="0.002"/></inertial>
    <collision name="upper_arm">
      <origin xyz="0 0 -0.07"/>
      <geometry><cylinder radius="0.045" length="0.16"/></geometry>
    </collision>
    <collision_checking><capsule name="upper_arm"/></collision_checking>
  </link>

  <joint name="elbow_flexion" type="revolute">
    <parent link="upper_arm"/><child link="forearm"/>
    <origin xyz="0 0 -0.20" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.5" upper="-0.05" velocity="3.5" effort="40"/>
  </joint>
  <link name="forearm">
    <inertial><origin xyz="0 0 -0.12"/><mass value="1.2"/>
      <inertia ixx="0.006" ixy="0" ixz="0" iyy="0.006" iyz="0" izz="0.001"/></inertial>
    <collision name="forearm">
      <origin xyz="0 0 -0.14"/>
      <geometry><cylinder radius="0.038" length="0.18"/></geometry>
    </collision>
    <collision_checking><capsule name="forearm"/></collision_checking>
  </link>

  <joint name="forearm_pronation" type="revolute">
    <parent link="forearm"/><child link="forearm_distal"/>
    <origin xyz="0 0 -0.12" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.5" upper="1.4" velocity="4.0" effort="10"/>
  </joint>
  <link name="forearm_distal">
    <inertial><origin xyz="0 0 -0.07"/><mass value="0.4"/>
      <inertia ixx="0.0008" ixy="0" ixz="0" iyy="0.0008" iyz="0" izz="0.0002"/></inertial>
  </link>

  <!-- flexion (+, towards the palm) and extension about the axis across the palm -->
  <joint name="wrist_flexion" type="revolute">
    <parent link="forearm_distal"/><child link="wrist"/>
    <origin xyz="0 0 -0.15" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.2" upper="1.1" velocity="4.0" effort="8"/>
  </joint>
  <link name="wrist">
    <inertial><origin xyz="0 0 0"/><mass value="0.1"/>
      <inertia ixx="0.00005" ixy="0" ixz="0" iyy="0.00005" iyz="0" izz="0.00005"/></inertial>
  </link>

  <!-- deviation about the palm normal: ulnar (+, 34 deg) and radial (-, 20 deg) -->
  <joint name="wrist_deviation" type="revolute">
    <parent link="wrist"/><child link="hand"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.35" upper="0.6" velocity="4.0" effort="8"/>
  </joint>
  <link name="hand">
    <inertial><origin xyz="0 0 -0.07"/><mass value="0.45"/>
      <inertia ixx="0.0006" ixy="0" ixz="0" iyy="0.0006" iyz="0" izz="0.0002"/></inertial>
    <collision name="hand">
      <origin xyz="0 0 -0.075"/>
      <geometry><cylinder radius="0.035" length="0.08"/></geometry>
    </collision>
    <collision_checking><capsule name="hand"/></collision_checking>
  </link>

  <joint name="palm_joint" type="fixed">
    <parent link="hand"/><child link="palm"/>
    <origin xyz="0 0 -0.09" rpy="0 0 0"/>
  </joint>
  <link name="palm"/>
</robot>
