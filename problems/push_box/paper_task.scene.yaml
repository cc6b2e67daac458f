# The scene of sec. 6.4 (fig. 13 a), for the push_box problems. Positions are relative to the
# arm's shoulder centre (frame: shoulder; axes of the base frame: x forward, y left, z up; m),
# so the same file serves COMAN and Centauro: only --robot changes.
frame: shoulder
initial_q:
  # hand raised above the table's right front corner, holding the thing
  coman_right_arm: [0.0, -0.11, -0.72, -1.94, -0.16, 0.06, -0.2]
  centauro_right_arm: [1.18, -0.22, -1.01, -2.17, -0.03, -0.28, 0.22]
obstacles:
  - name: table            # top face 0.22 m below the shoulder, front edge 0.12 m ahead
    shape: box
    size: [0.30, 0.50, 0.04]
    pose: {xyz: [0.27, 0.0, -0.24]}
  - name: trash-can        # on the ground under the table's front edge, to the right
    shape: cylinder
    radius: 0.10
    length: 0.30
    pose: {xyz: [0.10, -0.12, -0.60]}
objects:
  - name: box-a            # 6 × 6 × 10 cm boxes standing on the table; B 1 cm left of A
    shape: box
    size: [0.06, 0.06, 0.10]
    pose: {xyz: [0.24, -0.02, -0.17]}
  - name: box-b
    shape: box
    size: [0.06, 0.06, 0.10]
    pose: {xyz: [0.24, 0.05, -0.17]}
  - name: thing            # what the hand holds at the start: its pose is in the hand frame
    shape: sphere
    radius: 0.02
    pose: {xyz: [0.0, 0.0, 0.0]}
held: [thing]
named_poses:               # wrist-centre targets
  trash_drop:   {position: [0.06, -0.12, -0.33], f: [1, 0, 0], p: [0, 0, -1]}
  beside_torso: {position: [0.02, -0.06, -0.28], f: [1, 0, 0], p: [0, 1, 0]}
  above_table:  {position: [0.18, -0.10, -0.05], f: [1, 0, 0], p: [0, 1, 0]}
