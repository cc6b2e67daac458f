# wave_and_point/two_visitors: Ada is shown the lift and the stairs, Bob is greeted and asked
# to wait. The lift is ahead-left and the arm points at it; the stairs are behind, to the left,
# where the right arm cannot point (point-at fails on the joint limits, the failure rule makes
# the stairs hidden, and the plan describes the way instead). Positions relative to the right
# shoulder centre S (frame: shoulder; x forward, y left, z up; metres), sized for COMAN.
frame: shoulder
scale:
  centauro_right_arm: 1.45
  # the Franka Panda (robots extra; l_u + l_f 0.719 m, 1.91 x COMAN's)
  panda_arm: 1.9
offset:
  # the Panda: the layout 0.35 m higher after the scale (a cobot works around and above its
  # shoulder): `rest` 0.26 m below S, 0.07 m above its base's plane
  panda_arm: [0.0, 0.0, 0.35]
initial_q:
  coman_right_arm: [0.107, -0.825, 1.144, -1.071, -1.333, 0.267, -0.198]
  centauro_right_arm: [0.234, -0.800, 1.181, -0.990, -0.332, 0.171, -1.458]
  # the Panda: COMAN's start wrist state (P_w x 1.9 + the offset, O_w), by IK, θ_sw 90 deg
  # higher; 0.40 rad inside every joint limit, 22 mm clear
  panda_arm: [-0.218, 1.187, -0.54, -2.674, 2.42, 2.336, 1.679]
objects:
  - name: lift             # ahead and to the left: 27 deg left of straight ahead
    shape: box
    size: [0.2, 0.2, 0.2]
    pose: {xyz: [3.0, 1.5, 0.0]}
  - name: stairs           # behind the robot, to its left
    shape: box
    size: [0.2, 0.2, 0.2]
    pose: {xyz: [-2.0, 2.0, 0.0]}
named_poses:
  wave_pose: {position: [0.05, -0.15, 0.10], f: [0, 0, 1], p: [1, 0, 0]}
  rest: {position: [0.04, -0.10, -0.32], f: [0, 0, -1], p: [0, 1, 0]}
