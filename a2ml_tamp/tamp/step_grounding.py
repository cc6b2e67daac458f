"""Grounding: a plan step's GC(A), PC(A) with numbers from the current world state.

The annotations of a domain (see `a2ml_tamp.pddl.annotations`) write values with the
action's parameters and the scene; this resolver gives them meaning (base frame, metres):

- `?x` → the object bound to the parameter (its name);
- a scene body's name → {position, Ow, f, p} of its current pose; a named pose → {position,
  Ow, f, p}; `hand` → {length, depth} of the arm's hand; `shoulder` → {position} of S;
  `arm_reach` → l_u + l_f;
- `position(x)` the centre of body x; `top(x)` the centre of its top face; `side(x, d)` the
  centre of its face whose outward normal is nearest the direction d (boxes), or the point
  of its surface along d (spheres, cylinders, capsules).

Every error is an InputError located at the expression in the annotation (file, line,
column): an unknown name, parameter or function ("unknown name hom"), and a function given
the wrong arguments ("function side failed: side(x, direction) takes 2 arguments, got 1").

A P_w goal is written as the point where the wrist centre must be; the grounding makes it
relative to the shoulder centre, as the language's P_w is (sec. 4.2).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import replace
from typing import Any

import numpy as np

from a2ml_tamp.arm import Arm
from a2ml_tamp.language import (
    GoalConstraint,
    Orientation,
    PathConstraint,
    Position,
    Primitive,
    StateVariable,
    ground,
)
from a2ml_tamp.scene import Box, Capsule, Cylinder, Pose, Scene, Sphere


def _unit(vector: Any) -> np.ndarray:
    v = np.asarray(vector, dtype=float)
    if v.shape != (3,):
        raise ValueError(f"a direction is a 3-vector, got {v.size} value(s)")
    size = float(np.linalg.norm(v))
    if size == 0.0:
        raise ValueError("a direction must not be zero")
    return v / size


class SceneResolver:
    """Resolves the names and functions of annotations against a world state."""

    def __init__(self, arm: Arm, scene: Scene, binding: Mapping[str, str]) -> None:
        self.arm = arm
        self.scene = scene
        self.binding = dict(binding)

    # -- the Resolver protocol -------------------------------------------------------
    # Unknown names raise LookupError and bad arguments ValueError: the language layer
    # turns both into InputErrors located at the expression.
    def parameter(self, name: str) -> object:
        if name not in self.binding:
            raise LookupError(name)
        return self.binding[name]

    def name(self, name: str) -> object:
        scene = self.scene
        for body in scene.bodies:
            if body.name == name:
                return self._pose_fields(body.pose)
        for pose in scene.named_poses:
            if pose.name == name:
                return {
                    "position": np.array(pose.position),
                    "Ow": Orientation(pose.f, pose.p),
                    "f": np.array(pose.f),
                    "p": np.array(pose.p),
                }
        if name == "hand":
            return {"length": self.arm.hand_length, "depth": self.arm.hand_depth}
        if name == "shoulder":
            return {"position": np.array(self.arm.shoulder_centre)}
        if name == "arm_reach":
            return self.arm.l_u + self.arm.l_f
        known = [b.name for b in scene.bodies] + [p.name for p in scene.named_poses]
        known += ["hand", "shoulder", "arm_reach"]
        raise LookupError(f"{name!r}; known: {', '.join(known)}")

    def call(self, function: str, args: tuple[object, ...]) -> object:
        if function == "position":
            (body,) = self._bodies(function, args, 1)
            return np.array(body.pose.position)
        if function == "top":
            (body,) = self._bodies(function, args, 1)
            return self._surface(body, np.array([0.0, 0.0, 1.0]))
        if function == "side":
            if len(args) != 2:
                raise ValueError(f"side(x, direction) takes 2 arguments, got {len(args)}")
            (body,) = self._bodies(function, args[:1], 1)
            return self._surface(body, _unit(args[1]))
        raise LookupError(function)

    # -- helpers -----------------------------------------------------------------------
    @staticmethod
    def _pose_fields(pose: Pose) -> dict[str, object]:
        rotation = pose.rotation
        return {
            "position": np.array(pose.position),
            "Ow": Orientation.from_matrix(rotation),
            "f": rotation[:, 0].copy(),
            "p": rotation[:, 1].copy(),
        }

    def _bodies(self, function: str, args: tuple[object, ...], count: int) -> list[Any]:
        if len(args) != count:
            raise ValueError(f"{function}() takes {count} argument(s), got {len(args)}")
        bodies = []
        for arg in args:
            if not isinstance(arg, str):
                what = "a named pose's fields" if isinstance(arg, dict) else repr(arg)
                raise ValueError(f"{function}() takes a scene body's name, got {what}")
            try:
                bodies.append(self.scene.body(arg))
            except Exception:
                known = ", ".join(b.name for b in self.scene.bodies)
                raise ValueError(
                    f"{function}({arg}): no scene body {arg!r}; the scene has: {known}"
                ) from None
        return bodies

    @staticmethod
    def _surface(body: Any, direction: np.ndarray) -> np.ndarray:
        """The centre of the face of `body` facing `direction` (boxes), or the surface point
        along it (round shapes)."""
        rotation = body.pose.rotation
        centre = np.array(body.pose.position)
        shape = body.shape
        local = rotation.T @ direction
        if isinstance(shape, Box):
            axis = int(np.argmax(np.abs(local)))
            offset = np.zeros(3)
            offset[axis] = np.sign(local[axis]) * shape.size[axis] / 2.0
            return centre + rotation @ offset
        if isinstance(shape, Sphere):
            return centre + shape.radius * direction
        if isinstance(shape, Cylinder | Capsule):
            half = shape.length / 2.0 + (shape.radius if isinstance(shape, Capsule) else 0.0)
            if abs(local[2]) >= np.linalg.norm(local[:2]):  # an end
                return centre + rotation @ np.array([0.0, 0.0, np.sign(local[2]) * half])
            radial = np.array([local[0], local[1], 0.0]) / np.linalg.norm(local[:2])
            return centre + rotation @ (shape.radius * radial)
        raise ValueError(f"no surface for a {type(shape).__name__}")


def _relative_wrist(primitive: Primitive | None, shoulder: np.ndarray) -> Primitive | None:
    """A P_w goal written in the base frame, made relative to the shoulder centre."""
    if primitive is None:
        return None
    basics = []
    for basic in primitive.basics:
        if basic.variable is StateVariable.P_W and isinstance(basic.goal, Position):
            goal = Position(tuple((basic.goal.array - shoulder).tolist()))
            basic = replace(basic, goal=goal)
        basics.append(basic)
    return Primitive(tuple(basics))


def ground_constraints(
    goal: GoalConstraint,
    path: PathConstraint,
    arm: Arm,
    scene: Scene,
    binding: Mapping[str, str],
    q_start: np.ndarray | None = None,
) -> tuple[GoalConstraint, PathConstraint]:
    """GC(A), PC(A) with every expression evaluated in `scene`, P_w goals made
    shoulder-relative: to S at `q_start` (the action's start) when given — on an arm whose
    shoulder axes miss S moves with q1, q2 (`a2ml_tamp.arm.centres`) — else to
    `arm.shoulder_centre`. Errors (unknown names, bad values) are located InputErrors."""
    resolver = SceneResolver(arm, scene, binding)
    goal = ground(goal, resolver)
    path = ground(path, resolver)
    shoulder = np.asarray(arm.shoulder_centre if q_start is None else arm.pose(q_start).shoulder)
    goal = GoalConstraint(
        _relative_wrist(goal.primary, shoulder), _relative_wrist(goal.secondary, shoulder)
    )
    return goal, path
