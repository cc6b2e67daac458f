# wave_and_point/one_visitor: the arm greets one visitor and points at the exit. No obstacles:
# only the robot's own body. Positions relative to the right shoulder centre S (frame:
# shoulder; x forward, y left, z up; metres), sized for COMAN (README.md beside this file).
frame: shoulder
scale:
  centauro_right_arm: 1.45
  # PAL TALOS's right arm (robots extra; l_u + l_f 0.539 m, 1.43 x COMAN's)
  talos_right_arm: 1.45
  # the Franka Panda (robots extra; l_u + l_f 0.719 m, 1.91 x COMAN's)
  panda_arm: 1.9
offset:
  # the Panda: the layout 0.35 m higher after the scale (a cobot works around and above its
  # shoulder): `rest` 0.26 m below S, 0.07 m above its base's plane
  panda_arm: [0.0, 0.0, 0.35]
initial_q:
  # the arm at rest by the thigh (the `rest` pose below), palm to the body
  coman_right_arm: [0.107, -0.825, 1.144, -1.071, -1.333, 0.267, -0.198]
  centauro_right_arm: [0.234, -0.800, 1.181, -0.990, -0.332, 0.171, -1.458]
  # TALOS: COMAN's start wrist state (P_w x 1.45, O_w), by IK, θ_sw 30 deg higher to keep
  # 0.69 rad inside every joint limit; 15 mm clear of the torso
  talos_right_arm: [0.267, -0.818, 1.495, -1.01, -1.789, -0.201, 0.012]
  # the Panda: COMAN's start wrist state (P_w x 1.9 + the offset, O_w), by IK, θ_sw 90 deg
  # higher; 0.40 rad inside every joint limit, 22 mm clear
  panda_arm: [-0.218, 1.187, -0.54, -2.674, 2.42, 2.336, 1.679]
objects:
  - name: exit             # ahead and to the right: 34 deg right of straight ahead
    shape: box
    size: [0.2, 0.2, 0.2]
    pose: {xyz: [3.0, -2.0, 0.0]}
named_poses:
  # the hand beside the head, fingers up, palm forward (raise-hand, wave)
  wave_pose: {position: [0.05, -0.15, 0.10], f: [0, 0, 1], p: [1, 0, 0]}
  # the hand hanging by the thigh, fingers down, palm to the body (lower-hand, start)
  rest: {position: [0.04, -0.10, -0.32], f: [0, 0, -1], p: [0, 1, 0]}
