"""Real robots' geometry: mesh arms (convex hulls) beside capsules, a whole-body humanoid with
every mesh, and a type V action on it. Run: `python benchmarks/real_robots.py [--quick]` (or as
the `robots` suite of run.py).

* Hulls vs capsules, the same arm: COMAN's collision capsules and torso box (8 bodies) are
  tessellated into meshes (a capsule of 16 × 2·5 facets: 162 vertices, about a real link's
  hull), written as OBJ files beside a copy of its URDF, loaded as hulls by the descriptor's
  default `collision.mesh: convex`; clearance(q) is timed side by side with the capsule arm at
  the same random configurations, empty scene and 1–10 obstacles, in wall time and in the
  thread's CPU time of the same loops (`side_by_side`). The hull world answers clearance by
  branch and bound over bounding spheres from 8 pairs on (`CULLED_PAIR_COUNT`), the capsule
  world by coal over all pairs in one C++ call.
* Romeo whole body (example-robot-data, the robots extra): the right arm plus, as static
  self-obstacles, every other link with a collision mesh (44 mesh bodies). Before: the meshes
  as they are (`collision.mesh: exact`, coal's BVHs) and no collision matrix; after: the
  hulls, the sampled collision matrix of the shipped descriptor and bounding-sphere culling.
  The shipped descriptor (37 bodies: the arm and the torso's subtree) is timed too.
* A type V action on the shipped Romeo arm in an empty scene (wall time of plan_action, the
  arm loaded before).
"""

from __future__ import annotations

import argparse
import itertools
import math
import tempfile
import time
import xml.etree.ElementTree as ET
from collections.abc import Callable
from pathlib import Path
from typing import Any

import harness  # benchmarks/ is on sys.path: run as a script, or by run.py
import numpy as np
import yaml
from scene_distances import random_scene

from a2ml_tamp import load_arm, plan_action
from a2ml_tamp.arm.collision_bodies import choose_links
from a2ml_tamp.arm.descriptor import read_descriptor
from a2ml_tamp.arm.model import Arm
from a2ml_tamp.arm.registry import descriptor_path
from a2ml_tamp.scene import CollisionWorld

SEGMENTS, RINGS = 16, 5
CPU_NOTE = (
    "Hulls / capsules: on a loaded machine the wall-time ratio drifts up (the hull loop is "
    "the longer one, so other jobs preempt it more often); the CPU-time column, the thread's "
    "CPU time of the same loops, leaves the waiting out."
)


def _capsule_mesh(radius: float, length: float) -> tuple[list, list]:
    """Vertices and triangles of a capsule along z (straight part `length`): two poles and
    2·RINGS rings of SEGMENTS vertices (latitudes on each hemisphere, equator included)."""
    latitudes = [(-length / 2, -math.pi / 2 + math.pi / 2 * i / RINGS) for i in range(1, RINGS + 1)]
    latitudes += [(length / 2, math.pi / 2 * i / RINGS) for i in range(RINGS)]
    vertices = [(0.0, 0.0, -length / 2 - radius)]
    rings = []
    for centre, angle in latitudes:
        rho, z = radius * math.cos(angle), centre + radius * math.sin(angle)
        rings.append(list(range(len(vertices), len(vertices) + SEGMENTS)))
        for k in range(SEGMENTS):
            phi = 2 * math.pi * k / SEGMENTS
            vertices.append((rho * math.cos(phi), rho * math.sin(phi), z))
    top = len(vertices)
    vertices.append((0.0, 0.0, length / 2 + radius))
    faces = []
    for k in range(SEGMENTS):
        faces.append((0, rings[0][(k + 1) % SEGMENTS], rings[0][k]))
        faces.append((top, rings[-1][k], rings[-1][(k + 1) % SEGMENTS]))
    for lower, upper in itertools.pairwise(rings):
        for k in range(SEGMENTS):
            a, b = lower[k], lower[(k + 1) % SEGMENTS]
            c, d = upper[k], upper[(k + 1) % SEGMENTS]
            faces += [(a, b, d), (a, d, c)]
    return vertices, faces


def _box_mesh(size: list[float]) -> tuple[list, list]:
    hx, hy, hz = (s / 2 for s in size)
    vertices = [(x, y, z) for x in (-hx, hx) for y in (-hy, hy) for z in (-hz, hz)]
    faces = [(0, 1, 3), (0, 3, 2), (4, 6, 7), (4, 7, 5), (0, 4, 5), (0, 5, 1)]
    faces += [(2, 3, 7), (2, 7, 6), (0, 2, 6), (0, 6, 4), (1, 5, 7), (1, 7, 3)]
    return vertices, faces


def _write_obj(path: Path, mesh: tuple[list, list]) -> None:
    vertices, faces = mesh
    lines = [f"v {x:.9f} {y:.9f} {z:.9f}" for x, y, z in vertices]
    lines += [f"f {a + 1} {b + 1} {c + 1}" for a, b, c in faces]
    path.write_text("\n".join(lines) + "\n")


