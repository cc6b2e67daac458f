# a2ml-tamp arm descriptor (format: README, "Robot descriptors")
name: coman_right_arm
description: COMAN humanoid, right arm (IIT); shoulder y-x-z, wrist z-y-x, elbow offset 0.015 m
urdf: coman_right_arm.urdf
base_frame: DWYTorso
joints: [RShSag, RShLat, RShYaw, RElbj, RForearmPlate, RWrj1, RWrj2]
hand:
  frame: RSoftHand
  finger_axis: [0, 0, -1]   # f: out of the hand, along the forearm at q = 0
  palm_axis: [0, 1, 0]      # p: outward palm normal (the palm faces the body at q = 0)
  length: 0.07            # wrist centre to the palm centre along f [m]
  depth: 0.035            # palm centre to the palm surface along p [m] (the hand capsule)
home: [-0.3, -0.25, 0.0, -1.4, 0.0, 0.0, 0.0]
collision:
  # forearm and hand meet at the wrist's spherical joint; their capsules overlap there
  exclude: [[RElb, RWrMot3]]
