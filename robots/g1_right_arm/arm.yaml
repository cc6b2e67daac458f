# a2ml-tamp arm descriptor, drafted by `a2ml-tamp setup` (format: README, 'Robot descriptors')
# note: arm class: near-anthropomorphic: S to axis 1 8.08 mm, S to axis 2 9.97 mm, W to axis 6 23.00 mm, W to axis 7 23.00 mm, triangle tilt 1.89 mm, elbow 3-4 15.78 mm, elbow 4-5 10.00 mm
# note: hand axes: finger_axis along the forearm, palm_axis towards the body at q = 0 (set after the draft, checked)
# note: collision matrix: 43 pair(s) disabled, 48 checked (10000 sampled configurations, seed 0, contact below 10 mm)
name: g1_right_arm
description: Unitree G1 (29-DoF), right arm of example-robot-data's whole-body URDF (pip install a2ml-tamp[robots]); near-anthropomorphic (shoulder axes miss by 8-10 mm, wrist by 23 mm); its collision meshes as convex hulls, the other joints locked. Limitation - the URDF gives the right_rubber_hand link a visual mesh but no collision geometry, so the hand (about 10 cm past the wrist) is checked against neither obstacles nor the body (the arm up to the wrist is)
urdf: package://example-robot-data/robots/g1_description/urdf/g1_29dof_rev_1_0.urdf  # relative to this file, or package:// / file://
base_frame: torso_link  # every quantity is expressed in it
joints: [right_shoulder_pitch_joint, right_shoulder_roll_joint, right_shoulder_yaw_joint, right_elbow_joint, right_wrist_roll_joint, right_wrist_pitch_joint, right_wrist_yaw_joint]  # shoulder (3), elbow, wrist (3), in chain order
hand:
  frame: right_rubber_hand
  finger_axis: [1.0, 0.0, 0.0]  # f, hand frame
  palm_axis: [0.0, 1.0, 0.0]  # p: outward palm normal, ⟂ f
  length: 0.07  # [m] wrist centre to the palm's centre along f
  depth: 0.035  # [m] palm centre to the palm's surface along p
home: [-0.2094, -0.3316, 0.0, 0.5236, 0.0, 0.0, 0.0]  # start configuration [rad]: the middle of the limits (set after the draft: the arm away from the torso)
collision:
  mesh: convex  # meshes as their convex hulls (conservative) | exact
  exclude:  # [link, link, reason]: sampled self-collision matrix
    - [head_link, right_shoulder_pitch_link, adjacent]
    - [left_elbow_link, right_shoulder_pitch_link, adjacent]
    - [left_shoulder_pitch_link, right_shoulder_pitch_link, adjacent]
    - [left_shoulder_roll_link, right_shoulder_pitch_link, adjacent]
    - [left_shoulder_yaw_link, right_shoulder_pitch_link, adjacent]
    - [left_wrist_pitch_link, right_shoulder_pitch_link, adjacent]
    - [left_wrist_roll_link, right_shoulder_pitch_link, adjacent]
    - [left_wrist_yaw_link, right_shoulder_pitch_link, adjacent]
    - [logo_link, right_shoulder_pitch_link, adjacent]
    - [right_elbow_link, right_wrist_roll_link, adjacent]
    - [right_shoulder_pitch_link, right_shoulder_roll_link, adjacent]
    - [right_shoulder_roll_link, right_shoulder_yaw_link, adjacent]
    - [right_shoulder_yaw_link, right_elbow_link, adjacent]
    - [right_wrist_pitch_link, right_wrist_yaw_link, adjacent]
    - [right_wrist_roll_link, right_wrist_pitch_link, adjacent]
    - [torso_link, right_shoulder_pitch_link, adjacent]
    - [left_shoulder_pitch_link, right_shoulder_roll_link, never]
    - [left_shoulder_pitch_link, right_shoulder_yaw_link, never]
    - [left_shoulder_roll_link, right_shoulder_roll_link, never]
    - [left_shoulder_roll_link, right_shoulder_yaw_link, never]
    - [left_shoulder_yaw_link, right_shoulder_roll_link, never]
    - [left_shoulder_yaw_link, right_shoulder_yaw_link, never]
    - [left_elbow_link, right_shoulder_roll_link, never]
    - [left_elbow_link, right_shoulder_yaw_link, never]
    - [left_elbow_link, right_elbow_link, never]
    - [left_wrist_roll_link, right_shoulder_roll_link, never]
    - [left_wrist_roll_link, right_shoulder_yaw_link, never]
    - [left_wrist_roll_link, right_elbow_link, never]
    - [left_wrist_pitch_link, right_shoulder_roll_link, never]
    - [left_wrist_pitch_link, right_shoulder_yaw_link, never]
    - [left_wrist_pitch_link, right_elbow_link, never]
    - [left_wrist_yaw_link, right_shoulder_roll_link, never]
    - [left_wrist_yaw_link, right_shoulder_yaw_link, never]
    - [left_wrist_yaw_link, right_elbow_link, never]
    - [left_wrist_yaw_link, right_wrist_roll_link, never]
    - [right_shoulder_pitch_link, right_shoulder_yaw_link, never]
    - [right_shoulder_pitch_link, right_elbow_link, never]
    - [right_shoulder_pitch_link, right_wrist_roll_link, never]
    - [right_shoulder_roll_link, right_elbow_link, never]
    - [right_shoulder_roll_link, right_wrist_roll_link, never]
    - [right_shoulder_yaw_link, right_wrist_roll_link, never]
    - [right_elbow_link, right_wrist_pitch_link, always]
    - [right_elbow_link, right_wrist_yaw_link, never]