def meshed_coman(folder: Path) -> Arm:
    """COMAN with every collision shape replaced by a mesh of it (module docstring)."""
    source = descriptor_path("coman_right_arm")
    root = ET.parse(source.parent / "coman_right_arm.urdf").getroot()
    for link in root.findall("link"):
        capsules = {c.get("name") for c in link.iter("capsule")}
        for checking in link.findall("collision_checking"):
            link.remove(checking)
        for collision in link.findall("collision"):
            geometry = collision.find("geometry")
            shape = geometry[0]
            if shape.tag == "cylinder" and collision.get("name") in capsules:
                mesh = _capsule_mesh(float(shape.get("radius")), float(shape.get("length")))
            elif shape.tag == "box":
                mesh = _box_mesh([float(v) for v in shape.get("size").split()])
            else:
                raise ValueError(f"unexpected collision shape {shape.tag}")
            path = folder / f"{link.get('name')}_{collision.get('name')}.obj"
            _write_obj(path, mesh)
            geometry.remove(shape)
            ET.SubElement(geometry, "mesh", filename=path.name)
    urdf = folder / "coman_meshes.urdf"
    urdf.write_text(ET.tostring(root, encoding="unicode"))
    fields = yaml.safe_load(source.read_text())
    fields.update(name="coman_meshes", urdf=urdf.name)
    (folder / "arm.yaml").write_text(yaml.safe_dump(fields))
    return Arm(read_descriptor(folder / "arm.yaml"))


def romeo_variants(folder: Path) -> dict[str, Arm]:
    """The shipped Romeo arm, and the whole body (44 mesh bodies) before and after."""
    shipped = load_arm("romeo_right_arm")
    root = ET.fromstring(shipped.urdf_text)
    arm_links = choose_links(root, shipped.descriptor).arm
    static = [
        link.get("name")
        for link in root.findall("link")
        if link.find("collision") is not None and link.get("name") not in arm_links
    ]
    fields = yaml.safe_load(descriptor_path("romeo_right_arm").read_text())
    variants = {"shipped (hulls, matrix)": shipped}
    for label, mesh, matrix in (
        ("whole body, after (hulls, matrix, culling)", "convex", True),
        ("whole body, before (exact meshes, no matrix)", "exact", False),
    ):
        data = {**fields, "collision": dict(fields["collision"])}
        data["collision"]["mesh"] = mesh
        data["collision"]["static_links"] = static
        if not matrix:
            data["collision"].pop("exclude")
        path = folder / f"romeo_{mesh}.yaml"
        path.write_text(yaml.safe_dump(data))
        variants[label] = Arm(read_descriptor(path))
    return variants


def type_v_action(arm: Arm) -> str:
    pose = arm.pose(arm.home)
    target = pose.wrist - pose.shoulder + np.array([0.04, 0.0, 0.03])
    vector = lambda v: "[" + ",".join(f"{x:.9f}" for x in v) + "]"  # noqa: E731
    f, p = pose.O_w[:, 0], pose.O_w[:, 1]
    goal = f"Pw Ow^g(Pw={vector(target)}, Ow=(f={vector(f)}, p={vector(p)}))"
    return "GC(A) = {" + goal + "}; PC(A) = {Os^p(rotation, axis=l), soft}"


def side_by_side(
    functions: dict[str, tuple[Callable[..., Any], list[tuple[Any, ...]]]], repeats: int
) -> tuple[dict[str, harness.Timing], dict[str, harness.Timing]]:
    """Per-call (wall, thread CPU) timings of functions measured side by side, as
    `harness.interleaved_per_call` (the order rotating between repeats), both clocks read
    around the same loops. On a shared machine a longer loop is preempted more often, so
    wall-time ratios of a slow function to a fast one drift up with the load; the thread's
    CPU time leaves the time spent waiting for a core out."""
    wall: dict[str, list[float]] = {name: [] for name in functions}
    cpu: dict[str, list[float]] = {name: [] for name in functions}
    names = list(functions)
    for repeat in range(repeats):
        shift = repeat % len(names)
        for name in names[shift:] + names[:shift]:
            function, arguments = functions[name]
            began, began_cpu = time.perf_counter(), time.thread_time()
            for args in arguments:
                function(*args)
            cpu[name].append((time.thread_time() - began_cpu) / len(arguments))
            wall[name].append((time.perf_counter() - began) / len(arguments))
    return (
        {name: harness.Timing.of(values) for name, values in wall.items()},
        {name: harness.Timing.of(values) for name, values in cpu.items()},
    )


