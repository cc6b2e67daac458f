"""Branch and bound of `clearance` on mesh worlds: the bounding spheres contain their shapes,
the sphere bounds are lower bounds of every pair's signed distance, and the culled minimum is
the minimum of coal's distances computed pair by pair outside the world (fresh placements and
requests), with and without penetration, moved and held objects included."""

from __future__ import annotations

import itertools
import sys
from pathlib import Path

import coal
import numpy as np
import pinocchio as pin
import pytest

from a2ml_tamp.arm import load_arm
from a2ml_tamp.scene import Box, CollisionWorld, Cylinder, Obstacle, Pose, Scene, SceneObject
from a2ml_tamp.scene import collision as collision_module
from a2ml_tamp.scene.collision import GJK_TOLERANCE, HULL_EPA_TOLERANCE, _local_sphere

SEPARATED_TOLERANCE = 1e-9  # [m] GJK at 1e-10: warm starts differ between the two computations
PENETRATION_TOLERANCE = 4 * HULL_EPA_TOLERANCE  # [m] EPA's depths, to its tolerance


def _cluttered(arm, count: int, seed: int) -> Scene:
    """`count` boxes and cylinders 0.15–0.6 m from the shoulder, and one free box."""
    rng = np.random.default_rng(seed)
    bodies = []
    for k in range(count):
        size = rng.uniform(0.02, 0.12, 3)
        shape = Box(tuple(size)) if k % 2 else Cylinder(size[0] / 2, size[1] * 3)
        direction = rng.normal(size=3)
        direction /= np.linalg.norm(direction)
        centre = arm.shoulder_centre + rng.uniform(0.15, 0.6) * direction
        bodies.append(
            Obstacle(f"obstacle_{k}", shape, Pose.from_xyz_rpy(centre, rng.uniform(-3, 3, 3)))
        )
    item = SceneObject(
        "part",
        Box((0.04, 0.04, 0.1)),
        Pose.from_xyz_rpy(arm.shoulder_centre + np.array([0.3, -0.2, 0.0])),
    )
    return Scene(obstacles=tuple(bodies), objects=(item,))


@pytest.fixture(scope="module")
def mesh_arm():
    return load_arm("g1_right_arm")  # its links' collision meshes, as convex hulls


def _independent_distances(world: CollisionWorld, q: np.ndarray) -> np.ndarray:
    """Every watched pair's signed distance by coal.distance, pair by pair, with placements
    from a fresh GeometryData and fresh requests (no cached guess)."""
    model, geometry = world.arm.model, world._geometry
    data, geometry_data = model.createData(), geometry.createData()
    pin.updateGeometryPlacements(model, data, geometry, geometry_data, q)
    out = []
    for pair in geometry.collisionPairs:
        shapes, transforms = [], []
        for index in (pair.first, pair.second):
            placement = geometry_data.oMg[index]
            shapes.append(geometry.geometryObjects[index].geometry)
            transforms.append(coal.Transform3s(placement.rotation, placement.translation))
        request, result = coal.DistanceRequest(), coal.DistanceResult()
        request.gjk_tolerance = GJK_TOLERANCE
        request.epa_tolerance = HULL_EPA_TOLERANCE
        out.append(
            coal.distance(shapes[0], transforms[0], shapes[1], transforms[1], request, result)
        )
    return np.array(out)


def _check_against_independent(world: CollisionWorld, qs: np.ndarray) -> tuple[int, int]:
    """Assert clearance and the sphere bounds against `_independent_distances` at every q;
    (separated, penetrating) counts of the minima."""
    separated = penetrating = 0
    for q in qs:
        exact = _independent_distances(world, q)
        clearance, index = world.closest_pair(q)
        least = float(exact.min())
        tolerance = SEPARATED_TOLERANCE if least > 0.0 else PENETRATION_TOLERANCE
        assert clearance == pytest.approx(least, abs=tolerance)
        assert exact[index] == pytest.approx(least, abs=2 * tolerance)  # the closest pair
        bounds = world._sphere_bounds()  # at q's placements (closest_pair updated them)
        assert np.all(bounds <= exact + SEPARATED_TOLERANCE)
        separated, penetrating = separated + (least > 0.0), penetrating + (least <= 0.0)
    return separated, penetrating


def test_culled_clearance_is_the_minimum_of_every_pair(mesh_arm):
    world = CollisionWorld(mesh_arm, _cluttered(mesh_arm, 10, 3))
    assert world._culled and world._placements is not None
    rng = np.random.default_rng(1)
    qs = rng.uniform(mesh_arm.lower + 0.05, mesh_arm.upper - 0.05, size=(120, 7))
    separated, penetrating = _check_against_independent(world, qs)
    assert separated > 20 and penetrating > 20  # both cases are exercised


