"""The link pairs an arm never checks: the descriptor's `collision.exclude` and its SRDF's
disabled collisions, with every link name checked against the URDF."""

from __future__ import annotations

import pinocchio as pin

from a2ml_tamp.arm.descriptor import ArmDescriptor
from a2ml_tamp.arm.srdf import read_disabled_collisions
from a2ml_tamp.errors import Location, RobotModelError


def arm_exclusions(
    descriptor: ArmDescriptor, model: pin.Model, warnings: list[str]
) -> tuple[tuple[str, str], ...]:
    """(link, link) pairs never checked. A misspelled link in `collision.exclude` is refused
    (naming it and the URDF's links); SRDF pairs naming links the URDF lacks are skipped with
    a warning (an SRDF is often written for another variant of the robot)."""
    links = [frame.name for frame in model.frames if frame.type == pin.FrameType.BODY]
    known = set(links)
    pairs: list[tuple[str, str]] = []
    for index, (first, second, _) in enumerate(descriptor.collision.exclude):
        for name in (first, second):
            if name not in known:
                raise RobotModelError(
                    f"unknown link {name!r}; the URDF's links: {', '.join(links)}",
                    Location(descriptor.source, field=f"collision.exclude[{index}]"),
                )
        pairs.append((first, second))
    if descriptor.srdf_path is not None:
        skipped = 0
        for first, second, _ in read_disabled_collisions(descriptor.srdf_path):
            if first in known and second in known:
                pairs.append((first, second))
            else:
                skipped += 1
        if skipped:
            warnings.append(
                f"SRDF {descriptor.srdf_path.name}: {skipped} disabled pair(s) name links "
                "that are not in the URDF (skipped)"
            )
    return tuple(dict.fromkeys(pairs))
