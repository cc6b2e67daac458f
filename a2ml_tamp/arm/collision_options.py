"""The descriptor's `collision:` section: which links collide, how meshes are modelled.

collision:
  mesh: convex                  # convex (default): each mesh replaced by its convex hull
                                #   (contains the mesh: conservative) | exact: the mesh
  static_links: [torso, head]   # links that are self-obstacles (default: the mount link
                                #   and its subtree outside the arm); others are ignored
  exclude:                      # link pairs never checked; an optional third item is the
    - [forearm, hand]           #   reason (adjacent, always, never: written by
    - [upper_arm, torso, never] #   `a2ml-tamp setup`; default: excluded)
srdf: robot.srdf                # optional: its <disable_collisions> are excluded too
"""

from __future__ import annotations

from dataclasses import dataclass

from a2ml_tamp.config_file import FieldReader

MESH_MODES = ("convex", "exact")
EXCLUDE_REASONS = ("excluded", "adjacent", "always", "never", "srdf")


@dataclass(frozen=True)
class CollisionOptions:
    """How the arm's collision bodies are built (see the module docstring)."""

    mesh: str = "convex"
    static_links: tuple[str, ...] | None = None
    exclude: tuple[tuple[str, str, str], ...] = ()
    """(link, link, reason) of every pair never checked."""


def read_collision_options(fields: FieldReader) -> CollisionOptions:
    """Parse the `collision:` section (absent: the defaults); errors name the field."""
    if not fields.has("collision"):
        return CollisionOptions()
    section = fields.child("collision")
    section.reject_unknown(frozenset({"mesh", "static_links", "exclude"}))
    mesh = section.string("mesh", "convex")
    if mesh not in MESH_MODES:
        raise section.error("mesh", f"must be one of {', '.join(MESH_MODES)}, got {mesh!r}")
    static = tuple(section.string_list("static_links")) if section.has("static_links") else None
    pairs = section.get("exclude", [])
    if not isinstance(pairs, list):
        raise section.error("exclude", "must be a list of [link, link] pairs")
    exclude: list[tuple[str, str, str]] = []
    for index, pair in enumerate(pairs):
        ok = (
            isinstance(pair, list)
            and len(pair) in (2, 3)
            and all(isinstance(n, str) and n for n in pair)
        )
        if not ok or pair[0] == pair[1]:
            raise fields.document.error(
                ("collision", "exclude", index),
                "must be two different link names (and optionally a reason)",
            )
        reason = pair[2] if len(pair) == 3 else "excluded"
        if reason not in EXCLUDE_REASONS:
            raise fields.document.error(
                ("collision", "exclude", index, 2),
                f"reason must be one of {', '.join(EXCLUDE_REASONS)}, got {reason!r}",
            )
        exclude.append((pair[0], pair[1], reason))
    return CollisionOptions(mesh=mesh, static_links=static, exclude=tuple(exclude))
