"""Scene files: the format of the brief, round trips, and a located error for every bad field."""

from __future__ import annotations

import json
import math
import textwrap

import numpy as np
import pytest

from a2ml_tamp.errors import A2mlError, InputError, UnknownNameError
from a2ml_tamp.scene import (
    Box,
    Capsule,
    Cylinder,
    NamedPose,
    Obstacle,
    Pose,
    Scene,
    SceneObject,
    Sphere,
    load_scene,
    scene_from_data,
    scene_from_text,
)

EXAMPLE = textwrap.dedent(
    """\
    robot: coman_right_arm
    initial_q: [-0.3, -0.25, 0.0, -1.4, 0.0, 0.0, 0.0]
    obstacles:
      - name: table
        shape: box
        size: [0.6, 1.0, 0.04]
        pose: {xyz: [0.45, 0.0, -0.35], rpy: [0, 0, 0]}
      - {name: column, shape: cylinder, radius: 0.03, length: 1.2, pose: {xyz: [0.37, 0.05, -0.4]}}
      - name: ball
        shape: sphere
        radius: 0.05
        pose: {xyz: [0.3, -0.3, 0.1], quat_xyzw: [0, 0, 0, 1]}
      - {name: bar, shape: capsule, radius: 0.005, length: 0.4, pose: {rpy: [1.5707963, 0, 0]}}
    objects:
      - {name: box_a, shape: box, size: [0.06, 0.06, 0.08], pose: {xyz: [0.35, 0.05, -0.29]}}
    named_poses:
      above_table: {position: [0.3, -0.1, 0.0], f: [1, 0, 0], p: [0, 1, 0]}
      turned: {position: [0.3, -0.1, 0.1], rpy: [0, 0, 1.5707963267948966]}
      quat: {position: [0, 0, 0], quat_xyzw: [0, 0, 0.7071067811865476, 0.7071067811865476]}
    """
)


def _write(tmp_path, text: str, name: str = "scene.yaml"):
    path = tmp_path / name
    path.write_text(text)
    return path


def test_the_example_loads_with_every_field(tmp_path):
    scene = load_scene(_write(tmp_path, EXAMPLE))
    assert scene.robot == "coman_right_arm"
    assert scene.initial_q == (-0.3, -0.25, 0.0, -1.4, 0.0, 0.0, 0.0)
    assert [o.name for o in scene.obstacles] == ["table", "column", "ball", "bar"]
    table, column, ball, bar = scene.obstacles
    assert table.shape == Box((0.6, 1.0, 0.04))
    assert table.pose == Pose((0.45, 0.0, -0.35))
    assert column.shape == Cylinder(0.03, 1.2)
    assert ball.shape == Sphere(0.05)
    assert bar.shape == Capsule(0.005, 0.4)
    # roll of +90° turns the capsule's axis (local z) onto −y
    np.testing.assert_allclose(bar.pose.rotation @ [0, 0, 1], [0, -1, 0], atol=1e-7)
    (box_a,) = scene.objects
    assert isinstance(box_a, SceneObject) and box_a.shape.size == (0.06, 0.06, 0.08)
    above, turned, quat = scene.named_poses
    assert above == NamedPose("above_table", (0.3, -0.1, 0.0), (1.0, 0.0, 0.0), (0.0, 1.0, 0.0))
    # yaw +90°: f = R x̂ = ŷ, p = R ŷ = −x̂; the quaternion form says the same
    for pose in (turned, quat):
        np.testing.assert_allclose(pose.f, [0, 1, 0], atol=1e-15)
        np.testing.assert_allclose(pose.p, [-1, 0, 0], atol=1e-15)
        np.testing.assert_allclose(pose.rotation[:, 2], [0, 0, 1], atol=1e-15)
    assert scene.named_pose("turned") is turned
    assert scene.body("column") is column and scene.object("box_a") is box_a


