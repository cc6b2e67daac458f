# a2ml-tamp arm descriptor, drafted by `a2ml-tamp setup` (format: README, 'Robot descriptors')
# note: hand axes: finger_axis guessed, palm_axis guessed; check both, then remove hand.axes_guessed
# note: collision matrix: 0 pair(s) disabled, 0 checked (10000 sampled configurations, seed 0, contact below 10 mm)
# note: no collision geometry on the arm's links: obstacles and self-collisions are not checked
name: simple_humanoid_right_arm
description: simple_humanoid of example-robot-data (pip install a2ml-tamp[robots]), right arm; its URDF has no collision geometry on the arm
urdf: package://example-robot-data/robots/simple_humanoid_description/urdf/simple_humanoid.urdf  # relative to this file, or package:// / file://
base_frame: torso  # every quantity is expressed in it
joints: [RARM_SHOULDER_P, RARM_SHOULDER_R, RARM_SHOULDER_Y, RARM_ELBOW, RARM_WRIST_Y, RARM_WRIST_P, RARM_WRIST_R]  # shoulder (3), elbow, wrist (3), in chain order
hand:
  frame: r_wrist
  finger_axis: [0.0, 0.0, -1.0]  # f, hand frame
  palm_axis: [0.0, 1.0, 0.0]  # p: outward palm normal, ⟂ f
  axes_guessed: true  # remove once the axes are checked
home: [0.0, 0.1087, 0.0, -1.2, 0.0, 0.0, 0.0]  # start configuration [rad], inside the limits
locked_joints:  # every other joint is locked: these at the value given, the rest at 0
  LARM_SHOULDER_R: 0.00872664625997
