"""The geometric world state carried through a plan (a2ml_tamp.tamp.world).

The arm is COMAN's right arm; the hand is put where the tests want it by CPSA IK (P_w, O_w,
θ_sw), so a hand that moves by a known displacement d with a fixed O_w moves its frame by
exactly d: every expected pose below follows from that.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from a2ml_tamp import CpsaState, load_arm
from a2ml_tamp.scene import Box, Obstacle, Pose, Scene, SceneObject, Sphere
from a2ml_tamp.tamp import WorldState, hand_pose
from a2ml_tamp.tamp.world import SUPPORT_CONTACT, slid

PALM_LEFT = np.column_stack([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]])  # f=x, p=y
WRIST = np.array([0.20, -0.15, -0.10])  # [m] P_w of the start, from the shoulder centre
SWIVEL = math.radians(90.0)
BOX = 0.05  # [m] edge of the cube in front of the palm


@pytest.fixture(scope="module")
def arm():
    return load_arm("coman_right_arm")


def wrist_at(arm, offset, rotation=PALM_LEFT, seed=None):
    """The configuration with the wrist centre at WRIST + offset, O_w = rotation."""
    state = CpsaState(WRIST + np.asarray(offset, dtype=float), rotation, SWIVEL)
    return arm.ik_cpsa(state, q_seed=seed)


def about_z(angle):
    c, s = math.cos(angle), math.sin(angle)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


@pytest.fixture(scope="module")
def start(arm):
    """q0, and a scene with a cube 1 cm left of the palm, resting on a table (its bottom
    face on the table's top face), a post far away, and a small sphere `thing`."""
    q0 = wrist_at(arm, (0.0, 0.0, 0.0))
    hand = np.array(hand_pose(arm, q0).position)
    centre = hand + np.array([0.0, arm.hand_depth + 0.01 + BOX / 2, 0.0])
    table_top = centre[2] - BOX / 2
    scene = Scene(
        obstacles=(
            Obstacle(
                "table", Box((0.4, 0.6, 0.04)), Pose((centre[0], centre[1], table_top - 0.02))
            ),
            Obstacle(
                "post", Box((0.05, 0.05, 0.05)), Pose((centre[0] + 0.5, centre[1], centre[2]))
            ),
        ),
        objects=(
            SceneObject("cube", Box((BOX, BOX, BOX)), Pose(tuple(centre))),
            SceneObject("thing", Sphere(0.02), Pose((centre[0] - 0.3, centre[1], centre[2]))),
        ),
    )
    return q0, scene


def test_a_pushed_object_ends_where_the_hand_left_it(arm, start) -> None:
    q0, scene = start
    world = WorldState(scene, q0)
    assert world.supported(arm, "cube") == ("table",)
    carried = world.carried_placements(arm, ["cube"])
    d = np.array([0.02, 0.03, 0.0])  # a horizontal push: the cube translates by d
    q1 = wrist_at(arm, d, seed=q0)
    after = world.after(arm, q1, carried=carried)
    cube = after.scene.object("cube").pose
    np.testing.assert_allclose(
        cube.position, np.add(scene.object("cube").pose.position, d), atol=1e-9
    )
    np.testing.assert_allclose(cube.rotation, np.eye(3), atol=1e-9)
    assert "cube" not in after.held
    assert after.scene.object("thing").pose == scene.object("thing").pose  # not carried


def test_a_pushed_object_slides_on_its_support(arm, start) -> None:
    """The hand rises 2 cm and turns 10° about the vertical while pushing: the cube follows
    the hand in x, y and yaw, and stays on the table."""
    q0, scene = start
    world = WorldState(scene, q0)
    carried = world.carried_placements(arm, ["cube"])
    turn = about_z(math.radians(10.0))
    q1 = wrist_at(arm, (0.01, 0.03, 0.02), rotation=turn @ PALM_LEFT, seed=q0)
    rigid = hand_pose(arm, q1) @ carried["cube"]
    cube = world.after(arm, q1, carried=carried).scene.object("cube").pose
    start_pose = scene.object("cube").pose
    np.testing.assert_allclose(cube.position[:2], rigid.position[:2], atol=1e-9)
    assert cube.position[2] == pytest.approx(start_pose.position[2], abs=1e-12)
    assert rigid.position[2] > start_pose.position[2] + 0.019  # rigidly it would have risen
    np.testing.assert_allclose(cube.rotation, turn, atol=1e-9)  # only the yaw is taken


def test_slid_keeps_height_and_tilt_and_takes_the_yaw() -> None:
    start = Pose.from_xyz_rpy((0.3, 0.1, 0.05), (0.1, 0.0, 0.2))
    tilt = Pose.from_xyz_rpy((0.0, 0.0, 0.0), (0.0, 0.3, 0.0))
    carried = Pose.from_rotation((0.35, 0.2, 0.09), about_z(0.5) @ tilt.rotation @ start.rotation)
    result = slid(start, carried)
    assert result.position == pytest.approx((0.35, 0.2, 0.05))
    # a pure turn about z is taken exactly; the tilt is dropped
    exact = slid(start, Pose.from_rotation((0.3, 0.1, 0.05), about_z(0.5) @ start.rotation))
    np.testing.assert_allclose(exact.rotation, about_z(0.5) @ start.rotation, atol=1e-12)
    assert np.linalg.norm(result.rotation @ start.rotation.T - about_z(0.5)) < 0.35


def test_grasp_carry_release_remove(arm, start) -> None:
    q0, scene = start
    world = WorldState(scene, q0)
    grasped = world.after(arm, q0, carried={}, grasps=["cube"])
    assert grasped.held["cube"] == world.carried_placements(arm, ["cube"])["cube"]
    assert grasped.scene.held == ("cube",)
    assert grasped.scene.object("cube").pose == scene.object("cube").pose  # grasped in place
    # a held object goes wherever the hand goes, up too (lifted, not slid)
    lift = np.array([0.0, 0.0, 0.05])
    q1 = wrist_at(arm, lift, seed=q0)
    lifted = grasped.after(arm, q1, carried=grasped.carried_placements(arm, []))
    np.testing.assert_allclose(
        lifted.scene.object("cube").pose.position,
        np.add(scene.object("cube").pose.position, lift),
        atol=1e-9,
    )
    # released: it stays where the hand left it, and later motions leave it there
    released = lifted.after(arm, q1, carried=lifted.carried_placements(arm, []), releases=["cube"])
    assert "cube" not in released.held and released.scene.held == ()
    moved_on = released.after(arm, q0, carried={})
    assert moved_on.scene.object("cube").pose == lifted.scene.object("cube").pose
    # removed (dropped into a bin): gone from the scene and the hand
    removed = grasped.after(arm, q0, carried=grasped.carried_placements(arm, []), removes=["cube"])
    assert "cube" not in removed.held
    assert "cube" not in [o.name for o in removed.scene.objects]


def test_objects_held_at_the_start_sit_in_the_hand(arm, start) -> None:
    q0, scene = start
    placement = Pose((0.01, 0.0, 0.02))
    holding = Scene(
        obstacles=scene.obstacles,
        objects=(
            scene.object("cube"),
            SceneObject("thing", Sphere(0.02), placement),
        ),
        held=("thing",),
    )
    world = WorldState.initial(arm, holding, q0)
    assert world.held == {"thing": placement}
    expected = hand_pose(arm, q0) @ placement
    assert world.scene.object("thing").pose.position == pytest.approx(expected.position)


def test_held_objects_collide_with_the_scene_but_not_the_hand(arm, start) -> None:
    """A sphere held at the hand frame's origin lies inside the hand's capsule: no pair
    watches the hand against it, while its pairs with the scene are watched — clear of the
    table as held, negative once it is held 1 cm below the table's top face."""
    q0, scene = start
    hand = hand_pose(arm, q0)
    table_top = scene.object("cube").pose.position[2] - BOX / 2
    for depth, collides in ((0.0, False), (hand.position[2] - table_top + 0.01, True)):
        placement = Pose(tuple(hand.rotation.T @ np.array([0.0, 0.0, -depth])))
        holding = Scene(
            obstacles=scene.obstacles,
            objects=(scene.object("cube"), SceneObject("thing", Sphere(0.02), placement)),
            held=("thing",),
        )
        world = WorldState.initial(arm, holding, q0)
        collision = world.collision_world(arm)
        distances = collision.distances(q0)
        pairs = {
            (p.arm_body, p.other_body): float(d)
            for d, p in zip(distances.distance, distances.pairs, strict=True)
        }
        hand_body = "RWrMot3"  # COMAN's hand capsule
        assert ("thing", hand_body) not in pairs and (hand_body, "thing") not in pairs
        assert ("thing", "table") in pairs and ("thing", "post") in pairs
        assert (pairs[("thing", "table")] < 0.0) is collides


def test_support_contacts_of_a_carried_object_are_not_watched(arm, start) -> None:
    q0, scene = start
    world = WorldState(scene, q0)
    plain = {(p.arm_body, p.other_body) for p in world.collision_world(arm).pairs}
    carrying = {(p.arm_body, p.other_body) for p in world.collision_world(arm, ["cube"]).pairs}
    assert ("cube", "table") not in carrying  # it rests there (0 < SUPPORT_CONTACT)
    assert ("cube", "post") in carrying  # anything else it could hit is watched
    assert not any(a == "cube" for a, _ in plain)  # not carried: a plain object
    assert SUPPORT_CONTACT > 0.0


def test_a_held_object_lifts_off_its_support(arm, start) -> None:
    """A cube grasped where it stands is held, touching the table: the next action (a lift)
    does not watch that contact; once it is lifted 5 cm, the table is watched again."""
    q0, scene = start
    grasped = WorldState(scene, q0).after(arm, q0, carried={}, grasps=["cube"])
    assert ("cube", "table") not in {
        (p.arm_body, p.other_body) for p in grasped.collision_world(arm).pairs
    }
    q1 = wrist_at(arm, (0.0, 0.0, 0.05), seed=q0)
    lifted = grasped.after(arm, q1, carried=grasped.carried_placements(arm, []))
    assert ("cube", "table") in {
        (p.arm_body, p.other_body) for p in lifted.collision_world(arm).pairs
    }
