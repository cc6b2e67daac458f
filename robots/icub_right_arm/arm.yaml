# a2ml-tamp arm descriptor, drafted by `a2ml-tamp setup` (format: README, 'Robot descriptors')
# note: up: base_frame 'chest' is not z-up; its up is the URDF root's z, [0.0, 1.0, 0.0] in 'chest'
# note: arm class: anthropomorphic (axes meet)
# note: hand axes: finger_axis along the forearm, palm_axis towards the body at q = 0 (set after the draft, checked)
# note: collision matrix: 47 pair(s) disabled, 8 checked (10000 sampled configurations, seed 0, contact below 10 mm)
name: icub_right_arm
description: iCub, right arm of example-robot-data's whole-body URDF (pip install a2ml-tamp[robots]); anthropomorphic, its chest frame y-up (up:); its collision meshes as convex hulls, the other joints locked
urdf: package://example-robot-data/robots/icub_description/robots/icub.urdf  # relative to this file, or package:// / file://
base_frame: chest  # every quantity is expressed in it
up: [0.0, 1.0, 0.0]  # base_frame's up direction (the paper's z_b), when it is not z
joints: [r_shoulder_pitch, r_shoulder_roll, r_shoulder_yaw, r_elbow, r_wrist_prosup, r_wrist_pitch, r_wrist_yaw]  # shoulder (3), elbow, wrist (3), in chain order
hand:
  frame: r_hand
  finger_axis: [1.0, 0.0, 0.0]  # f, hand frame
  palm_axis: [0.0, 0.0, 1.0]  # p: outward palm normal, ⟂ f
home: [-0.7854, 1.4032, 0.5498, 0.973, 0.0, -0.48, 0.0]  # start configuration [rad]: the middle of the limits (set after the draft: 5 mm from the torso, the draft's 1.8 mm)
locked_joints:  # every other joint is locked: these at the value given, the rest at 0
  l_elbow: 0.0959931
collision:
  mesh: convex  # meshes as their convex hulls (conservative) | exact
  exclude:  # [link, link, reason]: sampled self-collision matrix
    - [chest, r_shoulder_1, adjacent]
    - [head, r_shoulder_1, adjacent]
    - [l_forearm, r_shoulder_1, adjacent]
    - [l_hand, r_shoulder_1, adjacent]
    - [l_shoulder_1, r_shoulder_1, adjacent]
    - [l_shoulder_2, r_shoulder_1, adjacent]
    - [l_upper_arm, r_shoulder_1, adjacent]
    - [neck_1, r_shoulder_1, adjacent]
    - [neck_2, r_shoulder_1, adjacent]
    - [r_shoulder_1, r_shoulder_2, adjacent]
    - [r_shoulder_2, r_upper_arm, adjacent]
    - [chest, r_shoulder_2, always]
    - [l_shoulder_1, r_shoulder_2, never]
    - [l_shoulder_1, r_upper_arm, never]
    - [l_shoulder_1, r_forearm, never]
    - [l_shoulder_1, r_hand, never]
    - [l_shoulder_2, r_shoulder_2, never]
    - [l_shoulder_2, r_upper_arm, never]
    - [l_shoulder_2, r_forearm, never]
    - [l_shoulder_2, r_hand, never]
    - [l_upper_arm, r_shoulder_2, never]
    - [l_upper_arm, r_upper_arm, never]
    - [l_upper_arm, r_forearm, never]
    - [l_forearm, r_shoulder_2, never]
    - [l_forearm, r_upper_arm, never]
    - [l_forearm, r_forearm, never]
    - [l_hand, r_shoulder_2, never]
    - [l_hand, r_upper_arm, never]
    - [l_hand, r_forearm, never]
    - [l_hand, r_hand, never]
    - [neck_1, r_shoulder_2, never]
    - [neck_1, r_upper_arm, never]
    - [neck_1, r_forearm, never]
    - [neck_1, r_hand, never]
    - [neck_2, r_shoulder_2, never]
    - [neck_2, r_upper_arm, never]
    - [neck_2, r_forearm, never]
    - [neck_2, r_hand, never]
    - [head, r_shoulder_2, never]
    - [head, r_upper_arm, never]
    - [r_shoulder_1, r_upper_arm, never]
    - [r_shoulder_1, r_forearm, never]
    - [r_shoulder_1, r_hand, never]
    - [r_shoulder_2, r_forearm, never]
    - [r_shoulder_2, r_hand, never]
    - [r_upper_arm, r_hand, never]
    - [r_forearm, r_hand, always]
