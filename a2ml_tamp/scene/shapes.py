"""The primitive shapes of scene bodies: box, cylinder, sphere, capsule (dimensions in m).

Every shape is centred on its own frame's origin. Cylinders and capsules have their axis
along the local z (coal's convention); a capsule's `length` is that of its cylindrical part
(the URDF cylinder it rounds off), so its total extent along z is length + 2 radius.
"""

from __future__ import annotations

import math
from abc import ABC, abstractmethod
from dataclasses import dataclass, fields
from typing import Any, ClassVar

from a2ml_tamp.errors import InputError


def _positive(value: Any, what: str) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise InputError(f"{what} must be a number, got {value!r}")
    number = float(value)
    if not math.isfinite(number) or number <= 0.0:
        raise InputError(f"{what} must be a positive finite length [m], got {value!r}")
    return number


class Shape(ABC):
    """Base of the shapes: `kind` names it in files; `dimensions()` gives its fields."""

    kind: ClassVar[str]

    def dimensions(self) -> dict[str, Any]:
        """The shape's size fields as written in a scene file (lists for vectors)."""
        return {
            f.name: list(value) if isinstance(value := getattr(self, f.name), tuple) else value
            for f in fields(self)  # type: ignore[arg-type]
        }

    @property
    @abstractmethod
    def bounding_radius(self) -> float:
        """Radius [m] of the smallest sphere about the shape's origin that contains it."""

    def scaled(self, factor: float) -> Shape:
        """The same shape with every length multiplied by `factor`."""
        values = {
            f.name: tuple(factor * v for v in value)
            if isinstance(value := getattr(self, f.name), tuple)
            else factor * value
            for f in fields(self)  # type: ignore[arg-type]
        }
        return type(self)(**values)


@dataclass(frozen=True)
class Box(Shape):
    """A box of full extents `size` = (x, y, z) [m]."""

    size: tuple[float, float, float]
    kind: ClassVar[str] = "box"

    def __post_init__(self) -> None:
        if isinstance(self.size, (str, bytes)) or len(self.size) != 3:
            raise InputError(f"a box size must be 3 lengths [m], got {self.size!r}")
        size = tuple(_positive(v, "a box size") for v in self.size)
        object.__setattr__(self, "size", size)

    @property
    def bounding_radius(self) -> float:
        return 0.5 * math.sqrt(sum(v * v for v in self.size))


@dataclass(frozen=True)
class Cylinder(Shape):
    """A cylinder of `radius` and `length` [m], axis along local z."""

    radius: float
    length: float
    kind: ClassVar[str] = "cylinder"

    def __post_init__(self) -> None:
        object.__setattr__(self, "radius", _positive(self.radius, "a cylinder radius"))
        object.__setattr__(self, "length", _positive(self.length, "a cylinder length"))

    @property
    def bounding_radius(self) -> float:
        return math.hypot(self.radius, 0.5 * self.length)


@dataclass(frozen=True)
class Sphere(Shape):
    """A sphere of `radius` [m]."""

    radius: float
    kind: ClassVar[str] = "sphere"

    def __post_init__(self) -> None:
        object.__setattr__(self, "radius", _positive(self.radius, "a sphere radius"))

    @property
    def bounding_radius(self) -> float:
        return self.radius


@dataclass(frozen=True)
class Capsule(Shape):
    """A capsule: the points within `radius` of a segment of `length` [m] along local z."""

    radius: float
    length: float
    kind: ClassVar[str] = "capsule"

    def __post_init__(self) -> None:
        object.__setattr__(self, "radius", _positive(self.radius, "a capsule radius"))
        object.__setattr__(self, "length", _positive(self.length, "a capsule length"))

    @property
    def bounding_radius(self) -> float:
        return 0.5 * self.length + self.radius


SHAPES: dict[str, type[Shape]] = {cls.kind: cls for cls in (Box, Cylinder, Sphere, Capsule)}
"""Shape classes by the name a scene file uses."""

SHAPE_FIELDS: dict[str, tuple[str, ...]] = {
    kind: tuple(f.name for f in fields(cls))  # type: ignore[arg-type]
    for kind, cls in SHAPES.items()
}
"""The size fields each shape takes, by shape name."""
