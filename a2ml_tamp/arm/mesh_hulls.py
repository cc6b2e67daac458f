"""Collision meshes as convex hulls, built once by coal and cached on disk.

A hull contains its mesh, so a distance to the hull is never larger than the distance to
the mesh: planning and validating against hulls is conservative (it may refuse a motion
that would graze a concave part of a link, never accept one that collides). GJK on a hull
costs about what it costs on a primitive, against a BVH traversal for the exact mesh.

The hull of a mesh file at a scale is built by coal (qhull), then written as an OBJ mesh of
the hull's vertices and faces to the cache folder (`$A2ML_TAMP_CACHE_DIR/hulls`, default
`~/.cache/a2ml-tamp/hulls`), named by the SHA-256 of the mesh file's bytes and the scale:
an edited mesh gets a new hull, a moved one keeps its hull. The next load reads the small
hull mesh instead of the original (a few hundred vertices), and the hull of the hull is the
hull. No module here imports coal: the geometries are pinocchio's (coal) objects, and the
hull is asked of them.
"""

from __future__ import annotations

import hashlib
import os
from pathlib import Path
from typing import Any

import numpy as np

HULL_QHULL_OPTIONS = "Qt"  # triangulated facets (coal's default for buildConvexHull)


def hull_cache_dir() -> Path:
    """The folder of cached hulls (created on first write)."""
    root = os.environ.get("A2ML_TAMP_CACHE_DIR")
    base = Path(root) if root else Path(os.environ.get("XDG_CACHE_HOME", "~/.cache")).expanduser()
    return (base if root else base / "a2ml-tamp") / "hulls"


def hull_key(mesh_path: Path, scale: np.ndarray) -> str:
    """The cache key of a mesh file's hull at a scale: SHA-256 of its bytes and the scale."""
    digest = hashlib.sha256(mesh_path.read_bytes())
    digest.update(np.asarray(scale, dtype=float).tobytes())
    return digest.hexdigest()[:32]


def cached_hull(key: str) -> Path | None:
    """The cached hull mesh of `key`, or None."""
    path = hull_cache_dir() / f"{key}.obj"
    return path if path.is_file() else None


def convex_hull_of(geometry: Any) -> Any:
    """coal's convex hull (a coal.Convex) of a pinocchio mesh geometry (a coal BVH model)."""
    geometry.buildConvexHull(True, HULL_QHULL_OPTIONS)
    return geometry.convex


def write_hull(convex: Any, key: str) -> Path:
    """Write a hull as an OBJ mesh (vertices, triangular faces) to the cache; its path."""
    points = np.asarray(convex.points())
    lines = [f"# convex hull written by a2ml-tamp (key {key})"]
    lines += [f"v {x:.17g} {y:.17g} {z:.17g}" for x, y, z in points.tolist()]
    for index in range(convex.num_polygons):
        polygon = convex.polygons(index)
        corners = [int(polygon[k]) + 1 for k in range(polygon.size())]
        lines.append("f " + " ".join(str(c) for c in corners))
    folder = hull_cache_dir()
    folder.mkdir(parents=True, exist_ok=True)
    path = folder / f"{key}.obj"
    temporary = path.with_suffix(f".{os.getpid()}.tmp")
    temporary.write_text("\n".join(lines) + "\n", encoding="utf-8")
    temporary.replace(path)  # atomic: concurrent loads never read a half-written hull
    return path