def test_json_reads_like_yaml(tmp_path):
    from_yaml = load_scene(_write(tmp_path, EXAMPLE))
    from_json = load_scene(_write(tmp_path, json.dumps(from_yaml.to_data()), "scene.json"))
    assert from_json == from_yaml


def test_to_data_round_trips_exactly():
    scene = scene_from_text(EXAMPLE)
    data = scene.to_data()
    again = scene_from_data(json.loads(json.dumps(data)))
    assert again == scene
    assert again.to_data() == data
    assert data["obstacles"][0] == {
        "name": "table",
        "shape": "box",
        "size": [0.6, 1.0, 0.04],
        "pose": {"xyz": [0.45, 0.0, -0.35], "quat_xyzw": [0.0, 0.0, 0.0, 1.0]},
    }
    assert data["obstacles"][1]["radius"] == 0.03 and data["obstacles"][1]["length"] == 1.2


def test_an_empty_file_is_an_empty_scene(tmp_path):
    scene = load_scene(_write(tmp_path, ""))
    assert scene == Scene() and scene.names == ()


def test_with_object_pose_returns_a_new_scene():
    scene = scene_from_text(EXAMPLE)
    moved = scene.with_object_pose("box_a", Pose((0.4, 0.0, -0.29)))
    assert moved.object("box_a").pose.position == (0.4, 0.0, -0.29)
    assert scene.object("box_a").pose.position == (0.35, 0.05, -0.29)
    assert moved.obstacles == scene.obstacles
    with pytest.raises(A2mlError, match="fixed"):
        scene.with_object_pose("table", Pose())
    with pytest.raises(UnknownNameError, match="box_a"):
        scene.with_object_pose("box_b", Pose())


def test_a_near_unit_quaternion_is_normalised():
    scene = scene_from_data(
        {"obstacles": [{"name": "b", "shape": "sphere", "radius": 0.1,
                        "pose": {"quat_xyzw": [0, 0, 0, 1.0000005]}}]}
    )  # fmt: skip
    assert scene.obstacles[0].pose.quat_xyzw == (0.0, 0.0, 0.0, 1.0)


