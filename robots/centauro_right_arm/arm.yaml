# a2ml-tamp arm descriptor (format: README, "Robot descriptors")
name: centauro_right_arm
description: Centauro, right arm (arm2, 7-DoF, IIT); 30° forward / 10° upward shoulder tilt, wrist z-y-z
urdf: centauro_right_arm.urdf
base_frame: torso_2
joints: [j_arm2_1, j_arm2_2, j_arm2_3, j_arm2_4, j_arm2_5, j_arm2_6, j_arm2_7]
hand:
  frame: ball2
  finger_axis: [0, 0, -1]
  palm_axis: [0, 1, 0]
  length: 0.174            # wrist centre to the palm centre along f [m]
  depth: 0.045             # palm centre to the palm surface along p [m]
home: [-0.3, -0.25, 0.0, -1.4, 0.0, -0.3, 0.0]
collision:
  # forearm, wrist and hand meet at the wrist's spherical joint; their capsules overlap there
  exclude: [[arm2_4, arm2_6], [arm2_4, arm2_7]]
