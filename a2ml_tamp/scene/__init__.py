"""The scene layer: obstacles, the arm's collision geometry, distances, trajectory validation.

    scene = load_scene("table.scene.yaml")          # or scene_from_data(dict)
    world = CollisionWorld(arm, scene)               # built once, queried often
    world.distances(q)        # DistanceSet: distances, witness points, normals of all pairs
    world.clearance(q), world.in_collision(q)
    world.distance_rows(q, influence)                # (d, J_d, pairs) with ḋ = J_d Q'
    report = validate_trajectory(arm, world, trajectory)   # limits + collisions at 5 mm

Everything is in the arm's base frame (z up), metres, radians.
"""

from a2ml_tamp.scene.collision import CollisionWorld
from a2ml_tamp.scene.distance_set import BodyPair, DistanceRows, DistanceSet
from a2ml_tamp.scene.pose import Pose
from a2ml_tamp.scene.scene import (
    NamedPose,
    Obstacle,
    Scene,
    SceneObject,
    load_scene,
    scene_from_data,
    scene_from_text,
)
from a2ml_tamp.scene.shapes import Box, Capsule, Cylinder, Shape, Sphere
from a2ml_tamp.scene.validate import (
    ValidationReport,
    Violation,
    validate_configuration,
    validate_trajectory,
)

__all__ = [
    "BodyPair",
    "Box",
    "Capsule",
    "CollisionWorld",
    "Cylinder",
    "DistanceRows",
    "DistanceSet",
    "NamedPose",
    "Obstacle",
    "Pose",
    "Scene",
    "SceneObject",
    "Shape",
    "Sphere",
    "ValidationReport",
    "Violation",
    "load_scene",
    "scene_from_data",
    "scene_from_text",
    "validate_configuration",
    "validate_trajectory",
]
