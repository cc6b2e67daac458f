"""Grounding a plan step: the names and functions of annotations against a scene.

Every expected number is the scene's own geometry: a box of size (0.10, 0.20, 0.30) at
(0.30, 0.0, 0.0) has its top face centre 0.15 above its centre and its −y face 0.10 to the
right; a sphere's surface along d is radius·d from its centre.
"""

from __future__ import annotations

import math
import re

import numpy as np
import pytest

from a2ml_tamp import load_arm
from a2ml_tamp.errors import InputError
from a2ml_tamp.language import Orientation, PathConstraint, StateVariable, parse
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
)
from a2ml_tamp.tamp import SceneResolver, ground_constraints


@pytest.fixture(scope="module")
def arm():
    return load_arm("coman_right_arm")


@pytest.fixture(scope="module")
def scene():
    yaw90 = Pose.from_xyz_rpy((0.0, 0.5, 0.0), (0.0, 0.0, math.pi / 2))
    return Scene(
        obstacles=(Obstacle("table", Box((0.4, 0.6, 0.04)), Pose((0.3, 0.0, -0.17))),),
        objects=(
            SceneObject("box-a", Box((0.10, 0.20, 0.30)), Pose((0.30, 0.0, 0.0))),
            SceneObject("turned", Box((0.10, 0.20, 0.30)), yaw90),
            SceneObject("ball", Sphere(0.05), Pose((0.2, 0.1, 0.1))),
            SceneObject("can", Cylinder(0.04, 0.12), Pose((0.25, -0.1, 0.0))),
            SceneObject("bar", Capsule(0.02, 0.2), Pose((0.25, 0.2, 0.0))),
        ),
        named_poses=(NamedPose("home", (0.05, -0.05, -0.30), (1.0, 0.0, 0.0), (0.0, 1.0, 0.0)),),
    )


def goal(text: str, arm, scene, binding=None):
    """The grounded primary goal's basics of `text`, by variable."""
    constraint = parse(text, source="domain.pddl", start="goal_constraint")
    grounded, _ = ground_constraints(constraint, PathConstraint(), arm, scene, binding or {})
    return {b.variable: b.goal for b in grounded.primary.basics}


def test_names_and_parameters(arm, scene) -> None:
    resolver = SceneResolver(arm, scene, {"b": "box-a"})
    assert resolver.parameter("b") == "box-a"
    box = resolver.name("box-a")
    np.testing.assert_allclose(box["position"], (0.30, 0.0, 0.0))
    assert isinstance(box["Ow"], Orientation)
    np.testing.assert_allclose(resolver.name("turned")["f"], (0.0, 1.0, 0.0), atol=1e-12)
    home = resolver.name("home")
    np.testing.assert_allclose(home["position"], (0.05, -0.05, -0.30))
    np.testing.assert_allclose(home["f"], (1.0, 0.0, 0.0))
    np.testing.assert_allclose(home["p"], (0.0, 1.0, 0.0))
    assert resolver.name("hand") == {"length": arm.hand_length, "depth": arm.hand_depth}
    np.testing.assert_allclose(resolver.name("shoulder")["position"], arm.shoulder_centre)
    assert resolver.name("arm_reach") == pytest.approx(arm.l_u + arm.l_f)
    with pytest.raises(LookupError):
        resolver.parameter("c")
    with pytest.raises(LookupError, match="known: table, box-a"):
        resolver.name("box-z")


def test_position_top_side_of_boxes(arm, scene) -> None:
    r = SceneResolver(arm, scene, {})
    np.testing.assert_allclose(r.call("position", ("box-a",)), (0.30, 0.0, 0.0))
    np.testing.assert_allclose(r.call("top", ("box-a",)), (0.30, 0.0, 0.15))
    np.testing.assert_allclose(r.call("side", ("box-a", [0.0, -1.0, 0.0])), (0.30, -0.10, 0.0))
    np.testing.assert_allclose(r.call("side", ("box-a", [-1.0, 0.2, 0.0])), (0.25, 0.0, 0.0))
    # the face nearest the direction in the body's own axes: turned 90° about z, its local
    # x face (0.05 from the centre) faces the base frame's +y
    np.testing.assert_allclose(
        r.call("side", ("turned", [0.0, 1.0, 0.0])), (0.0, 0.55, 0.0), atol=1e-12
    )


def test_surfaces_of_round_shapes(arm, scene) -> None:
    r = SceneResolver(arm, scene, {})
    d = np.array([1.0, 1.0, 0.0]) / math.sqrt(2.0)
    np.testing.assert_allclose(
        r.call("side", ("ball", [1.0, 1.0, 0.0])), np.add((0.2, 0.1, 0.1), 0.05 * d)
    )
    np.testing.assert_allclose(r.call("top", ("ball",)), (0.2, 0.1, 0.15))
    np.testing.assert_allclose(r.call("top", ("can",)), (0.25, -0.1, 0.06))  # an end: length/2
    np.testing.assert_allclose(r.call("side", ("can", [0.0, -1.0, 0.0])), (0.25, -0.14, 0.0))
    np.testing.assert_allclose(r.call("top", ("bar",)), (0.25, 0.2, 0.12))  # length/2 + radius


def test_a_wrist_goal_is_made_shoulder_relative(arm, scene) -> None:
    goals = goal(
        "{Pw Ow^g(Pw=side(?b, [0, -1, 0]) - hand.depth * [0, 1, 0], Ow=home.Ow)}",
        arm,
        scene,
        {"b": "box-a"},
    )
    expected = np.array([0.30, -0.10 - arm.hand_depth, 0.0]) - arm.shoulder_centre
    np.testing.assert_allclose(goals[StateVariable.P_W].array, expected, atol=1e-12)
    np.testing.assert_allclose(goals[StateVariable.O_W].matrix, np.eye(3), atol=1e-12)


def test_paths_keep_their_values(arm, scene) -> None:
    path = parse(
        "{Pw Ow theta_sw^p(Pw=(linear, d=[0, 1, 0], S=2 * hand.length), Ow=void, theta_sw=void)}",
        source="domain.pddl",
        start="path_constraint",
    )
    _, grounded = ground_constraints(parse("void", start="goal_constraint"), path, arm, scene, {})
    pw = next(b for b in grounded.primitive.basics if b.variable is StateVariable.P_W)
    assert pw.size == pytest.approx(2 * arm.hand_length)


@pytest.mark.parametrize(
    ("text", "message", "column"),
    [
        ("{Pw^g(Pw=hom.position)}", "unknown name hom", 10),
        ("{Pw^g(Pw=position(?c))}", "unknown parameter ?c", 19),
        ("{Pw^g(Pw=centre(?b))}", "unknown function centre", 10),
        ("{Pw^g(Pw=side(?b))}", "side(x, direction) takes 2 arguments, got 1", 10),
        ("{Pw^g(Pw=side(?b, [0, 0]))}", "a direction is a 3-vector", 10),
        ("{Pw^g(Pw=side(?b, [0, 0, 0]))}", "a direction must not be zero", 10),
        ("{Pw^g(Pw=position(home))}", "takes a scene body's name", 10),
    ],
)
def test_errors_are_located(arm, scene, text, message, column) -> None:
    with pytest.raises(InputError, match=re.escape(message)) as caught:
        goal(text, arm, scene, {"b": "box-a"})
    location = caught.value.location
    assert (location.source, location.line, location.column) == ("domain.pddl", 1, column)
