"""The collision world of one arm in one scene: distances, witness points, their Jacobians.

The project's only importer of coal. A `CollisionWorld` is built once from an `Arm` and a
`Scene`: one pinocchio GeometryModel holding the arm's URDF collision shapes (links and the
torso on the mount) and every obstacle and object of the scene on the universe (base frame).
Queries then cost no allocation of models: forward kinematics, geometry placements and
coal's narrow phase run in C++ over all watched pairs in one call, and the results are read
in bulk (below).

Watched pairs (see `distance_set` for the sign and direction conventions):
  * every moving arm link × every obstacle and free object;
  * self pairs: every two arm bodies (links and the torso) except
      - two shapes on the same body (pinocchio joint), or on adjacent bodies (joints j, j + 1:
        links connected by one joint; the torso is joint 0, so it is adjacent to joint 1's
        link),
      - pairs already touching or penetrating (distance <= 0) at the arm's home configuration
        (shapes that overlap by construction around a joint),
      - pairs named in `exclude` (and in the descriptor's `collision_exclude`, once the arm
        descriptor carries it), by body name;
  * a held object (`attach`) × every obstacle and free object, and × every arm body that is
    neither on the holding body nor adjacent to it (its pairs with the hand disappear).
Object × object and obstacle × obstacle pairs are not watched (neither moves).

Cost: coal's narrow phase for one primitive pair is far cheaper in C++ than a numpy call
here, so on primitive worlds every query runs coal over all pairs in one C++ call and touches
the results with a handful of numpy calls (measured by `benchmarks/scene_distances.py`). A
pair with a hull costs several times a primitive pair (more so when it penetrates: EPA), so
mesh worlds of `CULLED_PAIR_COUNT` pairs or more answer `clearance` by branch and bound over
bounding spheres (`_closest_culled`) and `distance_rows` by their culling; the spheres' centres
are read from a view of pinocchio's geometry placements (one matrix product per query, not
one accessor call per body).

Bulk reading: coal stores each pair's result (distance, normal, both nearest points) in a
std::vector in GeometryData. The world maps that memory once as one strided numpy view
(n, 10), after checking, value by value, that the view agrees with the bindings' own
accessors; if the layout ever disagrees (another coal build), it falls back to the
accessors, which are correct but slower.

One world holds one pinocchio Data: do not share it between threads.
"""

from __future__ import annotations

import ctypes
import math
from collections.abc import Iterable
from dataclasses import dataclass

import coal
import numpy as np
import pinocchio as pin

from a2ml_tamp.arm import Arm
from a2ml_tamp.errors import A2mlError, InputError, UnknownNameError
from a2ml_tamp.scene.distance_set import BodyPair, DistanceRows, DistanceSet
from a2ml_tamp.scene.pose import Pose
from a2ml_tamp.scene.scene import Scene
from a2ml_tamp.scene.shapes import Box, Capsule, Cylinder, Shape, Sphere

_PRIMITIVES = (coal.Box, coal.Sphere, coal.Capsule, coal.Cylinder, coal.Cone, coal.Ellipsoid)
_RESULT_DOUBLES = 10  # min_distance, normal (3), nearest point on o1 (3), on o2 (3)
GJK_TOLERANCE = 1e-10
"""coal's GJK/EPA tolerance [m] for distances (its default, 1e-6, lets curved shapes' distances
jitter by ~1e-6 between nearby configurations, which spoils their derivatives)."""
HULL_EPA_TOLERANCE = 1e-6
"""coal's EPA tolerance [m] for the penetration depths of worlds with hulls (its default). At
GJK's 1e-10, EPA runs out of iterations on some hull pairs and answers −DBL_MAX (6 of 500
random COMAN-hull configurations among 10 obstacles); primitives keep GJK_TOLERANCE."""

_LEVI_CIVITA = np.zeros((3, 3, 3))
for _i, _j, _k in ((0, 1, 2), (1, 2, 0), (2, 0, 1)):
    _LEVI_CIVITA[_i, _j, _k] = 1.0
    _LEVI_CIVITA[_i, _k, _j] = -1.0
# G = _JACOBIAN_TERMS @ J (12 × 7): rows 0-2 the linear Jacobian, rows 3 + 3y + z the sums
# Σ_x ε_xyz ω_x, so that for a line (p, n): nᵀ v + (p × n)ᵀ ω = ([1, p] ⊗ n) · G
_JACOBIAN_TERMS = np.zeros((12, 6))
_JACOBIAN_TERMS[0:3, 0:3] = np.eye(3)
_JACOBIAN_TERMS[3:12, 3:6] = _LEVI_CIVITA.transpose(1, 2, 0).reshape(9, 3)


