"""CollisionWorld: analytic distances, the self-pair rule, held objects, Jacobians vs FD."""

from __future__ import annotations

import math

import numpy as np
import pytest

from a2ml_tamp.errors import A2mlError, InputError, UnknownNameError
from a2ml_tamp.scene import (
    Box,
    Capsule,
    CollisionWorld,
    Cylinder,
    Obstacle,
    Pose,
    Scene,
    SceneObject,
    Sphere,
)
from a2ml_tamp.scene import collision as collision_module
from tests.conftest import random_configurations
from tests.scene.conftest import arm_capsules, hand_capsule, hand_frame_pose, joint_origins


def _world_with(arm, *obstacles, objects=()):
    return CollisionWorld(arm, Scene(obstacles=tuple(obstacles), objects=tuple(objects)))


# ---------------------------------------------------------------------- analytic distances
@pytest.mark.parametrize("gap", [0.03, 0.001])
def test_a_sphere_beside_the_hand_capsule(arm, gap):
    """Sphere of radius 2 cm, its centre on the capsule's x axis at r + 0.02 + gap from the
    axis: distance gap, witnesses on the line through both centres."""
    hand = hand_capsule(arm, arm.home)
    x = hand.axes[:, 0]
    centre = hand.centre + (hand.radius + 0.02 + gap) * x
    world = _world_with(arm, Obstacle("ball", Sphere(0.02), Pose(tuple(centre))))
    found = world.distances(arm.home)
    k = found.index(hand.link, "ball")
    assert found.pairs[k].kind == "obstacle" and found.pairs[k].arm_joint == 7
    assert found.distance[k] == pytest.approx(gap, abs=1e-9)
    np.testing.assert_allclose(found.point_on_arm[k], hand.centre + hand.radius * x, atol=1e-9)
    np.testing.assert_allclose(
        found.point_on_other[k], hand.centre + (hand.radius + gap) * x, atol=1e-9
    )
    np.testing.assert_allclose(found.normal[k], -x, atol=1e-9)  # from the ball to the arm


def test_a_sphere_beyond_the_capsule_tip(arm):
    """On the axis, past the hemispherical end: distance from the tip."""
    hand = hand_capsule(arm, arm.home)
    z = hand.axis
    tip = hand.centre - (hand.half_length + hand.radius) * z
    world = _world_with(arm, Obstacle("ball", Sphere(0.01), Pose(tuple(tip - 0.05 * z))))
    found = world.distances(arm.home)
    k = found.index(hand.link, "ball")
    assert found.distance[k] == pytest.approx(0.04, abs=1e-9)
    np.testing.assert_allclose(found.point_on_arm[k], tip, atol=1e-9)
    np.testing.assert_allclose(found.normal[k], z, atol=1e-9)


@pytest.mark.parametrize("gap", [0.02, -0.01])
def test_a_box_face_across_the_capsule_axis(arm, gap):
    """A 30 × 30 × 4 cm box whose top face is perpendicular to the hand capsule's axis, `gap`
    below its tip (negative: the tip is 1 cm into the box): distance gap, normal along the
    axis, witnesses p_arm − p_other = d n; separated, p_arm is the tip."""
    hand = hand_capsule(arm, arm.home)
    z = hand.axis
    tip = hand.centre - (hand.half_length + hand.radius) * z
    box_centre = tip - (gap + 0.02) * z
    box = Obstacle("slab", Box((0.3, 0.3, 0.04)), Pose.from_rotation(box_centre, hand.axes))
    world = _world_with(arm, box)
    found = world.distances(arm.home)
    k = found.index(hand.link, "slab")
    assert found.distance[k] == pytest.approx(gap, abs=1e-8)
    np.testing.assert_allclose(found.normal[k], z, atol=1e-7)
    np.testing.assert_allclose(
        found.point_on_arm[k] - found.point_on_other[k], gap * found.normal[k], atol=1e-8
    )
    if gap > 0:
        np.testing.assert_allclose(found.point_on_arm[k], tip, atol=1e-8)
        np.testing.assert_allclose(found.point_on_other[k], tip - gap * z, atol=1e-8)
    assert world.in_collision(arm.home) == (gap < 0)
    assert world.clearance(arm.home) <= gap + 1e-9


