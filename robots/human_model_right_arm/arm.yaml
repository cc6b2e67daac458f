# a2ml-tamp arm descriptor, drafted by `a2ml-tamp setup` (format: README, 'Robot descriptors')
# note: up: base_frame 'middle_thorax' is y-up (the head is along +y, the arm hangs along -y at q = 0; the URDF root is y-up too, so the draft missed it): up set after the draft
# note: hand axes: finger_axis along the forearm; palm_axis forward at q = 0, the anatomical position (wrist Z +-90 deg is flexion about the lateral axis, wrist X +-45 deg deviation, forearm Y 0..pi pronation from supination): set after the draft, checked
# note: collision matrix: 0 pair(s) disabled, 0 checked (10000 sampled configurations, seed 0, contact below 10 mm)
# note: no collision geometry on the arm's links: obstacles and self-collisions are not checked
name: human_model_right_arm
description: human model of example-robot-data (pip install a2ml-tamp[robots]), right arm, clavicle locked; its URDF has no collision geometry
urdf: package://example-robot-data/robots/human_description/robots/human.urdf  # relative to this file, or package:// / file://
base_frame: middle_thorax  # every quantity is expressed in it
up: [0.0, 1.0, 0.0]  # base_frame's up direction (the paper's z_b), when it is not z
joints: [right_shoulder_Z, right_shoulder_X, right_shoulder_Y, right_elbow_Z, right_elbow_Y, right_wrist_Z, right_wrist_X]  # shoulder (3), elbow, wrist (3), in chain order
hand:
  frame: right_hand
  finger_axis: [0.0, -1.0, 0.0]  # f, hand frame
  palm_axis: [1.0, 0.0, 0.0]  # p: outward palm normal, ⟂ f
home: [0.0, 0.0, 0.0, 1.2, 0.0, 0.0, 0.0]  # start configuration [rad], inside the limits