def coal_shape(shape: Shape) -> coal.CollisionGeometry:
    """The coal geometry of a scene shape (coal takes full lengths, radii, axis along z)."""
    if isinstance(shape, Box):
        return coal.Box(*shape.size)
    if isinstance(shape, Cylinder):
        return coal.Cylinder(shape.radius, shape.length)
    if isinstance(shape, Sphere):
        return coal.Sphere(shape.radius)
    if isinstance(shape, Capsule):
        return coal.Capsule(shape.radius, shape.length)
    raise A2mlError(f"no coal geometry for shape {shape!r}")


def _se3(pose: Pose) -> pin.SE3:
    return pin.SE3(pose.rotation, pose.translation)


def _pose(placement: pin.SE3) -> Pose:
    return Pose.from_rotation(placement.translation, placement.rotation)


def _outer_radius(geometry: coal.CollisionGeometry) -> float:
    """Radius [m] of a sphere about the geometry's frame origin that contains it."""
    geometry.computeLocalAABB()
    return float(np.linalg.norm(geometry.aabb_center)) + float(geometry.aabb_radius)


def _local_sphere(geometry: coal.CollisionGeometry) -> tuple[np.ndarray, float]:
    """(centre in the geometry's frame, radius) of a sphere containing the geometry: about its
    AABB's centre, the farthest vertex of a hull, a capsule's tip, a cylinder's rim (tighter
    than the AABB's half-diagonal), else the AABB's half-diagonal."""
    geometry.computeLocalAABB()
    centre = np.array(geometry.aabb_center, dtype=float)
    radius = float(geometry.aabb_radius)
    if not isinstance(geometry, coal.ShapeBase):  # a BVH (exact mesh): its AABB
        return centre, radius
    swept = float(geometry.getSweptSphereRadius())
    if isinstance(geometry, coal.ConvexBase):
        points = np.asarray(geometry.points(), dtype=float).reshape(-1, 3)
        if points.size:
            tight = float(np.sqrt(((points - centre) ** 2).sum(axis=1).max()))
            radius = min(radius, tight + swept)
    elif isinstance(geometry, coal.Capsule):
        tight = float(np.linalg.norm(centre)) + geometry.halfLength + geometry.radius
        radius = min(radius, tight + swept)
    elif isinstance(geometry, coal.Cylinder):
        tight = float(np.linalg.norm(centre)) + math.hypot(geometry.halfLength, geometry.radius)
        radius = min(radius, tight + swept)
    return centre, radius


def _alias_placements(geometry_data: pin.GeometryData) -> np.ndarray | None:
    """A (G, 3, 4) view [R | t] of the geometry placements oMg that pinocchio's
    updateGeometryPlacements writes (each SE3 stores its rotation column-major, then its
    translation: 12 doubles, the 3 × 4 matrix [R | t] column-major), or None if the memory
    layout is not that one. Checked against the accessors."""
    placements = geometry_data.oMg
    count = len(placements)
    if count == 0:
        return None
    rotations = [placements[k].rotation for k in range(count)]
    translations = [placements[k].translation for k in range(count)]
    if any(a.flags.owndata or a.dtype != np.float64 for a in rotations + translations):
        return None
    address = lambda a: a.__array_interface__["data"][0]  # noqa: E731
    starts = [address(r) for r in rotations]
    stride = starts[1] - starts[0] if count > 1 else 96
    if (
        stride < 96
        or any(start != starts[0] + k * stride for k, start in enumerate(starts))
        or any(address(t) != start + 72 for t, start in zip(translations, starts, strict=True))
        or any(r.strides != (8, 24) for r in rotations)
    ):
        return None
    doubles = ((count - 1) * stride) // 8 + 12
    flat = np.ctypeslib.as_array((ctypes.c_double * doubles).from_address(starts[0]))
    view = np.lib.stride_tricks.as_strided(flat, (count, 3, 4), (stride, 8, 24))
    for k in range(count):
        expected = np.column_stack([placements[k].rotation, placements[k].translation])
        if not np.array_equal(view[k], expected):
            return None
    return view


CULLED_PAIR_COUNT = 8
"""Worlds with mesh bodies (hulls or BVHs) and at least this many pairs answer `clearance` and
`distance_rows` with bounding-sphere culling (`_closest_culled`); below it, the numpy work of
the bounds (about 5 µs) costs more than the pairs it skips (COMAN as hulls: all pairs and
culled cost alike at 7 pairs, culling wins from 10; `benchmarks/real_robots.py`)."""


@dataclass
class _Body:
    """A geometry of the world's GeometryModel: its index, name, kind and the joint moving it."""

    index: int
    name: str
    kind: str  # "arm", "obstacle" or "object"
    joint: int
    link: str = ""  # the URDF link of an arm body (its name, or that of its geometry)