def test_every_shape_kind_is_measured_by_coal(arm):
    """A cylinder and a capsule parallel to the hand capsule, 3 cm beside it."""
    hand = hand_capsule(arm, arm.home)
    x = hand.axes[:, 0]
    frame = Pose.from_rotation
    cylinder_centre = hand.centre + (hand.radius + 0.03 + 0.01) * x
    capsule_centre = hand.centre - (hand.radius + 0.03 + 0.01) * x
    world = _world_with(
        arm,
        Obstacle("post", Cylinder(0.01, 0.05), frame(cylinder_centre, hand.axes)),
        Obstacle("rail", Capsule(0.01, 0.05), frame(capsule_centre, hand.axes)),
    )
    found = world.distances(arm.home)
    for name in ("post", "rail"):
        assert found.distance[found.index(hand.link, name)] == pytest.approx(0.03, abs=1e-8)


# ---------------------------------------------------------------------- self pairs
def test_self_pairs_skip_adjacent_links_and_home_is_free(arm):
    world = CollisionWorld(arm)
    bodies = {name for pair in world.pairs for name in pair.names}
    assert world.pairs and all(pair.kind == "self" for pair in world.pairs)
    for pair in world.pairs:
        assert pair.arm_joint - pair.other_joint >= 2, f"{pair} joins adjacent bodies"
    watched = {frozenset(pair.names) for pair in world.pairs}
    excluded = {frozenset(entry[:2]): entry[2] for entry in world.excluded_self_pairs}
    assert not watched & set(excluded)
    joint_of = {c.link: c.joint for c in arm_capsules(arm, arm.home)}
    links = sorted(joint_of, key=joint_of.get)
    for i, low in enumerate(links):
        for high in links[i + 1 :]:
            key = frozenset((low, high))
            assert key in watched or key in excluded, f"{low}–{high} neither watched nor excluded"
            if joint_of[high] - joint_of[low] == 1:
                assert excluded[key] == "adjacent"
    assert len(bodies) >= 3
    assert not world.in_collision(arm.home)
    assert world.clearance(arm.home) > 0.0
    assert np.all(world.distances(arm.home).distance > 0.0)


def test_the_coman_self_pairs_by_name():
    from a2ml_tamp import load_arm

    world = CollisionWorld(load_arm("coman_right_arm"))
    assert {pair.names for pair in world.pairs} == {
        ("RShy", "DWYTorso"),
        ("RElb", "DWYTorso"),
        ("RWrMot3", "DWYTorso"),
        ("RWrMot3", "RShy"),
    }
    # forearm and hand meet at the wrist's spherical joint: the descriptor excludes them
    assert world.excluded_self_pairs == (
        ("RShy", "RElb", "adjacent"),
        ("RElb", "RWrMot3", "excluded"),
    )


def test_centauro_excludes_the_wrist_pairs():
    from a2ml_tamp import load_arm

    world = CollisionWorld(load_arm("centauro_right_arm"))
    assert ("arm2_4", "arm2_6", "excluded") in world.excluded_self_pairs
    assert ("arm2_4", "arm2_7", "excluded") in world.excluded_self_pairs


def test_pairs_can_be_excluded_by_name(arm):
    full = CollisionWorld(arm)
    last = full.pairs[-1]
    reduced = CollisionWorld(arm, exclude=[(last.other_body, last.arm_body)])
    assert last not in reduced.pairs and len(reduced.pairs) == len(full.pairs) - 1
    assert (last.other_body, last.arm_body, "excluded") in reduced.excluded_self_pairs
    with pytest.raises(UnknownNameError, match="nothing"):
        CollisionWorld(arm, exclude=[("nothing", last.arm_body)])


def test_scene_names_must_differ_from_arm_bodies(arm):
    link = hand_capsule(arm, arm.home).link
    with pytest.raises(InputError, match="name of one of the arm's bodies"):
        _world_with(arm, Obstacle(link, Sphere(0.1), Pose((2.0, 0.0, 0.0))))


