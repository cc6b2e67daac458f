# shelf_pick_place/cup_to_shelf: the cup goes from table-left to the low shelf board (free).
# The layout and the reasons for it are in README.md beside this file. Positions are relative
# to the right shoulder centre S (frame: shoulder; x forward, y left, z up; metres), sized for
# COMAN; Centauro runs the layout scaled by 1.5 about its own S.
frame: shoulder
scale:
  # the human arm: l_u + l_f 0.57 m, 1.52 x COMAN's
  human_right_arm: 1.5
  centauro_right_arm: 1.5
  # example-robot-data's human model (robots extra; l_u + l_f 0.563 m, 1.50 x COMAN's)
  human_model_right_arm: 1.5
initial_q:
  # the human arm: COMAN's start wrist state (P_w x 1.5, O_w), by IK, θ_sw 0.15 rad lower to
  # keep 0.26 rad inside every joint limit (shoulder rotation, pronation)
  human_right_arm: [0.124, -0.696, 1.001, -0.955, -1.138, -0.157, 0.338]
  # the arm at `home`: hanging by the thigh, fingers down, palm to the body
  coman_right_arm: [0.107, -0.825, 1.144, -1.071, -1.333, 0.267, -0.198]
  centauro_right_arm: [0.234, -0.800, 1.181, -0.990, -0.332, 0.171, -1.458]
  # the human model: COMAN's start wrist state (P_w x 1.5, O_w, θ_sw), by IK; 0.53 rad inside
  # every joint limit (its URDF has no collision geometry: only the objects are checked)
  human_model_right_arm: [-0.053, 0.737, 1.182, 0.904, 0.287, -0.123, -0.252]
obstacles:
  - name: table              # top face 0.22 m below S, front edge 0.15 m ahead, y from -0.10 to 0.30
    shape: box
    size: [0.30, 0.40, 0.04]
    pose: {xyz: [0.30, 0.10, -0.24]}
  - name: shelf-board-low    # a shelf right of the table: boards 0.16 deep, 0.18 wide
    shape: box
    size: [0.16, 0.18, 0.02]
    pose: {xyz: [0.26, -0.23, -0.13]}
  - name: shelf-board-high   # 0.24 above the low one: out of COMAN's reach with an item
    shape: box
    size: [0.16, 0.18, 0.02]
    pose: {xyz: [0.26, -0.23, 0.11]}
  - name: shelf-wall-right
    shape: box
    size: [0.16, 0.02, 0.60]
    pose: {xyz: [0.26, -0.33, -0.18]}
objects:
  # places: thin regions on a surface (top(place) is where an item stands)
  - {name: table-left,  shape: box, size: [0.06, 0.06, 0.004], pose: {xyz: [0.24, 0.16, -0.218]}}
  - {name: table-right, shape: box, size: [0.06, 0.06, 0.004], pose: {xyz: [0.24, 0.0, -0.218]}}
  - {name: shelf-low,   shape: box, size: [0.06, 0.06, 0.004], pose: {xyz: [0.24, -0.18, -0.118]}}
  - {name: shelf-high,  shape: box, size: [0.06, 0.06, 0.004], pose: {xyz: [0.24, -0.18, 0.122]}}
  # the item: 5 cm wide, 8 cm tall, standing on its place
  - {name: cup, shape: cylinder, radius: 0.025, length: 0.08, pose: {xyz: [0.24, 0.16, -0.176]}}
named_poses:
  home: {position: [0.04, -0.10, -0.32], f: [0, 0, -1], p: [0, 1, 0]}