def _alias_results(geometry_data: pin.GeometryData) -> np.ndarray | None:
    """A (P, 10) view [distance, normal, point on o1, point on o2] of coal's distance results,
    or None if the memory layout is not the expected one. Checked against the accessors, so
    call it after one distance computation."""
    results = list(geometry_data.distanceResults)
    if not results:
        return np.empty((0, _RESULT_DOUBLES))
    normals = [result.normal for result in results]  # views into the results (not copies)
    if any(normal.flags.owndata or normal.dtype != np.float64 for normal in normals):
        return None
    addresses = [normal.__array_interface__["data"][0] for normal in normals]
    stride = addresses[1] - addresses[0] if len(addresses) > 1 else 8 * _RESULT_DOUBLES
    if stride < 8 * _RESULT_DOUBLES or any(
        address != addresses[0] + k * stride for k, address in enumerate(addresses)
    ):
        return None
    start = addresses[0] - 8  # min_distance precedes the normal
    count = ((len(results) - 1) * stride) // 8 + _RESULT_DOUBLES
    flat = np.ctypeslib.as_array((ctypes.c_double * count).from_address(start))
    view = np.lib.stride_tricks.as_strided(
        flat, shape=(len(results), _RESULT_DOUBLES), strides=(stride, 8)
    )
    for row, result in zip(view, results, strict=True):
        expected = np.concatenate(
            [
                [result.min_distance],
                result.normal,
                result.getNearestPoint1(),
                result.getNearestPoint2(),
            ]
        )
        if not np.array_equal(row, expected):
            return None
    return view


ADVANCE_TOLERANCE = 1e-6
"""[m] taken off the computed distances before `CollisionWorld.clear_along` proves states
clear by them (coal's distances are exact to its GJK/EPA tolerance, at most this)."""
_ADVANCE_CHUNK = 8
"""States `CollisionWorld.clear_along` bounds at once past a reference state (then four
times as many while all of them are proven clear)."""