# ---------------------------------------------------------------------- queries agree
def _cluttered(arm) -> Scene:
    """Four obstacles of each kind 2–6 cm around the forearm and hand at home."""
    hand = hand_capsule(arm, arm.home)
    x, y, z = hand.axes.T
    c = hand.centre
    r = hand.radius
    at = Pose.from_xyz_rpy
    return Scene(
        obstacles=(
            Obstacle("ball", Sphere(0.03), Pose(tuple(c + (r + 0.05) * x))),
            Obstacle("plate", Box((0.2, 0.1, 0.02)), at(c - (r + 0.06) * y, [0.3, 0.1, 0])),
            Obstacle("post", Cylinder(0.02, 0.3), at(c - (r + 0.05) * x, [0.2, 0.5, 0.1])),
            Obstacle("rail", Capsule(0.01, 0.4), at(c + (r + 0.04) * y - 0.1 * z, [1.2, 0, 0.3])),
        ),
        objects=(SceneObject("crate", Box((0.05, 0.05, 0.05)), Pose(tuple(c - 0.15 * z))),),
    )  # fmt: skip


def test_every_query_agrees_with_the_full_distance_set(arm):
    world = CollisionWorld(arm, _cluttered(arm))
    kinds = {pair.kind for pair in world.pairs}
    assert kinds == {"obstacle", "object", "self"}
    for q in random_configurations(arm, 30, seed=3):
        found = world.distances(q)
        assert found.pairs == world.pairs
        distance, index = world.closest_pair(q)
        # (coal's GJK/EPA start from the previous solution: repeated calls agree within
        # its tolerance, GJK_TOLERANCE = 1e-10 m, not to the last bit)
        assert distance == pytest.approx(found.min_distance, abs=1e-9)
        assert world.clearance(q) == pytest.approx(distance, abs=1e-9)
        assert found.distance[index] == pytest.approx(distance, abs=1e-9)
        near = world.distances(q, 0.05)
        assert set(near.pairs) == {
            p for p, d in zip(found.pairs, found.distance, strict=True) if d < 0.05
        }
        rows = world.distance_rows(q, 0.05)
        np.testing.assert_allclose(rows.distance, near.distance, atol=1e-9)
        if abs(distance) > 1e-9:
            assert world.in_collision(q) == (distance < 0.0)
        np.testing.assert_allclose(
            found.point_on_arm - found.point_on_other,
            found.distance[:, None] * found.normal,
            atol=1e-8,
        )
        np.testing.assert_allclose(np.linalg.norm(found.normal, axis=1), 1.0, atol=1e-9)


def test_results_are_snapshots(arm):
    world = CollisionWorld(arm, _cluttered(arm))
    first = world.distances(arm.home)
    kept = first.distance.copy()
    world.distances(random_configurations(arm, 1, seed=9)[0])
    np.testing.assert_array_equal(first.distance, kept)
    with pytest.raises(ValueError):
        first.distance[0] = 1.0


def test_the_accessor_fallback_gives_the_same_results(arm, monkeypatch):
    fast = CollisionWorld(arm, _cluttered(arm))
    monkeypatch.setattr(collision_module, "_alias_results", lambda geometry_data: None)
    slow = CollisionWorld(arm, _cluttered(arm))
    assert slow._rows is None and fast._rows is not None
    for q in random_configurations(arm, 5, seed=4):
        a, b = fast.distances(q), slow.distances(q)
        for field in ("distance", "point_on_arm", "point_on_other", "normal"):
            np.testing.assert_array_equal(getattr(a, field), getattr(b, field))
        assert fast.closest_pair(q) == slow.closest_pair(q)
        ra, rb = fast.distance_rows(q, 0.1), slow.distance_rows(q, 0.1)
        np.testing.assert_array_equal(ra.jacobian, rb.jacobian)


def test_misuse_raises(arm):
    world = CollisionWorld(arm)
    with pytest.raises(A2mlError, match="7 joint values"):
        world.distances(np.zeros(6))
    with pytest.raises(A2mlError, match="needs a Scene"):
        CollisionWorld(arm, {"obstacles": []})  # type: ignore[arg-type]