def test_the_benchmark_s_hull_arm_among_ten_obstacles(tmp_path):
    """benchmarks/real_robots.py's case: COMAN's capsules as 162-vertex hulls among the
    benchmark's 10 obstacles, random q (about 3 in 10 penetrate)."""
    sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "benchmarks"))
    from real_robots import meshed_coman
    from scene_distances import random_scene

    capsules = load_arm("coman_right_arm")
    world = CollisionWorld(
        meshed_coman(tmp_path), random_scene(capsules, 10, np.random.default_rng(10))
    )
    assert world._culled and len(world.pairs) == 34
    rng = np.random.default_rng(0)
    qs = rng.uniform(capsules.lower + 0.05, capsules.upper - 0.05, size=(150, 7))
    separated, penetrating = _check_against_independent(world, qs)
    assert separated > 60 and penetrating > 20


def test_a_few_pairs_are_culled_too(mesh_arm):
    """A world just over `CULLED_PAIR_COUNT` pairs (one obstacle) is culled and exact."""
    world = CollisionWorld(mesh_arm, Scene(obstacles=_cluttered(mesh_arm, 1, 4).obstacles))
    assert world._culled and len(world.pairs) >= collision_module.CULLED_PAIR_COUNT
    rng = np.random.default_rng(2)
    qs = rng.uniform(mesh_arm.lower + 0.05, mesh_arm.upper - 0.05, size=(60, 7))
    _check_against_independent(world, qs)


def test_moved_and_held_objects_keep_the_bounds_exact(mesh_arm):
    world = CollisionWorld(mesh_arm, _cluttered(mesh_arm, 6, 5))
    rng = np.random.default_rng(3)
    qs = rng.uniform(mesh_arm.lower + 0.05, mesh_arm.upper - 0.05, size=(30, 7))
    world.set_object_pose(
        "part",
        Pose.from_xyz_rpy(
            mesh_arm.shoulder_centre + np.array([0.25, -0.1, -0.15]), [0.3, 0.2, 0.1]
        ),
    )
    _check_against_independent(world, qs)
    q = mesh_arm.home
    world.attach("part", Pose.from_xyz_rpy([0.0, 0.0, 0.08]))
    assert world._culled and any(pair.kind == "held" for pair in world.pairs)
    _check_against_independent(world, qs)
    world.detach("part", q)
    _check_against_independent(world, qs[:10])


def test_the_accessor_fallback_gives_the_same_bounds(mesh_arm, monkeypatch):
    scene = _cluttered(mesh_arm, 10, 3)
    viewed = CollisionWorld(mesh_arm, scene)
    monkeypatch.setattr(collision_module, "_alias_placements", lambda geometry_data: None)
    fallback = CollisionWorld(mesh_arm, scene)
    assert fallback._placements is None and viewed._placements is not None
    rng = np.random.default_rng(4)
    for q in rng.uniform(mesh_arm.lower, mesh_arm.upper, size=(20, 7)):
        assert fallback.clearance(q) == pytest.approx(
            viewed.clearance(q), abs=PENETRATION_TOLERANCE
        )
        np.testing.assert_allclose(fallback._sphere_bounds(), viewed._sphere_bounds(), atol=1e-12)


def _extreme_points(geometry) -> np.ndarray:
    """Points of a primitive that are farthest from its centre (corners, tips, rims)."""
    if isinstance(geometry, coal.Box):
        return np.array(list(itertools.product(*[(-h, h) for h in geometry.halfSide])))
    if isinstance(geometry, coal.Capsule):
        return np.array(
            [
                [0.0, 0.0, geometry.halfLength + geometry.radius],
                [0.0, 0.0, -geometry.halfLength - geometry.radius],
            ]
        )
    if isinstance(geometry, coal.Cylinder):
        angles = np.linspace(0.0, 2 * np.pi, 16, endpoint=False)
        rim = np.column_stack([geometry.radius * np.cos(angles), geometry.radius * np.sin(angles)])
        return np.array(
            [[x, y, z] for x, y in rim for z in (-geometry.halfLength, geometry.halfLength)]
        )
    if isinstance(geometry, coal.Sphere):
        return np.array([[0.0, 0.0, geometry.radius], [geometry.radius, 0.0, 0.0]])
    return np.asarray(geometry.points(), dtype=float)  # a hull: its vertices


@pytest.mark.parametrize(
    "geometry",
    [coal.Box(0.1, 0.2, 0.3), coal.Capsule(0.05, 0.2), coal.Cylinder(0.04, 0.3), coal.Sphere(0.07)],
    ids=["box", "capsule", "cylinder", "sphere"],
)
def test_a_primitive_s_sphere_contains_it_tightly(geometry):
    centre, radius = _local_sphere(geometry)
    reach = np.linalg.norm(_extreme_points(geometry) - centre, axis=1)
    assert reach.max() <= radius + 1e-15
    assert reach.max() == pytest.approx(radius, abs=1e-12)  # tight: the farthest point


def test_every_hull_vertex_is_inside_its_sphere(mesh_arm):
    hulls = [
        item.geometry
        for item in mesh_arm.collision_model.geometryObjects
        if isinstance(item.geometry, coal.ConvexBase)
    ]
    assert len(hulls) >= 5
    for hull in hulls:
        centre, radius = _local_sphere(hull)
        reach = np.linalg.norm(np.asarray(hull.points()) - centre, axis=1)
        assert reach.max() <= radius + 1e-15
        hull.computeLocalAABB()
        assert radius <= hull.aabb_radius  # never looser than the AABB's half-diagonal