# ---------------------------------------------------------------------- located errors
BAD = [
    # (what, file text, field path, line, message fragment)
    ("unknown shape", "obstacles:\n  - {name: a, shape: cone, radius: 1}\n",
     "obstacles[0].shape", 2, "unknown shape 'cone'"),
    ("short vector", "obstacles:\n  - name: a\n    shape: box\n    size: [0.1, 0.2]\n",
     "obstacles[0].size", 4, "list of 3"),
    ("zero box size", "obstacles:\n  - name: a\n    shape: box\n    size: [0.1, 0.0, 0.2]\n",
     "obstacles[0].size", 4, "positive"),
    ("negative radius", "obstacles:\n  - {name: a, shape: sphere, radius: 0.1}\n"
     "  - {name: b, shape: cylinder, radius: -0.01, length: 1}\n",
     "obstacles[1].radius", 3, "must be > 0"),
    ("missing length", "objects:\n  - {name: a, shape: capsule, radius: 0.1}\n",
     "objects[0]", 2, "missing field 'length'"),
    ("non-unit quaternion", "obstacles:\n  - name: a\n    shape: sphere\n    radius: 0.1\n"
     "    pose:\n      quat_xyzw: [0, 0, 0, 2]\n",
     "obstacles[0].pose.quat_xyzw", 6, "unit norm"),
    ("short quaternion", "obstacles:\n  - name: a\n    shape: sphere\n    radius: 0.1\n"
     "    pose: {quat_xyzw: [0, 0, 1]}\n",
     "obstacles[0].pose.quat_xyzw", 5, "list of 4"),
    ("rpy and quaternion", "obstacles:\n  - name: a\n    shape: sphere\n    radius: 0.1\n"
     "    pose: {rpy: [0, 0, 0], quat_xyzw: [0, 0, 0, 1]}\n",
     "obstacles[0].pose.quat_xyzw", 5, "one orientation"),
    ("duplicate names", "obstacles:\n  - {name: a, shape: sphere, radius: 0.1}\n"
     "objects:\n  - {name: a, shape: sphere, radius: 0.1}\n",
     "objects[0].name", 4, "duplicate name 'a' (first used at obstacles[0].name)"),
    ("pose named like a body", "obstacles:\n  - {name: a, shape: sphere, radius: 0.1}\n"
     "named_poses:\n  a: {position: [0, 0, 0], rpy: [0, 0, 0]}\n",
     "named_poses.a", 4, "duplicate name"),
    ("bad name", "obstacles:\n  - {name: 'a b', shape: sphere, radius: 0.1}\n",
     "obstacles[0].name", 2, "must match"),
    ("unknown top field", "robot: coman_right_arm\nobstacle: [{name: a, shape: sphere}]\n",
     "obstacle", 2, "unknown field"),
    ("unknown body field", "obstacles:\n  - {name: a, shape: sphere, radius: 0.1, colour: red}\n",
     "obstacles[0].colour", 2, "unknown field"),
    ("field of another shape", "obstacles:\n  - {name: a, shape: box, size: [1, 1, 1], radius: 1}",
     "obstacles[0].radius", 2, "valid fields: name, pose, shape, size"),
    ("unknown pose field", "obstacles:\n  - name: a\n    shape: sphere\n    radius: 0.1\n"
     "    pose: {xyz: [0, 0, 0], xzy: [0, 0, 0]}\n",
     "obstacles[0].pose.xzy", 5, "unknown field"),
    ("obstacles not a list", "obstacles: {name: a}\n", "obstacles", 1, "must be a list"),
    ("initial_q of 6", "initial_q: [0, 0, 0, 0, 0, 0]\n", "initial_q", 1, "list of 7"),
    ("f not unit", "named_poses:\n  p1: {position: [0, 0, 0], f: [2, 0, 0], p: [0, 1, 0]}\n",
     "named_poses.p1.f", 2, "unit vector"),
    ("f not perpendicular to p",
     "named_poses:\n  p1: {position: [0, 0, 0], f: [1, 0, 0], p: [0.6, 0.8, 0]}\n",
     "named_poses.p1.p", 2, "perpendicular"),
    ("f without p", "named_poses:\n  p1: {position: [0, 0, 0], f: [1, 0, 0]}\n",
     "named_poses.p1", 2, "'p' is missing"),
    ("two orientations", "named_poses:\n  p1: {position: [0, 0, 0], f: [1, 0, 0], p: [0, 1, 0],"
     " rpy: [0, 0, 0]}\n", "named_poses.p1.rpy", 2, "one orientation"),
    ("no orientation", "named_poses:\n  p1: {position: [0, 0, 0]}\n",
     "named_poses.p1", 2, "needs an orientation"),
]  # fmt: skip


@pytest.mark.parametrize(("text", "field", "line", "fragment"), [b[1:] for b in BAD],
                         ids=[b[0] for b in BAD])  # fmt: skip
def test_every_bad_field_is_located(tmp_path, text, field, line, fragment):
    path = _write(tmp_path, text)
    with pytest.raises(InputError) as caught:
        load_scene(path)
    error = caught.value
    assert error.location.source == str(path)
    assert error.location.field == field
    assert error.location.line == line
    assert error.location.column is not None
    assert fragment in error.message
    assert str(error).startswith(f"{path}:{line}:")


def test_errors_in_data_name_the_field():
    data = {"obstacles": [{"name": "a", "shape": "box", "size": [1, 1, -1]}]}
    with pytest.raises(InputError) as caught:
        scene_from_data(data, "request body")
    assert caught.value.location.source == "request body"
    assert caught.value.location.field == "obstacles[0].size"
    assert caught.value.location.line is None


def test_a_missing_file_is_an_input_error(tmp_path):
    with pytest.raises(InputError, match="file not found"):
        load_scene(tmp_path / "nope.yaml")