def run(quick: bool) -> harness.SuiteResult:
    calls, repeats, actions = (100, 3, 2) if quick else (500, 7, 5)
    suite = harness.SuiteResult("robots", "Real robots: mesh hulls, a whole-body humanoid")
    rng = np.random.default_rng(0)
    with tempfile.TemporaryDirectory() as name:
        folder = Path(name)
        capsules = load_arm("coman_right_arm")
        meshes = meshed_coman(folder)
        table = harness.Table(
            f"clearance(q), the same arm as capsules and as hulls, {calls} random "
            f"configurations, median (min–max) over {repeats} repeats (wall time; the last "
            "column: the ratio of the thread CPU times of the same loops)",
            ("scene", "bodies", "pairs", "capsules", "hulls", "hulls / capsules", "CPU time"),
        )
        random_qs = rng.uniform(capsules.lower + 0.05, capsules.upper - 0.05, size=(calls, 7))
        # a planner's queries follow a motion: a random walk of 0.01 rad steps from home
        walk = capsules.home + np.cumsum(rng.normal(scale=0.01, size=(calls, 7)), axis=0)
        walk = np.clip(walk, capsules.lower, capsules.upper)
        # 0–10 obstacles: the culling's break-even (it starts at 8 pairs) is between 1 and 2
        cases = [(count, "random q", random_qs) for count in (0, 1, 2, 3, 5, 10)]
        cases.append((10, "along a motion", walk))
        for count, motion, qs in cases:
            scene = random_scene(capsules, count, np.random.default_rng(count))
            worlds = {
                "capsules": CollisionWorld(capsules, scene),
                "hulls": CollisionWorld(meshes, scene),
            }
            # collision-free configurations (the planner's case: penetrating pairs run EPA,
            # which costs far more on a hull than on two primitives)
            free = [q for q in qs if min(w.clearance(q) for w in worlds.values()) > 0.0]
            for label, chosen in ((motion, qs), (f"{motion}, collision-free", free)):
                if (count < 10 and label != motion) or len(chosen) == 0:
                    continue
                timings, cpu = side_by_side(
                    {k: (w.clearance, [(q,) for q in chosen]) for k, w in worlds.items()}, repeats
                )
                ratio = timings["hulls"].median / timings["capsules"].median
                cpu_ratio = cpu["hulls"].median / cpu["capsules"].median
                table.add(
                    f"{count} obstacles, {label} ({len(chosen)})",
                    len(meshes.collision_model.geometryObjects),
                    len(worlds["hulls"].pairs),
                    timings["capsules"],
                    timings["hulls"],
                    f"{ratio:.2f}×",
                    f"{cpu_ratio:.2f}×",
                )
                suite.rows.append(
                    harness.Row(
                        f"robots: clearance, COMAN as hulls, {count} obstacles, {label}",
                        timings["hulls"],
                        timings["capsules"],
                        "the same arm as capsules",
                        note="target ≤ 3×",
                    )
                )
        suite.tables.append(table)

        began = time.perf_counter()
        variants = romeo_variants(folder)
        load = time.perf_counter() - began
        table = harness.Table(
            f"Romeo, clearance(q), empty scene, {calls} random configurations (the exact-mesh "
            f"row on {max(10, calls // 20)})",
            ("model", "mesh bodies", "pairs", "clearance per call"),
        )
        romeo = variants["shipped (hulls, matrix)"]
        qs = rng.uniform(romeo.lower + 0.05, romeo.upper - 0.05, size=(calls, 7))
        for label, arm in variants.items():
            world = CollisionWorld(arm)
            chosen = qs if "exact" not in label else qs[: max(10, calls // 20)]
            timing = harness.per_call_seconds(
                world.clearance, [(q,) for q in chosen], repeats if "exact" not in label else 1
            )
            table.add(label, len(arm.collision_model.geometryObjects), len(world.pairs), timing)
            if "whole body" in label:
                suite.rows.append(
                    harness.Row(f"robots: Romeo {label}, clearance", timing, note="target ≤ 1 ms")
                )
        suite.tables.append(table)
        suite.notes.append(f"Loading the three Romeo variants (hulls cached): {load:.2f} s.")

        text = type_v_action(romeo)
        samples, statuses = [], []
        for seed in range(actions):
            began = time.perf_counter()
            result = plan_action(romeo, None, romeo.home, text, seed=seed)
            samples.append(time.perf_counter() - began)
            statuses.append(result.status)
        suite.rows.append(
            harness.Row(
                "robots: type V action, Romeo, empty scene",
                harness.Timing.of(samples),
                note=f"target ≤ 2 s; {statuses.count('solved')}/{actions} solved",
            )
        )
    suite.notes.append(
        "Hull meshes: COMAN's capsules tessellated (162 vertices each) and its torso box; coal "
        "builds their hulls. Romeo's whole body: 44 collision meshes of example-robot-data."
    )
    suite.notes.append(CPU_NOTE)
    return suite


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--quick", action="store_true")
    options = parser.parse_args()
    print(f"machine: {harness.machine()}")
    suite = run(options.quick)
    for row in suite.rows:
        ratio = f"  ratio {row.ratio:.2f}" if row.ratio is not None else ""
        print(f"{row.figure:<70} {row.ours!s:>28}{ratio}  {row.note}")
    for table in suite.tables:
        print(f"\n{table.title}")
        for cells in table.rows:
            print("  " + " | ".join(str(c) for c in cells))


if __name__ == "__main__":
    main()