class CollisionWorld:
    """Distances between an arm and a scene (and the arm and itself), in the base frame.

    `arm`: the arm (its model is shared, its collision model copied, neither modified);
    `scene`: obstacles and objects (default: none); `exclude`: extra pairs of body names
    never to watch (arm bodies by link name, scene bodies by name).
    """

    def __init__(
        self,
        arm: Arm,
        scene: Scene | None = None,
        *,
        exclude: Iterable[tuple[str, str]] = (),
    ) -> None:
        scene = Scene() if scene is None else scene
        if not isinstance(scene, Scene):
            raise A2mlError(f"a CollisionWorld needs a Scene, got {type(scene).__name__}")
        self.arm = arm
        self._model = arm.model
        self._data = arm.model.createData()
        if arm.model.njoints != 8 or any(
            arm.model.parents[j] != j - 1 for j in range(1, arm.model.njoints)
        ):
            raise A2mlError("the collision world expects a serial chain of joints 1..7")
        self._scene = scene
        self._geometry = arm.collision_model.copy()
        self._bodies: list[_Body] = []
        self._add_arm_bodies()
        self._add_scene_bodies(scene)
        self._by_name = {body.name: body for body in self._bodies}
        self._outer = np.array(
            [_outer_radius(item.geometry) for item in self._geometry.geometryObjects]
        )
        self._held: dict[str, tuple[str, Pose]] = {}
        self._radii: np.ndarray | None = None  # motion_radii, kept until the held set changes
        # the arm's own exclusions name URDF links (checked when the arm was loaded); links
        # without collision geometry simply have no pair
        self._link_exclude = {frozenset(pair) for pair in arm.collision_exclude}
        self._exclude = self._checked_exclusions(exclude)
        self.excluded_self_pairs: tuple[tuple[str, str, str], ...] = ()
        """(body, body, reason) of every arm self pair not watched; reason: 'same body',
        'adjacent', 'excluded' or 'touching at home'."""
        self._self_pairs = self._choose_self_pairs()
        self._build_pairs()

    # ------------------------------------------------------------------ construction
    def _add_arm_bodies(self) -> None:
        """The arm's collision bodies, named by their link (by the geometry's own name when
        a link has several)."""
        link_counts: dict[int, int] = {}
        for item in self._geometry.geometryObjects:
            link_counts[item.parentFrame] = link_counts.get(item.parentFrame, 0) + 1
        for index, item in enumerate(self._geometry.geometryObjects):
            link = self._model.frames[item.parentFrame].name
            name = link if link_counts[item.parentFrame] == 1 else item.name
            self._bodies.append(_Body(index, name, "arm", int(item.parentJoint), link))

    def _add_scene_bodies(self, scene: Scene) -> None:
        """The scene's obstacles and objects, fixed in the base frame; none may take the
        name of an arm body."""
        arm_names = {body.name for body in self._bodies}
        for body in scene.bodies:
            if body.name in arm_names:
                raise InputError(
                    f"scene body {body.name!r} has the name of one of the arm's bodies "
                    f"({', '.join(sorted(arm_names))}); rename it"
                )
            index = self._geometry.addGeometryObject(
                pin.GeometryObject(body.name, 0, 0, _se3(body.pose), coal_shape(body.shape))
            )
            self._bodies.append(_Body(int(index), body.name, body.kind, 0))

    def _checked_exclusions(self, exclude: Iterable[tuple[str, str]]) -> set[frozenset[str]]:
        """The user's excluded pairs: two distinct bodies of this world each."""
        excluded: set[frozenset[str]] = set()
        for pair in exclude:
            names = tuple(pair)
            if len(names) != 2 or names[0] == names[1]:
                raise A2mlError(f"an excluded pair names two bodies, got {pair!r}")
            for name in names:
                if name not in self._by_name:
                    raise UnknownNameError("body", name, sorted(self._by_name))
            excluded.add(frozenset(names))
        return excluded

    def _arm_bodies(self) -> list[_Body]:
        return [body for body in self._bodies if body.kind == "arm"]

    def _choose_self_pairs(self) -> list[tuple[int, int]]:
        """(B, A) geometry indices of the watched self pairs; B on the body nearer the mount."""
        candidates: list[tuple[_Body, _Body]] = []
        excluded: list[tuple[str, str, str]] = []
        bodies = self._arm_bodies()
        for i, first in enumerate(bodies):
            for second in bodies[i + 1 :]:
                low, high = sorted((first, second), key=lambda body: body.joint)
                if low.joint == high.joint:
                    excluded.append((low.name, high.name, "same body"))
                elif high.joint - low.joint == 1:
                    excluded.append((low.name, high.name, "adjacent"))
                elif (
                    frozenset((low.name, high.name)) in self._exclude
                    or frozenset((low.link, high.link)) in self._link_exclude
                ):
                    excluded.append((low.name, high.name, "excluded"))
                else:
                    candidates.append((low, high))
        kept = []
        if candidates:
            probe = self._geometry.copy()
            probe.removeAllCollisionPairs()
            for low, high in candidates:
                probe.addCollisionPair(pin.CollisionPair(low.index, high.index))
            probe_data = probe.createData()
            pin.computeDistances(self._model, self._data, probe, probe_data, self.arm.home)
            for (low, high), result in zip(candidates, probe_data.distanceResults, strict=True):
                if result.min_distance <= 0.0:
                    excluded.append((low.name, high.name, "touching at home"))
                else:
                    kept.append((low.index, high.index))
        self.excluded_self_pairs = tuple(excluded)
        return kept

    def _build_pairs(self) -> None:
        """(Re)build the watched pairs, the GeometryData and every per-pair array."""
        self._radii = None
        free = [
            body
            for body in self._bodies
            if body.kind in ("obstacle", "object") and body.name not in self._held
        ]
        moving_links = [body for body in self._arm_bodies() if body.joint >= 1]
        pairs: list[tuple[_Body, _Body, str]] = []  # (B, A, kind)
        for link in moving_links:
            for other in free:
                pairs.append((other, link, other.kind))
        for low, high in self._self_pairs:
            pairs.append((self._bodies[low], self._bodies[high], "self"))
        for name in self._held:
            item = self._by_name[name]
            for other in free:
                pairs.append((other, item, "held"))
            for link in self._arm_bodies():
                if abs(link.joint - item.joint) > 1:  # neither the holding body nor adjacent
                    pairs.append((link, item, "held"))
        pairs = [p for p in pairs if frozenset((p[0].name, p[1].name)) not in self._exclude]
        geometry = self._geometry
        geometry.removeAllCollisionPairs()
        for other, body, _ in pairs:
            geometry.addCollisionPair(pin.CollisionPair(other.index, body.index))
        self._pairs = tuple(
            BodyPair(body.name, other.name, kind, body.joint, other.joint)
            for other, body, kind in pairs
        )
        self._geometry_data = geometry.createData()
        warm = any(not isinstance(i.geometry, _PRIMITIVES) for i in geometry.geometryObjects)
        for request in self._geometry_data.distanceRequests:
            request.gjk_tolerance = GJK_TOLERANCE
            request.epa_tolerance = GJK_TOLERANCE
            if warm:  # hulls: start GJK from the pair's last separating direction
                request.gjk_initial_guess = coal.GJKInitialGuess.CachedGuess
                request.epa_tolerance = HULL_EPA_TOLERANCE
        # ḋ = wᵀ J ⊙ (mask_A − mask_B): the joints that move A but not B (module docstring)
        columns = np.arange(1, 8)
        self._joint_masks = np.array(
            [
                (columns <= pair.arm_joint).astype(float) - (columns <= pair.other_joint)
                for pair in self._pairs
            ]
        ).reshape(len(pairs), 7)
        self._line_buffer = np.ones((len(pairs), 4))  # [1, p] per pair, for distance_rows
        # map coal's results (after one computation, to check the view against the accessors)
        pin.computeDistances(self._model, self._data, geometry, self._geometry_data, self.arm.home)
        self._result_list = list(self._geometry_data.distanceResults)
        self._rows = _alias_results(self._geometry_data)
        self._build_spheres()

    def _build_spheres(self) -> None:
        """Bounding spheres of every body in its geometry's frame, the pairs' difference
        matrix and the sums of their radii, and a view of the geometry placements, for
        `_closest_culled` (call after one computation: the view is checked on its values)."""
        objects = self._geometry.geometryObjects
        has_mesh = any(not isinstance(item.geometry, _PRIMITIVES) for item in objects)
        self._culled = has_mesh and len(self._pairs) >= CULLED_PAIR_COUNT
        if not self._culled:
            return
        spheres = [_local_sphere(item.geometry) for item in objects]
        self._sphere_centres = np.ones((len(objects), 4, 1))  # [c; 1] per body
        self._sphere_centres[:, 0:3, 0] = np.array([centre for centre, _ in spheres])
        radii = np.array([radius for _, radius in spheres])
        pairs = self._geometry.collisionPairs
        first = np.array([pair.first for pair in pairs], dtype=int)
        second = np.array([pair.second for pair in pairs], dtype=int)
        self._pair_difference = np.zeros((len(first), len(objects)))  # gap = D @ centres
        self._pair_difference[np.arange(len(first)), first] += 1.0
        self._pair_difference[np.arange(len(first)), second] -= 1.0
        self._pair_radii = radii[first] + radii[second]
        self._placements = _alias_placements(self._geometry_data)

    def _sphere_bounds(self) -> np.ndarray:
        """Per pair, a lower bound [m] of its distance at the geometry placements in
        GeometryData: its bounding spheres' centre distance less their radii."""
        placements = self._placements
        if placements is None:  # the accessors (correct, slower)
            placements = np.array(
                [np.column_stack([p.rotation, p.translation]) for p in self._geometry_data.oMg]
            )
        gap = self._pair_difference @ (placements @ self._sphere_centres)[:, :, 0]
        return np.sqrt(np.einsum("ij,ij->i", gap, gap)) - self._pair_radii

    def _rows_culled(self, jacobian: np.ndarray, influence: float) -> DistanceRows:
        """`distance_rows` on a culled world (placements updated): only the pairs whose
        bounding spheres come within `influence` are computed."""
        near = (self._sphere_bounds() < influence).nonzero()[0].tolist()
        geometry, geometry_data = self._geometry, self._geometry_data
        for index in near:
            pin.computeDistance(geometry, geometry_data, index)
        rows = self._results()
        chosen = np.array([k for k in near if rows[k, 0] < influence], dtype=int)
        if chosen.size == 0:
            return DistanceRows(np.zeros(0), np.zeros((0, 7)), ())
        picked = rows.take(chosen, axis=0)
        line = np.ones((chosen.size, 4))
        line[:, 1:4] = picked[:, 7:10]
        outer = line[:, :, None] * picked[:, None, 1:4]
        rate = outer.reshape(-1, 12) @ (_JACOBIAN_TERMS @ jacobian)
        rate *= self._joint_masks.take(chosen, axis=0)
        pairs = self._pairs
        return DistanceRows(picked[:, 0].copy(), rate, tuple([pairs[k] for k in chosen.tolist()]))

    def _closest_culled(self, q: np.ndarray) -> tuple[float, int]:
        """`closest_pair` by bounding-volume culling: a pair's distance is at least the
        distance of its bounding spheres' centres less their radii; pairs are computed in the
        order of that bound, and the rest skipped once the bound exceeds the best distance so
        far (a skipped pair's signed distance is at least its bound, so the minimum is exact:
        coal's, to its GJK/EPA tolerance; a penetrating pair's depth is computed only while it
        can be the minimum). The cost grows with the pairs near the closest one, not with all
        pairs."""
        model, data, geometry, geometry_data = (
            self._model,
            self._data,
            self._geometry,
            self._geometry_data,
        )
        pin.forwardKinematics(model, data, q)
        pin.updateGeometryPlacements(model, data, geometry, geometry_data)
        bound = self._sphere_bounds()
        order = bound.argsort()
        best, best_index = math.inf, -1
        rows = self._rows
        lowers = bound.tolist()
        for index in order.tolist():
            if lowers[index] >= best:
                break
            result = pin.computeDistance(geometry, geometry_data, index)
            distance = float(rows[index, 0]) if rows is not None else result.min_distance
            if distance < best:
                best, best_index = distance, index
        return best, best_index

    # ------------------------------------------------------------------ properties
    @property
    def scene(self) -> Scene:
        """The scene with the current poses of the free objects (a held object keeps the pose
        it had when it was attached; see `object_pose`)."""
        return self._scene

    @property
    def pairs(self) -> tuple[BodyPair, ...]:
        """The watched pairs, in the order every full query reports them."""
        return self._pairs

    @property
    def body_names(self) -> tuple[str, ...]:
        """The arm's bodies (links by link name, and the torso), then the scene's bodies."""
        return tuple(body.name for body in self._bodies)

    @property
    def held(self) -> dict[str, tuple[str, Pose]]:
        """Held objects: name -> (frame, pose of the object in that frame)."""
        return dict(self._held)

    # ------------------------------------------------------------------ reading helpers
    def _as_q(self, q: np.ndarray) -> np.ndarray:
        q = np.asarray(q, dtype=float)
        if q.shape != (7,):
            raise A2mlError(f"a configuration is 7 joint values [rad], got shape {q.shape}")
        return q

    def _results(self) -> np.ndarray:
        """The (P, 10) results of the last computation: the live view, or a fresh copy read
        through the accessors when the view is unavailable."""
        if self._rows is not None:
            return self._rows
        out = np.empty((len(self._result_list), _RESULT_DOUBLES))
        for row, result in zip(out, self._result_list, strict=True):
            row[0] = result.min_distance
            row[1:4] = result.normal
            row[4:7] = result.getNearestPoint1()
            row[7:10] = result.getNearestPoint2()
        return out

    # ------------------------------------------------------------------ queries
    def distances(self, q: np.ndarray, max_distance: float = math.inf) -> DistanceSet:
        """Distances, witness points and normals at q of every watched pair closer than
        `max_distance` [m] (all pairs by default), in the order of `pairs`."""
        q = self._as_q(q)
        pin.computeDistances(self._model, self._data, self._geometry, self._geometry_data, q)
        rows = self._results()
        if max_distance == math.inf:
            return DistanceSet.from_rows(q, np.array(rows), self._pairs)
        chosen = (rows[:, 0] < max_distance).nonzero()[0]
        pairs = self._pairs
        return DistanceSet.from_rows(
            q, rows.take(chosen, axis=0), tuple([pairs[k] for k in chosen.tolist()])
        )

    def closest_pair(self, q: np.ndarray) -> tuple[float, int]:
        """(the smallest distance [m] at q, the index of its pair in `pairs`); (inf, −1) when
        no pair is watched."""
        q = self._as_q(q)
        if not self._pairs:
            return math.inf, -1
        if self._culled:
            return self._closest_culled(q)
        index = pin.computeDistances(
            self._model, self._data, self._geometry, self._geometry_data, q
        )
        if self._rows is not None:
            return float(self._rows[index, 0]), int(index)
        return float(self._result_list[index].min_distance), int(index)

    def clearance(self, q: np.ndarray) -> float:
        """The smallest distance [m] at q over every watched pair (negative: penetration;
        inf when no pair is watched)."""
        return self.closest_pair(q)[0]

    def in_collision(self, q: np.ndarray) -> bool:
        """Whether some watched pair touches or penetrates at q (coal's collision test, which
        stops at the first collision)."""
        q = self._as_q(q)
        return bool(
            pin.computeCollisions(
                self._model, self._data, self._geometry, self._geometry_data, q, True
            )
        )

    def distance_rows(self, q: np.ndarray, influence: float) -> DistanceRows:
        """The pairs closer than `influence` [m] at q, with ḋ = J_d Q' for each (k × 7).

        For an arm point p on joint j with normal n (from the other body to the arm),
        J_d = nᵀ J_p with J_p the 3×7 Jacobian of p (joints 1..j); for self and held pairs,
        J_d = nᵀ (J_pA − J_pB). Both witness points lie on the line (p, n) (p_A − p_B = d n),
        so with the Plücker vector w = [n; p × n] and pinocchio's joint Jacobians J in the
        world frame (columns: the twists of joints 1..7 at the world origin), J_d = wᵀ J
        restricted to the joints that move A and not B (shared joints move both rigidly).
        """
        q = self._as_q(q)
        model, data, geometry, geometry_data = (
            self._model,
            self._data,
            self._geometry,
            self._geometry_data,
        )
        jacobian = pin.computeJointJacobians(model, data, q)
        pin.updateGeometryPlacements(model, data, geometry, geometry_data)
        if self._culled:
            return self._rows_culled(jacobian, influence)
        pin.computeDistances(geometry, geometry_data)
        rows = self._results()
        chosen = (rows[:, 0] < influence).nonzero()[0]
        if chosen.size == 0:
            return DistanceRows(np.zeros(0), np.zeros((0, 7)), ())
        # every pair in one go (fewer numpy calls than selecting first): ([1, p] ⊗ n) · G
        line = self._line_buffer
        line[:, 1:4] = rows[:, 7:10]
        outer = line[:, :, None] * rows[:, None, 1:4]  # (P, 4, 3)
        rate = outer.reshape(-1, 12) @ (_JACOBIAN_TERMS @ jacobian)
        rate *= self._joint_masks
        pairs = self._pairs
        return DistanceRows(
            rows[:, 0].take(chosen),
            rate.take(chosen, axis=0),
            tuple([pairs[k] for k in chosen.tolist()]),
        )

    # ------------------------------------------------------------------ motion bound
    def free_motion(
        self, q1: np.ndarray, q2: np.ndarray, resolution: float = 0.005, margin: float = 0.0
    ) -> bool:
        """Whether the straight joint motion q1 → q2 is free of collision, by conservative
        advancement: at clearance d_k of pair k, no point of its bodies moves closer by more
        than b_k per unit of the motion, b_k = Σ_i R_i |q2_i − q1_i| over the joints that move
        one body and not the other (`motion_radii`), so the next d_k / b_k of the motion is
        provably free. Where that step is shorter than `resolution` [m] of the fastest point's
        motion, the motion advances by `resolution` instead (the validator's sampling), so a
        grazing motion costs what fixed-step checking costs. q1 is assumed free; q2 is
        checked. With `margin` [m] > 0 the motion must keep every pair farther apart than
        `margin` (the same advancement on d_k − margin)."""
        q1 = self._as_q(q1)
        delta = self._as_q(q2) - q1
        if not self._pairs:
            return True
        if self._radii is None:
            self._radii = self.motion_radii()
        reach = self._radii * np.abs(delta)
        nominal = float(reach.sum())
        bound = self._joint_masks @ reach  # (P,) [m] per unit of the motion
        np.maximum(bound, 1e-12, out=bound)
        least = resolution / nominal if nominal > 0.0 else 1.0
        model, data, geometry, geometry_data = (
            self._model,
            self._data,
            self._geometry,
            self._geometry_data,
        )
        fraction = 0.0
        while True:
            q = q1 + fraction * delta
            pin.computeDistances(model, data, geometry, geometry_data, q)
            distance = self._results()[:, 0]
            if margin > 0.0:
                distance = distance - margin
            if distance.min() <= 0.0:
                return False
            if fraction >= 1.0:
                return True
            fraction = min(1.0, fraction + max(float((distance / bound).min()), least))

    def clear_along(
        self, states: np.ndarray, margin: float = 0.0, stop: bool = False
    ) -> np.ndarray:
        """Whether each configuration of `states` (n, 7), in order, keeps every watched pair
        farther apart than `margin` [m] (at 0: not in collision, `in_collision` deciding
        where a distance is not positive), as `clearance(q) > margin` (`in_collision(q)` at
        0) of each would say, by conservative advancement: from the distances d_k computed at
        a state, a later state q is provably clear when d_k − margin − `ADVANCE_TOLERANCE` >
        b_k for every pair k, with `free_motion`'s bound b_k = Σ_i R_i |q_i − q_ref,i| over
        the joints that move one body of the pair and not the other; the distances are
        computed at the first state not proven so, which becomes the reference. With `stop`,
        the states after the first that is not clear are reported not clear, unchecked. A
        world whose distances are culled (`closest_pair` on meshes) checks every state."""
        states = np.asarray(states, dtype=float).reshape(-1, 7)
        if not self._pairs:
            return np.ones(len(states), dtype=bool)
        if self._culled:
            return self._clear_each(states, margin, stop)
        if self._radii is None:
            self._radii = self.motion_radii()
        bounds = self._radii[:, None] * self._joint_masks.T  # (7, P): b = |Δq| @ bounds
        model, data, geometry, geometry_data = (
            self._model,
            self._data,
            self._geometry,
            self._geometry_data,
        )
        out = np.zeros(len(states), dtype=bool)
        k = 0
        while k < len(states):
            q = states[k]
            pin.computeDistances(model, data, geometry, geometry_data, q)
            distances = np.array(self._results()[:, 0])
            least = float(distances.min())
            if margin > 0.0:  # `clearance(q) > margin`
                out[k] = least > margin
            else:  # apart by more than the distances' tolerance, or coal's collision test
                out[k] = least > ADVANCE_TOLERANCE or not self.in_collision(q)
            slack = distances - (margin + ADVANCE_TOLERANCE)
            if not out[k] and stop:
                break
            k += 1
            chunk = _ADVANCE_CHUNK
            while k < len(states) and least - margin > ADVANCE_TOLERANCE:  # proven clear
                ahead = states[k : k + chunk]
                proven = (np.abs(ahead - q) @ bounds < slack).all(axis=1)
                count = len(proven) if proven.all() else int(proven.argmin())
                out[k : k + count] = True
                k += count
                if count < len(proven):
                    break
                chunk *= 4
        return out

    def _clear_each(self, states: np.ndarray, margin: float, stop: bool) -> np.ndarray:
        """`clear_along` state by state (`clearance` or `in_collision` of each)."""
        out = np.zeros(len(states), dtype=bool)
        for k, q in enumerate(states):
            out[k] = self.clearance(q) > margin if margin > 0.0 else not self.in_collision(q)
            if not out[k] and stop:
                break
        return out

    def motion_radii(self) -> np.ndarray:
        """R_i [m] (7,): no point of a moving body (arm link or held object) is farther than
        R_i from joint i's axis, in any configuration. A joint step Δq moves every point by at
        most Σ_i |Δq_i| R_i.

        R_i = max over bodies on joints j >= i of Σ_{k=i+1..j} |o_k − o_{k−1}| + |c| + ρ, with
        o the joint origins (their distances are fixed), c the shape's origin in joint j's frame
        and ρ the radius of a sphere about c containing the shape.
        """
        model = self._model
        step = np.array(
            [0.0]
            + [float(np.linalg.norm(model.jointPlacements[k].translation)) for k in range(1, 8)]
        )
        radii = np.zeros(7)
        for body in self._bodies:
            if body.joint < 1:
                continue
            item = self._geometry.geometryObjects[body.index]
            reach = float(np.linalg.norm(item.placement.translation)) + self._outer[body.index]
            for i in range(1, body.joint + 1):
                chain = float(step[i + 1 : body.joint + 1].sum())
                radii[i - 1] = max(radii[i - 1], chain + reach)
        return radii

    # ------------------------------------------------------------------ objects
    def _free_object(self, name: str) -> _Body:
        body = self._by_name.get(name)
        if body is None or body.kind != "object":
            raise UnknownNameError(
                "scene object", name, [b.name for b in self._bodies if b.kind == "object"]
            )
        return body

    def _frame(self, frame: str | None) -> tuple[str, int]:
        name = self.arm.descriptor.hand_frame if frame is None else frame
        if not self._model.existFrame(name):
            raise UnknownNameError("frame", name, [f.name for f in self._model.frames])
        frame_id = self._model.getFrameId(name)
        if self._model.frames[frame_id].parentJoint < 1:
            raise A2mlError(f"frame {name!r} does not move with the arm; cannot hold an object")
        return name, frame_id

    def set_object_pose(self, name: str, pose: Pose) -> None:
        """Move free object `name` to `pose` (base frame); `scene` follows."""
        body = self._free_object(name)
        if name in self._held:
            raise A2mlError(f"object {name!r} is held; detach it first")
        item = self._geometry.geometryObjects[body.index]
        item.placement = _se3(pose)
        self._geometry.geometryObjects[body.index] = item
        self._scene = self._scene.with_object_pose(name, pose)

    def grasp_placement(self, name: str, q: np.ndarray, frame: str | None = None) -> Pose:
        """The pose of free object `name` in `frame` (default: the hand frame) at q: what
        `attach` needs to hold the object where it is."""
        body = self._free_object(name)
        _, frame_id = self._frame(frame)
        pin.framesForwardKinematics(self._model, self._data, self._as_q(q))
        frame_pose = self._data.oMf[frame_id]
        placement = self._geometry.geometryObjects[body.index].placement
        return _pose(frame_pose.inverse() * placement)

    def attach(self, name: str, placement: Pose, frame: str | None = None) -> None:
        """Hold object `name` rigidly at `placement` in `frame` (default: the arm's hand
        frame). Its pairs become: × the scene's other bodies and × the arm bodies not on or
        adjacent to the holding body. Rebuilds the pairs (not a per-query operation)."""
        body = self._free_object(name)
        if name in self._held:
            raise A2mlError(f"object {name!r} is already held")
        frame_name, frame_id = self._frame(frame)
        frame_data = self._model.frames[frame_id]
        item = self._geometry.geometryObjects[body.index]
        item.parentJoint = frame_data.parentJoint
        item.parentFrame = frame_id
        item.placement = frame_data.placement * _se3(placement)
        self._geometry.geometryObjects[body.index] = item
        body.joint = int(frame_data.parentJoint)
        self._held[name] = (frame_name, placement)
        self._build_pairs()

    def object_pose(self, name: str, q: np.ndarray) -> Pose:
        """The pose (base frame) of object `name` at q: where the hand carries it if held."""
        body = self._free_object(name)
        if name not in self._held:
            return self._scene.object(name).pose
        pin.forwardKinematics(self._model, self._data, self._as_q(q))
        item = self._geometry.geometryObjects[body.index]
        return _pose(self._data.oMi[item.parentJoint] * item.placement)

    def detach(self, name: str, q: np.ndarray) -> Pose:
        """Release held object `name` where the hand holds it at q; returns that pose (base
        frame), which `scene` now holds too."""
        if name not in self._held:
            raise A2mlError(f"object {name!r} is not held")
        pose = self.object_pose(name, q)
        body = self._by_name[name]
        item = self._geometry.geometryObjects[body.index]
        item.parentJoint = 0
        item.parentFrame = 0
        item.placement = _se3(pose)
        self._geometry.geometryObjects[body.index] = item
        body.joint = 0
        del self._held[name]
        self._scene = self._scene.with_object_pose(name, pose)
        self._build_pairs()
        return pose