def test_syntax_errors_are_located(tmp_path):
    with pytest.raises(InputError) as caught:
        load_scene(_write(tmp_path, "obstacles: [\n  {name: a\n"))
    assert caught.value.location.line is not None


# ---------------------------------------------------------------------- value types
def test_value_types_are_frozen_and_validated():
    obstacle = Obstacle("a", Sphere(0.1))
    with pytest.raises(AttributeError):
        obstacle.name = "b"  # type: ignore[misc]
    with pytest.raises(InputError, match="positive"):
        Sphere(0.0)
    with pytest.raises(InputError, match="positive"):
        Box((1.0, -1.0, 1.0))
    with pytest.raises(InputError, match="3 lengths"):
        Box((1.0, 1.0))  # type: ignore[arg-type]
    with pytest.raises(InputError, match="must match"):
        Obstacle("1st", Sphere(0.1))
    with pytest.raises(InputError, match="duplicate name"):
        Scene(obstacles=(Obstacle("a", Sphere(0.1)),), objects=(SceneObject("a", Sphere(0.1)),))
    with pytest.raises(InputError, match="Obstacles"):
        Scene(obstacles=(SceneObject("a", Sphere(0.1)),))  # type: ignore[arg-type]
    with pytest.raises(InputError, match="perpendicular"):
        NamedPose("p", (0, 0, 0), (1, 0, 0), (1, 0, 0))


def test_bounding_radii_are_those_of_the_shapes():
    assert Box((2.0, 3.0, 6.0)).bounding_radius == pytest.approx(3.5)
    assert Cylinder(0.3, 0.8).bounding_radius == pytest.approx(0.5)
    assert Capsule(0.1, 0.4).bounding_radius == pytest.approx(0.3)
    assert Sphere(0.2).bounding_radius == 0.2
    assert Cylinder(0.03, 1.2).dimensions() == {"radius": 0.03, "length": 1.2}
    assert math.isclose(Box((1, 2, 3)).dimensions()["size"][2], 3.0)


def test_held_objects_shoulder_frame_and_per_robot_start():
    import numpy as np

    from a2ml_tamp.scene import scene_from_text

    scene = scene_from_text(
        """
frame: shoulder
initial_q: {coman_right_arm: [0, -0.2, 0, -1.4, 0, 0, 0]}
scale: {centauro_right_arm: 2.0}
objects:
  - {name: cup, shape: sphere, radius: 0.03, pose: {xyz: [0.2, 0, -0.1]}}
  - {name: box, shape: box, size: [0.1, 0.2, 0.3], pose: {xyz: [0.5, 0, 0]}}
held: [cup]
named_poses:
  over: {position: [0.1, 0.0, 0.0], f: [1, 0, 0], p: [0, 1, 0]}
""",
        "s.yaml",
    )
    assert scene.held == ("cup",) and scene.frame == "shoulder"
    assert scene.start_configuration("coman_right_arm")[1] == -0.2
    assert scene.start_configuration("human_right_arm") is None
    based = scene.in_base_frame(np.array([1.0, 2.0, 3.0]))
    assert based.object("box").pose.position == (1.5, 2.0, 3.0)
    assert based.object("cup").pose.position == (0.2, 0.0, -0.1)  # held: a hand-frame placement
    assert based.named_pose("over").position == (1.1, 2.0, 3.0)
    assert based.frame == "base"
    big = scene.in_base_frame(np.array([1.0, 2.0, 3.0]), "centauro_right_arm")
    assert big.object("box").pose.position == (2.0, 2.0, 3.0)  # 2 × 0.5 m from S
    assert big.object("box").shape.size == (0.2, 0.4, 0.6)
    assert big.named_pose("over").position == (1.2, 2.0, 3.0)
    assert scene_from_text(__import__("yaml").safe_dump(scene.to_data()), "t") == scene


