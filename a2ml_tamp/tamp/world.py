"""The geometric world state carried through a plan.

The scene with every object where the plan has left it, the objects in the hand (with
their placement in the hand frame) and the arm's configuration. An action that carries an
object (held, or pushed: `@carries`) moves it rigidly with the hand frame while it runs
(that is how its collisions are checked), and it ends where the hand leaves it:

- a held object ends at the hand's final pose times its placement (it goes where the hand
  goes, lifted or not);
- a pushed object — carried but not held — that rests on a support when the action starts
  (touches a scene body within SUPPORT_CONTACT) slides on that support: it ends where the
  hand's final pose puts it in the horizontal plane, turned about the vertical by the
  hand's turn about the vertical, at its old height and tilt. A hand that rises or sinks
  a little along the face it pushes (an elbow sweep about a tilted axis does) does not
  lift the object off the table or press it into it.

`@grasps` makes an object held from the end of the action, `@releases` lets it go where it
is, `@removes` takes it out of the scene (dropped into a bin). Later actions see every
object where the earlier ones left it.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field, replace

import numpy as np

from a2ml_tamp.arm import Arm
from a2ml_tamp.scene import CollisionWorld, Pose, Scene

SUPPORT_CONTACT = 1e-3  # [m] an object this close to a body (either side) touches it: rests on it


@dataclass(frozen=True, eq=False)
class WorldState:
    """Scene (base frame), held objects (name → placement in the hand frame), and q."""

    scene: Scene
    q: np.ndarray
    held: Mapping[str, Pose] = field(default_factory=dict)

    @classmethod
    def initial(cls, arm: Arm, scene: Scene, q: np.ndarray) -> WorldState:
        """The start: objects the scene lists as `held` are in the hand; their `pose` in
        the scene file is their placement in the hand frame."""
        q = np.asarray(q, dtype=float)
        hand = hand_pose(arm, q)
        held = {name: scene.object(name).pose for name in scene.held}
        for name, placement in held.items():
            scene = scene.with_object_pose(name, hand @ placement)
        return cls(scene, q, held)

    def collision_world(self, arm: Arm, carrying: Iterable[str] = ()) -> CollisionWorld:
        """A collision world of this state, with held objects — and `carrying` (objects
        this action moves with the hand, placed as they are now) — attached to the hand.

        An object that moves with the hand from where it rests (a box pushed along the table
        it stands on, a cup just grasped on its shelf) touches its support: the pairs of an
        attached object with the bodies it touches now (within `SUPPORT_CONTACT`, either
        side: touching, not cutting into them) are not watched during the action."""
        carrying = [name for name in carrying if name not in self.held]
        world = self._attached(arm, carrying, ())
        attached = {*self.held, *carrying}
        if not attached:
            return world
        distances = world.distances(self.q)
        supports = {
            (pair.arm_body, pair.other_body)
            for d, pair in zip(distances.distance, distances.pairs, strict=True)
            if pair.kind == "held"
            and pair.arm_body in attached
            and abs(d) < SUPPORT_CONTACT
            and pair.other_body in {b.name for b in self.scene.bodies}
        }
        return self._attached(arm, carrying, tuple(supports)) if supports else world

    def _attached(
        self, arm: Arm, carrying: list[str], exclude: tuple[tuple[str, str], ...]
    ) -> CollisionWorld:
        world = CollisionWorld(arm, self.scene, exclude=exclude)
        for name, placement in self.held.items():
            world.attach(name, placement)
        for name in carrying:
            world.attach(name, world.grasp_placement(name, self.q))
        return world

    def supported(self, arm: Arm, name: str) -> tuple[str, ...]:
        """The scene bodies object `name` touches now (within SUPPORT_CONTACT, either side):
        what it rests on (or leans against)."""
        if name in self.held:
            return ()
        world = self._attached(arm, [name], ())
        distances = world.distances(self.q)
        bodies = {b.name for b in self.scene.bodies}
        return tuple(
            sorted(
                {
                    pair.other_body
                    for d, pair in zip(distances.distance, distances.pairs, strict=True)
                    if pair.kind == "held"
                    and pair.arm_body == name
                    and abs(d) < SUPPORT_CONTACT
                    and pair.other_body in bodies
                }
            )
        )

    def carried_placements(self, arm: Arm, carrying: Iterable[str]) -> dict[str, Pose]:
        """Placements in the hand frame of every object that moves with the hand now."""
        world = CollisionWorld(arm, self.scene)
        out = dict(self.held)
        for name in carrying:
            if name not in out:
                out[name] = world.grasp_placement(name, self.q)
        return out

    def after(
        self,
        arm: Arm,
        q_final: np.ndarray,
        *,
        carried: Mapping[str, Pose],
        grasps: Iterable[str] = (),
        releases: Iterable[str] = (),
        removes: Iterable[str] = (),
    ) -> WorldState:
        """The state after an action that ended at q_final, having moved `carried`
        (placements in the hand frame) with the hand."""
        q_final = np.asarray(q_final, dtype=float)
        hand = hand_pose(arm, q_final)
        scene = self.scene
        for name, placement in carried.items():
            pose = hand @ placement
            if name not in self.held and self.supported(arm, name):
                pose = slid(self.scene.object(name).pose, pose)
            scene = scene.with_object_pose(name, pose)
        held = dict(self.held)
        for name in releases:
            held.pop(name, None)
        grasp_world = CollisionWorld(arm, scene)
        for name in grasps:
            held[name] = grasp_world.grasp_placement(name, q_final)
        for name in removes:
            held.pop(name, None)
            scene = scene.without_object(name)
        scene = scene.with_held(tuple(held))
        return replace(self, scene=scene, q=q_final, held=held)

    def object_poses(self) -> dict[str, Pose]:
        return {o.name: o.pose for o in self.scene.objects}


def slid(start: Pose, carried: Pose) -> Pose:
    """Where an object resting at `start` ends when pushed along its (horizontal) support
    to where the hand would carry it rigidly (`carried`): the carried x, y, the start z,
    and the start orientation turned about the vertical by the yaw that best matches the
    carried turn (the rotation about z nearest R_carried R_startᵀ)."""
    turn = carried.rotation @ start.rotation.T
    yaw = float(np.arctan2(turn[1, 0] - turn[0, 1], turn[0, 0] + turn[1, 1]))
    c, s = np.cos(yaw), np.sin(yaw)
    about_z = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
    x, y, _ = carried.position
    return Pose.from_rotation((x, y, start.position[2]), about_z @ start.rotation)


def hand_pose(arm: Arm, q: np.ndarray) -> Pose:
    """The hand frame's pose (base frame) at q."""
    pose = arm.pose(q)
    return Pose.from_rotation(pose.hand_position, pose.hand_rotation)
