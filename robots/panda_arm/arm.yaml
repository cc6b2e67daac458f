# a2ml-tamp arm descriptor, drafted by `a2ml-tamp setup` (format: README, 'Robot descriptors')
# note: arm class: near-anthropomorphic: W to axis 7 88.00 mm, elbow 3-4 82.50 mm, elbow 4-5 82.50 mm
# note: hand axes: finger_axis the flange normal (z of panda_link8), palm_axis its x (set after the draft, checked)
# note: hand size: length 0.13, depth 0.15 set after the draft, from the hand's hull: 0.081-0.173 m along f from the wrist centre, up to 0.146 m along p (axis 7 misses W by 88 mm); the draft's default depth (0.03) put the hand into a box it approached
# note: collision matrix: 27 pair(s) disabled, 22 checked (10000 sampled configurations, seed 0, contact below 10 mm)
name: panda_arm
description: Franka Emika Panda with its hand, example-robot-data's URDF (pip install a2ml-tamp[robots]); near-anthropomorphic (wrist axis 7 misses W by 88 mm, elbow offsets 82.5 mm); its collision meshes as convex hulls, the fingers locked
urdf: package://example-robot-data/robots/panda_description/urdf/panda.urdf  # relative to this file, or package:// / file://
base_frame: panda_link0  # every quantity is expressed in it
joints: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]  # shoulder (3), elbow, wrist (3), in chain order
hand:
  frame: panda_link8
  finger_axis: [0.0, 0.0, 1.0]  # f, hand frame
  palm_axis: [1.0, 0.0, 0.0]  # p: outward palm normal, ⟂ f
  length: 0.13  # [m] wrist centre to the palm's centre along f
  depth: 0.15  # [m] palm centre to the palm's surface along p
home: [0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785]  # start configuration [rad]: Franka's ready pose (set after the draft)
collision:
  mesh: convex  # meshes as their convex hulls (conservative) | exact
  exclude:  # [link, link, reason]: sampled self-collision matrix
    - [panda_link0, panda_link1, adjacent]
    - [panda_link1, panda_link2, adjacent]
    - [panda_link2, panda_link3, adjacent]
    - [panda_link3, panda_link4, adjacent]
    - [panda_link4, panda_link5, adjacent]
    - [panda_link5, panda_link6, adjacent]
    - [panda_link6, panda_hand, adjacent]
    - [panda_link6, panda_leftfinger, adjacent]
    - [panda_link6, panda_link7, adjacent]
    - [panda_link6, panda_rightfinger, adjacent]
    - [panda_link0, panda_link2, never]
    - [panda_link0, panda_link3, never]
    - [panda_link0, panda_link4, never]
    - [panda_link1, panda_link3, never]
    - [panda_link1, panda_link4, never]
    - [panda_link2, panda_link4, never]
    - [panda_link3, panda_link5, never]
    - [panda_link3, panda_link6, never]
    - [panda_link3, panda_link7, never]
    - [panda_link3, panda_hand, never]
    - [panda_link3, panda_leftfinger, never]
    - [panda_link3, panda_rightfinger, never]
    - [panda_link4, panda_link6, never]
    - [panda_link4, panda_link7, never]
    - [panda_link4, panda_hand, never]
    - [panda_link4, panda_leftfinger, never]
    - [panda_link4, panda_rightfinger, never]