# ---------------------------------------------------------------------- Jacobians
def _check_rows_against_finite_differences(world, q, step=1e-5, tolerance=5e-5):
    """J_d of every pair against central differences of d, skipping entries where the one-sided
    differences disagree (a witness point switching between shape features)."""
    rows = world.distance_rows(q, math.inf)
    assert len(rows.pairs) == len(world.pairs)
    tested = 0
    for j in range(7):
        dq = np.zeros(7)
        dq[j] = step
        plus = world.distance_rows(q + dq, math.inf).distance
        minus = world.distance_rows(q - dq, math.inf).distance
        forward = (plus - rows.distance) / step
        backward = (rows.distance - minus) / step
        smooth = np.abs(forward - backward) < 1e-3
        central = (plus - minus) / (2 * step)
        np.testing.assert_allclose(
            rows.jacobian[smooth, j], central[smooth], atol=tolerance, err_msg=f"joint {j + 1}"
        )
        tested += int(smooth.sum())
    return tested, 7 * len(rows.pairs)


def test_distance_jacobians_match_finite_differences(arm):
    world = CollisionWorld(arm, _cluttered(arm))
    tested = total = 0
    for q in [arm.home, *random_configurations(arm, 4, seed=5, margin=0.1)]:
        done, count = _check_rows_against_finite_differences(world, q)
        tested, total = tested + done, total + count
    assert tested >= 0.9 * total


def test_self_pair_jacobians_ignore_the_joints_that_move_both(arm):
    world = CollisionWorld(arm)
    rows = world.distance_rows(arm.home, math.inf)
    for pair, row in zip(rows.pairs, rows.jacobian, strict=True):
        assert np.all(row[: pair.other_joint] == 0.0), f"{pair}: joints moving both bodies"
        assert np.all(row[pair.arm_joint :] == 0.0), f"{pair}: joints after the arm body"
    done, count = _check_rows_against_finite_differences(world, arm.home)
    assert done >= 0.9 * count


def test_no_rows_when_nothing_is_near(arm):
    world = _world_with(arm, Obstacle("far", Sphere(0.1), Pose((5.0, 0.0, 0.0))))
    rows = world.distance_rows(arm.home, 1e-4)
    assert rows.distance.shape == (0,) and rows.jacobian.shape == (0, 7) and rows.pairs == ()


# ---------------------------------------------------------------------- held objects
def _grasped_bar(arm) -> Scene:
    """A 4 × 4 × 12 cm bar along the hand capsule's axis, centred on its tip: held, it sticks
    6 cm out of the hand; its inner half overlaps the hand capsule."""
    hand = hand_capsule(arm, arm.home)
    tip = hand.centre - (hand.half_length + hand.radius) * hand.axis
    bar = SceneObject("bar", Box((0.04, 0.04, 0.12)), Pose.from_rotation(tip, hand.axes))
    return Scene(objects=(bar,))


def test_a_held_object_moves_with_the_hand_and_does_not_collide_with_it(arm):
    world = CollisionWorld(arm, _grasped_bar(arm))
    hand_link = hand_capsule(arm, arm.home).link
    free_pairs = [p for p in world.pairs if "bar" in p.names]
    assert {p.kind for p in free_pairs} == {"object"}
    assert world.in_collision(arm.home), "the free bar overlaps the hand capsule"
    placement = world.grasp_placement("bar", arm.home)
    world.attach("bar", placement)
    assert world.held == {"bar": (arm.descriptor.hand_frame, placement)}
    held_pairs = [p for p in world.pairs if "bar" in p.names]
    assert held_pairs and all(p.kind == "held" and p.arm_body == "bar" for p in held_pairs)
    assert all(p.arm_joint == 7 for p in held_pairs)
    assert hand_link not in {p.other_body for p in held_pairs}
    assert not world.in_collision(arm.home)
    assert world.object_pose("bar", arm.home).isclose(world.scene.object("bar").pose, 1e-12)
    q = random_configurations(arm, 1, seed=11)[0]
    expected = hand_frame_pose(arm, q) @ placement.matrix
    np.testing.assert_allclose(world.object_pose("bar", q).matrix, expected, atol=1e-12)
    released = world.detach("bar", q)
    np.testing.assert_allclose(released.matrix, expected, atol=1e-12)
    assert world.scene.object("bar").pose == released
    assert {p.kind for p in world.pairs if "bar" in p.names} == {"object"}
    assert world.in_collision(q), "released where the hand holds it, it overlaps the hand"


