# a2ml-tamp arm descriptor (format: README, "Robot descriptors")
name: human_right_arm
description: human-proportioned right arm (0.30 / 0.27 / 0.09 m); shoulder y-x-z, wrist z-x-y, no elbow offset
urdf: human_right_arm.urdf
base_frame: torso
joints: [shoulder_flexion, shoulder_abduction, shoulder_rotation, elbow_flexion,
         forearm_pronation, wrist_flexion, wrist_deviation]
hand:
  frame: palm
  finger_axis: [0, 0, -1]
  palm_axis: [0, 1, 0]
  length: 0.09            # wrist centre to the palm centre along f [m]
  depth: 0.035             # palm centre to the palm surface along p [m] (the hand capsule)
home: [-0.3, -0.25, 0.0, -1.4, 0.0, 0.0, 0.0]
collision:
  # forearm and hand meet at the wrist's spherical joint; their capsules overlap there
  exclude: [[forearm, hand]]