def test_held_object_must_exist():
    import pytest

    from a2ml_tamp.errors import InputError
    from a2ml_tamp.scene import scene_from_text

    with pytest.raises(InputError) as info:
        scene_from_text("objects: []\nheld: [ghost]\n", "s.yaml")
    assert info.value.location.line == 2 and "ghost" in str(info.value)


_OFFSET_SCENE = """
frame: shoulder
scale: {centauro_right_arm: 2.0}
offset:
  centauro_right_arm: [0.1, -0.2, 0.3]
  nobody_arm: [5, 5, 5]
obstacles:
  - {name: table, shape: box, size: [0.3, 0.6, 0.04], pose: {xyz: [0.4, 0, -0.2]}}
objects:
  - {name: cup, shape: sphere, radius: 0.03, pose: {xyz: [0.0, 0, 0.05]}}
  - {name: box, shape: box, size: [0.1, 0.2, 0.3], pose: {xyz: [0.5, 0, 0]}}
held: [cup]
named_poses:
  over: {position: [0.1, 0.0, 0.0], f: [1, 0, 0], p: [0, 1, 0]}
"""


def test_offset_moves_bodies_and_named_poses_after_the_scale_not_the_held_object():
    import numpy as np

    from a2ml_tamp.scene import scene_from_text

    scene = scene_from_text(_OFFSET_SCENE, "s.yaml")
    assert scene.offset_for("centauro_right_arm") == (0.1, -0.2, 0.3)
    assert scene.offset_for("coman_right_arm") == (0.0, 0.0, 0.0)  # none given: not moved
    s = np.array([1.0, 2.0, 3.0])
    based = scene.in_base_frame(s, "centauro_right_arm")
    # S + offset + 2 x the shoulder-frame position
    np.testing.assert_allclose(based.body("table").pose.position, [1.9, 1.8, 2.9])
    np.testing.assert_allclose(based.object("box").pose.position, [2.1, 1.8, 3.3])
    np.testing.assert_allclose(based.named_pose("over").position, [1.3, 1.8, 3.3])
    np.testing.assert_allclose(based.object("cup").pose.position, [0.0, 0.0, 0.1])  # hand frame
    assert based.offset_by_robot == () and based.frame == "base"
    plain = scene.in_base_frame(s, "coman_right_arm")
    np.testing.assert_allclose(plain.body("table").pose.position, [1.4, 2.0, 2.8])
    # an unknown robot's entry is kept and ignored, as scale's are
    assert dict(scene.offset_by_robot)["nobody_arm"] == (5.0, 5.0, 5.0)
    assert scene_from_text(__import__("yaml").safe_dump(scene.to_data()), "t") == scene
    assert scene.to_data()["offset"]["centauro_right_arm"] == [0.1, -0.2, 0.3]


def test_bad_offsets_are_refused_naming_the_field():
    import pytest

    from a2ml_tamp.errors import InputError
    from a2ml_tamp.scene import Scene, scene_from_text

    body = "obstacles: []\n"
    for text, where in (
        ("frame: shoulder\noffset: {panda_arm: [0.1, 0.2]}\n", "offset.panda_arm"),
        ("frame: shoulder\noffset: {panda_arm: [0.1, .nan, 0]}\n", "offset.panda_arm"),
        ("frame: shoulder\noffset: {panda_arm: [0.1, x, 0]}\n", "offset.panda_arm"),
        ("frame: shoulder\noffset: {panda_arm: 0.3}\n", "offset.panda_arm"),
        ("offset: {panda_arm: [0, 0, 0.3]}\n", "offset"),
    ):
        with pytest.raises(InputError) as info:
            scene_from_text(text + body, "s.yaml")
        assert where in str(info.value), str(info.value)
    with pytest.raises(InputError, match="offset for panda_arm"):
        Scene(frame="shoulder", offset_by_robot=(("panda_arm", (0.0, float("inf"), 0.0)),))
    with pytest.raises(InputError, match="needs frame: shoulder"):
        Scene(offset_by_robot=(("panda_arm", (0.0, 0.0, 0.1)),))