def test_a_held_object_collides_with_the_scene(arm):
    """A ball of radius 1.5 cm 1 cm into the held bar's far end, 5 cm beyond the hand tip."""
    hand = hand_capsule(arm, arm.home)
    tip = hand.centre - (hand.half_length + hand.radius) * hand.axis
    ball = Obstacle("ball", Sphere(0.015), Pose(tuple(tip - 0.065 * hand.axis)))
    world = CollisionWorld(arm, Scene(obstacles=(ball,), objects=_grasped_bar(arm).objects))
    world.attach("bar", world.grasp_placement("bar", arm.home))
    found = world.distances(arm.home)
    k = found.index("bar", "ball")
    assert found.pairs[k].kind == "held"
    assert found.distance[k] == pytest.approx(-0.01, abs=1e-8)
    assert found.distance[found.index(hand.link, "ball")] == pytest.approx(0.05, abs=1e-8)
    assert world.in_collision(arm.home)
    _, index = world.closest_pair(arm.home)
    assert world.pairs[index].names == ("bar", "ball")
    done, count = _check_rows_against_finite_differences(world, arm.home)
    assert done >= 0.9 * count


def test_set_object_pose_moves_a_free_object(arm):
    world = CollisionWorld(arm, _grasped_bar(arm))
    far = Pose((3.0, 0.0, 0.0))
    world.set_object_pose("bar", far)
    assert world.scene.object("bar").pose == far
    assert not world.in_collision(arm.home)
    world.attach("bar", Pose())
    with pytest.raises(A2mlError, match="held"):
        world.set_object_pose("bar", far)
    with pytest.raises(A2mlError, match="already held"):
        world.attach("bar", Pose())
    with pytest.raises(UnknownNameError):
        world.attach("table", Pose())


# ---------------------------------------------------------------------- motion bound
def test_motion_radii_bound_every_point(arm):
    world = CollisionWorld(arm)
    radii = world.motion_radii()
    assert radii.shape == (7,) and np.all(radii > 0) and np.all(np.diff(radii) <= 1e-12)
    rng = np.random.default_rng(2)
    for q in random_configurations(arm, 40, seed=8):
        origins = joint_origins(arm, q)
        step = rng.normal(scale=1e-3, size=7)
        moved = arm_capsules(arm, q + step)
        for capsule, after in zip(arm_capsules(arm, q), moved, strict=True):
            points = capsule.surface_points(30, rng)
            for i in range(1, capsule.joint + 1):
                reach = np.linalg.norm(points - origins[i], axis=1).max()
                assert reach <= radii[i - 1] + 1e-12
            # the same body points after the step: local coordinates carried over
            local = (points - capsule.centre) @ capsule.axes
            shifted = after.centre + local @ after.axes.T
            motion = np.linalg.norm(shifted - points, axis=1).max()
            assert motion <= np.abs(step) @ radii + 1e-12


# ---------------------------------------------------------------------- motion checks
def _sampled_motion_collides(world, q1, q2, samples):
    return any(world.in_collision(q1 + s * (q2 - q1)) for s in np.linspace(0.0, 1.0, samples))


def _balls_around(arm) -> Scene:
    """Balls (r = 4 cm) at the wrist and elbow of random configurations, those clear of the
    arm at home kept, and a 3 cm crate 4 cm beyond the hand along f, to be held."""
    home = np.array(arm.home)
    obstacles = []
    for k, q in enumerate(random_configurations(arm, 12, seed=21)):
        pose = arm.pose(q)
        for name, centre in (("wrist", pose.wrist), ("elbow", pose.elbow)):
            obstacles.append(Obstacle(f"{name}{k}", Sphere(0.04), Pose(tuple(centre))))
    world = CollisionWorld(arm, Scene(obstacles=tuple(obstacles)))
    gaps = world.distances(home)
    near = {p.other_body for p, d in zip(gaps.pairs, gaps.distance, strict=True) if d < 0.01}
    pose = arm.pose(home)
    crate = SceneObject(
        "crate", Box((0.03, 0.03, 0.03)), Pose(tuple(pose.hand_position + 0.07 * pose.O_w[:, 0]))
    )
    return Scene(obstacles=tuple(o for o in obstacles if o.name not in near), objects=(crate,))


