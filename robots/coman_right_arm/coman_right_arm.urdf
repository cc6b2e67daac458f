<?xml version="1.0"?>
<!-- COMAN right arm, written for a2ml-tamp from the kinematic facts of IIT's
     iit-coman-ros-pkg coman.urdf @ 4ed4136 (joint origins, axes, limits).
     Arm only, from the shoulder mount DWYTorso (x forward, y left, z up).
     Collision: capsules (URDF cylinders promoted by <collision_checking>), sized like
     the real links; a torso block on the mount for self-collision.
     The source file says its velocity limits are fake; they are kept as given. -->
<robot name="coman_right_arm">
  <link name="DWYTorso">
    <inertial><origin xyz="0 0 0.1"/><mass value="4.0"/>
      <inertia ixx="0.04" ixy="0" ixz="0" iyy="0.04" iyz="0" izz="0.03"/></inertial>
    <collision name="torso">
      <origin xyz="-0.015 0 0.03"/>
      <geometry><box size="0.15 0.17 0.30"/></geometry>
    </collision>
  </link>

  <joint name="RShSag" type="revolute">
    <parent link="DWYTorso"/><child link="RShp"/>
    <origin xyz="-0.014976504 -0.0825 0.15770847" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.4034" upper="1.6581" velocity="4.0" effort="50"/>
  </joint>
  <link name="RShp">
    <inertial><origin xyz="0 -0.04 0"/><mass value="0.5"/>
      <inertia ixx="0.0004" ixy="0" ixz="0" iyy="0.0004" iyz="0" izz="0.0004"/></inertial>
  </link>

  <joint name="RShLat" type="revolute">
    <parent link="RShp"/><child link="RShr"/>
    <origin xyz="0.0 -0.0733 0.0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2.094" upper="0.31415" velocity="4.0" effort="50"/>
  </joint>
  <link name="RShr">
    <inertial><origin xyz="0 0 -0.02"/><mass value="0.5"/>
      <inertia ixx="0.0004" ixy="0" ixz="0" iyy="0.0004" iyz="0" izz="0.0004"/></inertial>
  </link>

  <joint name="RShYaw" type="revolute">
    <parent link="RShr"/><child link="RShy"/>
    <origin xyz="0.0 0.0 -0.04480847" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.5708" upper="1.5708" velocity="4.0" effort="50"/>
  </joint>
  <link name="RShy">
    <inertial><origin xyz="0 0 -0.07"/><mass value="1.0"/>
      <inertia ixx="0.002" ixy="0" ixz="0" iyy="0.002" iyz="0" izz="0.0008"/></inertial>
    <collision name="upper_arm">
      <origin xyz="0.004 0 -0.065"/>
      <geometry><cylinder radius="0.04" length="0.10"/></geometry>
    </collision>
    <collision_checking><capsule name="upper_arm"/></collision_checking>
  </link>

  <joint name="RElbj" type="revolute">
    <parent link="RShy"/><child link="RElb"/>
    <origin xyz="0.015 0.0 -0.13519153" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.3562" upper="0.0" velocity="4.0" effort="50"/>
  </joint>
  <link name="RElb">
    <inertial><origin xyz="-0.015 0 -0.09"/><mass value="0.8"/>
      <inertia ixx="0.0015" ixy="0" ixz="0" iyy="0.0015" iyz="0" izz="0.0005"/></inertial>
    <collision name="forearm">
      <origin xyz="-0.015 0 -0.10"/>
      <geometry><cylinder radius="0.035" length="0.12"/></geometry>
    </collision>
    <collision_checking><capsule name="forearm"/></collision_checking>
  </link>

  <joint name="RForearmPlate" type="revolute">
    <parent link="RElb"/><child link="RForearm"/>
    <origin xyz="-0.015 0.0 -0.1078" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.5708" upper="1.5708" velocity="4.0" effort="5"/>
  </joint>
  <link name="RForearm">
    <inertial><origin xyz="0 0 -0.04"/><mass value="0.3"/>
      <inertia ixx="0.0002" ixy="0" ixz="0" iyy="0.0002" iyz="0" izz="0.0001"/></inertial>
  </link>

  <joint name="RWrj1" type="revolute">
    <parent link="RForearm"/><child link="RWrMot2"/>
    <origin xyz="0 0 -0.08688" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.524" upper="0.524" velocity="4.0" effort="5"/>
  </joint>
  <link name="RWrMot2">
    <inertial><origin xyz="0 0 0"/><mass value="0.1"/>
      <inertia ixx="0.00005" ixy="0" ixz="0" iyy="0.00005" iyz="0" izz="0.00005"/></inertial>
  </link>

  <joint name="RWrj2" type="revolute">
    <parent link="RWrMot2"/><child link="RWrMot3"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.395" upper="0.785375" velocity="4.0" effort="5"/>
  </joint>
  <link name="RWrMot3">
    <inertial><origin xyz="0 0 -0.06"/><mass value="0.4"/>
      <inertia ixx="0.0004" ixy="0" ixz="0" iyy="0.0004" iyz="0" izz="0.0002"/></inertial>
    <collision name="hand">
      <origin xyz="0 0 -0.10"/>
      <geometry><cylinder radius="0.035" length="0.10"/></geometry>
    </collision>
    <collision_checking><capsule name="hand"/></collision_checking>
  </link>

  <joint name="r_handj" type="fixed">
    <parent link="RWrMot3"/><child link="RSoftHand"/>
    <origin xyz="0 0 -0.07" rpy="0 0 0"/>
  </joint>
  <link name="RSoftHand"/>

</robot>
