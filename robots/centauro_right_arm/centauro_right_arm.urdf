<?xml version="1.0"?>
<!-- Centauro right arm (arm2, 7-DoF), written for a2ml-tamp from the kinematic facts of
     IIT's iit-centauro-ros-pkg centauro.urdf @ e21c7b9 (joint origins, axes, limits).
     Arm only, from the shoulder mount torso_2 (x forward, y left, z up). The first joint
     carries the 30° forward / 10° upward shoulder tilt (rpy -10°, 0, +30°).
     Collision: capsules (URDF cylinders promoted by <collision_checking>), sized like the
     real links; a torso block on the mount for self-collision. -->
<robot name="centauro_right_arm">
  <link name="torso_2">
    <inertial><origin xyz="0 0 0"/><mass value="10.0"/>
      <inertia ixx="0.2" ixy="0" ixz="0" iyy="0.2" iyz="0" izz="0.1"/></inertial>
    <collision name="torso">
      <origin xyz="0.04 0 0.0"/>
      <geometry><box size="0.24 0.20 0.40"/></geometry>
    </collision>
  </link>

  <joint name="j_arm2_1" type="revolute">
    <parent link="torso_2"/><child link="arm2_1"/>
    <origin xyz="0.0457475 -0.169137 0.116626" rpy="-0.174533 0.0 0.5235988"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.3458" upper="1.6012" velocity="3.86" effort="147.0"/>
  </joint>
  <link name="arm2_1">
    <inertial><origin xyz="0 -0.04 0"/><mass value="1.5"/>
      <inertia ixx="0.003" ixy="0" ixz="0" iyy="0.003" iyz="0" izz="0.003"/></inertial>
  </link>

  <joint name="j_arm2_2" type="revolute">
    <parent link="arm2_1"/><child link="arm2_2"/>
    <origin xyz="-0.09015 -0.062 0.0" rpy="0.1745327 0.0 0.0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3.4258" upper="-0.0138" velocity="3.86" effort="147.0"/>
  </joint>
  <link name="arm2_2">
    <inertial><origin xyz="0.06 0 -0.05"/><mass value="1.5"/>
      <inertia ixx="0.003" ixy="0" ixz="0" iyy="0.003" iyz="0" izz="0.003"/></inertial>
  </link>

  <joint name="j_arm2_3" type="revolute">
    <parent link="arm2_2"/><child link="arm2_3"/>
    <origin xyz="0.09015 0.0 -0.21815" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.5614" upper="2.5606" velocity="6.06" effort="147.0"/>
  </joint>
  <link name="arm2_3">
    <inertial><origin xyz="0.02 0 0.05"/><mass value="2.0"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.003"/></inertial>
    <collision name="upper_arm">
      <origin xyz="0.02 0 0.06"/>
      <geometry><cylinder radius="0.06" length="0.20"/></geometry>
    </collision>
    <collision_checking><capsule name="upper_arm"/></collision_checking>
  </link>

  <joint name="j_arm2_4" type="revolute">
    <parent link="arm2_3"/><child link="arm2_4"/>
    <origin xyz="0.045 -0.05515 -0.074" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.4794" upper="0.2886" velocity="6.06" effort="147.0"/>
  </joint>
  <link name="arm2_4">
    <inertial><origin xyz="-0.01 0.055 -0.12"/><mass value="1.5"/>
      <inertia ixx="0.006" ixy="0" ixz="0" iyy="0.006" iyz="0" izz="0.002"/></inertial>
    <collision name="forearm">
      <origin xyz="-0.01 0.05515 -0.12"/>
      <geometry><cylinder radius="0.05" length="0.16"/></geometry>
    </collision>
    <collision_checking><capsule name="forearm"/></collision_checking>
  </link>

  <joint name="j_arm2_5" type="revolute">
    <parent link="arm2_4"/><child link="arm2_5"/>
    <origin xyz="-0.015 0.05515 -0.095" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.5394" upper="2.5546" velocity="11.72" effort="55.0"/>
  </joint>
  <link name="arm2_5">
    <inertial><origin xyz="0 0 -0.08"/><mass value="1.0"/>
      <inertia ixx="0.002" ixy="0" ixz="0" iyy="0.002" iyz="0" izz="0.001"/></inertial>
  </link>

  <joint name="j_arm2_6" type="revolute">
    <parent link="arm2_5"/><child link="arm2_6"/>
    <origin xyz="0.0 -0.049 -0.156" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.5154" upper="1.5156" velocity="11.72" effort="55.0"/>
  </joint>
  <link name="arm2_6">
    <inertial><origin xyz="0 0.049 -0.09"/><mass value="0.8"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.0005"/></inertial>
    <collision name="wrist">
      <origin xyz="0 0.049 -0.09"/>
      <geometry><cylinder radius="0.045" length="0.10"/></geometry>
    </collision>
    <collision_checking><capsule name="wrist"/></collision_checking>
  </link>

  <joint name="j_arm2_7" type="revolute">
    <parent link="arm2_6"/><child link="arm2_7"/>
    <origin xyz="0.0 0.049 -0.174" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.5554" upper="2.5686" velocity="20.35" effort="28.32"/>
  </joint>
  <link name="arm2_7">
    <inertial><origin xyz="0 0 -0.02"/><mass value="0.5"/>
      <inertia ixx="0.0005" ixy="0" ixz="0" iyy="0.0005" iyz="0" izz="0.0003"/></inertial>
    <collision name="hand">
      <origin xyz="0 0 0.0"/>
      <geometry><cylinder radius="0.045" length="0.10"/></geometry>
    </collision>
    <collision_checking><capsule name="hand"/></collision_checking>
  </link>

  <joint name="j_arm2_8" type="fixed">
    <parent link="arm2_7"/><child link="ball2"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="ball2"/>
  <joint name="j_ball2_tip" type="fixed">
    <parent link="ball2"/><child link="ball2_tip"/>
    <origin xyz="0 0 -0.07" rpy="0 0 0"/>
  </joint>
  <link name="ball2_tip"/>
</robot>