def test_free_motion_agrees_with_dense_sampling(arm):
    """Conservative advancement against 2,000 samples per motion, on motions from home among
    balls while holding a crate (obstacle, self and held pairs all count)."""
    world = CollisionWorld(arm, _balls_around(arm))
    home = np.array(arm.home)
    world.attach("crate", world.grasp_placement("crate", home))
    assert world.clearance(home) > 0.0
    outcomes = []
    for q in random_configurations(arm, 40, seed=3):
        q2 = home + 0.8 * (q - home)
        if world.in_collision(q2):
            continue
        free = world.free_motion(home, q2, resolution=0.001)
        assert free == (not _sampled_motion_collides(world, home, q2, 2000))
        outcomes.append(free)
    assert 0 < sum(outcomes) < len(outcomes)  # both kinds of motion were met


def test_free_motion_finds_a_thin_obstacle_that_coarse_steps_skip(arm):
    """A 2 mm plate across the hand's path halfway along a 1 rad turn of joint 1 (the hand
    moves 0.34–0.54 m): checks at a quarter and three quarters of the motion miss it;
    advancement slows down near it and finds it."""
    q1 = np.array(arm.home)
    q2 = q1.copy()
    q2[0] += 1.0
    halfway = hand_frame_pose(arm, q1 + 0.5 * (q2 - q1))[:3, 3]
    path = hand_frame_pose(arm, q2)[:3, 3] - hand_frame_pose(arm, q1)[:3, 3]
    normal = path / np.linalg.norm(path)  # the plate's thin side along the hand's path
    side = np.cross(normal, [0.0, 0.0, 1.0])
    side /= np.linalg.norm(side)
    rotation = np.column_stack([side, normal, np.cross(side, normal)])
    plate = Obstacle("plate", Box((0.06, 0.002, 0.06)), Pose.from_rotation(halfway, rotation))
    world = _world_with(arm, plate)
    assert not world.in_collision(q1) and not world.in_collision(q2)
    assert not any(world.in_collision(q1 + s * (q2 - q1)) for s in (0.25, 0.75))
    assert _sampled_motion_collides(world, q1, q2, 2000)
    assert not world.free_motion(q1, q2)
    clear = _world_with(arm)  # nothing in the way: the motion is free
    assert clear.free_motion(q1, q2)


@pytest.mark.parametrize("margin", [0.0, 0.03])
def test_clear_along_a_path_says_what_each_states_own_check_says(arm, margin):
    """`clear_along` (conservative advancement from the states whose distances it computes)
    gives every state of a dense path through and past a box the verdict of its own check
    (`clearance > margin`, `in_collision` at 0), computes far fewer distances than states,
    and with `stop` reports the first failing state and none clear after it."""
    home = np.array(arm.home)
    hand = hand_capsule(arm, home)
    box = Obstacle(
        "box", Box((0.1, 0.1, 0.1)), Pose(tuple(hand.centre + np.array([0.0, 0.0, -0.12])))
    )
    world = _world_with(arm, box)
    lower, upper = np.array(arm.lower) + 0.05, np.array(arm.upper) - 0.05
    turns = np.linspace(0.0, 1.0, 400)[:, None]
    states = np.clip(home + turns * np.array([0.9, -0.6, 0.5, 0.8, 0.4, 0.6, 0.3]), lower, upper)
    own = np.array(
        [world.clearance(q) > margin if margin > 0.0 else not world.in_collision(q) for q in states]
    )
    assert own.any() and not own.all(), "the path must pass some states and fail others"
    computed = []
    compute = collision_module.pin.computeDistances

    def counted(*args):
        computed.append(1)
        return compute(*args)

    collision_module.pin.computeDistances = counted
    try:
        along = world.clear_along(states, margin)
        stopped = world.clear_along(states, margin, stop=True)
    finally:
        collision_module.pin.computeDistances = compute
    np.testing.assert_array_equal(along, own)
    first = int(np.argmin(own))
    np.testing.assert_array_equal(stopped[: first + 1], own[: first + 1])
    assert not stopped[first:].any()
    assert len(computed) < 0.5 * (len(states) + first + 1)
