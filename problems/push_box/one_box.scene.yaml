# push_box/one_box: the paper_task scene (README.md beside this file) with box A alone: nothing
# is in the way of the push, and the first plan works.
# Positions are relative to the arm's right shoulder centre S (frame: shoulder; axes of the
# base frame: x forward, y left, z up; metres), sized for COMAN; Centauro runs the same
# layout scaled by 1.5 about its own S. Only --robot changes.
frame: shoulder
scale:
  # the human arm: l_u + l_f 0.57 m, 1.52 x COMAN's
  human_right_arm: 1.5
  centauro_right_arm: 1.5
  # example-robot-data's human model (robots extra; l_u + l_f 0.563 m, 1.50 x COMAN's)
  human_model_right_arm: 1.5
  # PAL TALOS's right arm (robots extra; l_u + l_f 0.539 m, 1.43 x COMAN's): 1.6, so that its
  # 24 cm gripper goes under the table's edge at trash_drop (14 mm clear; 10 mm at 1.45)
  talos_right_arm: 1.6
  # the Franka Panda (robots extra; l_u + l_f 0.719 m, 1.91 x COMAN's)
  panda_arm: 1.9
offset:
  # the Panda: the layout 0.4 m higher after the scale (a cobot works around and above its
  # shoulder): the table's top 0.08 m above S, the can's top 0.07 m above its base's plane
  panda_arm: [0.0, 0.0, 0.4]
initial_q:
  # the human arm: COMAN's start wrist state (P_w x 1.5, O_w, θ_sw), by IK; 0.44 rad inside
  # every joint limit
  human_right_arm: [-0.125, -1.387, -0.062, -1.676, 0.165, 0.203, 0.094]
  # the hand 4 cm above the table's front right corner, palm down, holding the thing
  coman_right_arm: [0.609, -1.311, -0.780, -1.815, 0.184, 0.058, 0.198]
  centauro_right_arm: [-0.993, -2.267, 1.475, -1.365, -1.112, -0.354, 0.641]
  # the human model: COMAN's start wrist state (P_w x 1.5, O_w, θ_sw), by IK; 0.78 rad inside
  # every joint limit (its URDF has no collision geometry: only the objects are checked)
  human_model_right_arm: [-0.219, 1.371, -0.4, 1.651, 1.754, 0.187, -0.001]
  # TALOS: COMAN's start wrist state (P_w x 1.6, O_w, θ_sw), by IK; 0.55 rad inside every
  # joint limit, 15 mm clear
  talos_right_arm: [0.03, -1.39, -0.19, -1.576, 0.184, 0.187, 0.0]
  # the Panda: COMAN's start wrist state (P_w x 1.9 + the offset, O_w), by IK, θ_sw 75 deg
  # higher; 1.09 rad inside every joint limit, 22 mm clear
  panda_arm: [1.11, -0.396, -1.544, -1.491, 1.011, 2.667, 1.753]
  # Unitree G1's right arm (near-anthropomorphic; scale 1): paper_task's start, the same layout
  g1_right_arm: [-0.076, -1.39, -0.105, -0.114, -0.184, 0.114, 0.196]
obstacles:
  - name: table            # top face 0.17 m below S; front edge 0.20 m ahead of S
    shape: box
    size: [0.30, 0.60, 0.04]
    pose: {xyz: [0.35, 0.02, -0.19]}
  - name: trash-can        # on the floor under the table's front edge, to the right
    shape: cylinder
    radius: 0.08
    length: 0.20
    pose: {xyz: [0.16, -0.14, -0.45]}
objects:
  - name: box-a            # a 5 x 5 x 12 cm box standing on the table
    shape: box
    size: [0.05, 0.05, 0.12]
    pose: {xyz: [0.32, -0.05, -0.11]}
  - name: thing            # what the hand holds at the start: its pose is in the hand frame
    shape: sphere
    radius: 0.02
    pose: {xyz: [0.0, 0.0, 0.0]}
held: [thing]
named_poses:               # wrist-centre targets
  # A1: the wrist in front of the table edge and under its top, palm down over the can
  trash_drop:   {position: [0.08, -0.14, -0.26], f: [1, 0, 0], p: [0, 0, -1]}
  # A2: beside the torso on the right (type IV: approached as far as the hard path allows)
  beside_torso: {position: [0.04, -0.12, -0.24], f: [1, 0, 0], p: [0, 1, 0]}
  # A3 (and withdraw): the wrist 21 cm above the table, in front of the boxes
  above_table:  {position: [0.18, -0.12, 0.04], f: [1, 0, 0], p: [0, 1, 0]}
