"""The scene layer: obstacles, the arm's collision geometry, distances, trajectory validation.

    scene = load_scene("table.scene.yaml")          # or scene_from_data(dict)

Everything is in the arm's base frame (z up), metres, radians.
"""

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

__all__ = [
    "Box",
    "Capsule",
    "Cylinder",
    "NamedPose",
    "Obstacle",
    "Pose",
    "Scene",
    "SceneObject",
    "Shape",
    "Sphere",
    "load_scene",
    "scene_from_data",
    "scene_from_text",
]
