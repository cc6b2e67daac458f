"""The A²ML motion language (Fang et al., RAS 2019, sec. 4): state variables and spaces,
basic and combined primitives, segments, actions and tasks (eq. 4), the goal and path
constraints of actions, the text notation (grammar a2ml.lark; see NOTATION.md), the reference
motions of eq. 9 and the transitional blending of eq. A.1.

This layer knows nothing of a particular arm: values are plain numbers, 3-vectors and 3x3
rotation matrices in the arm's base frame (z up), SI units and radians.
"""

from a2ml_tamp.language.connections import blend, transition_weight
from a2ml_tamp.language.constraints import GoalConstraint, PathConstraint, Strength
from a2ml_tamp.language.expressions import Expr, MappingResolver, Resolver, evaluate
from a2ml_tamp.language.features import Axis, Feature, Linear, Monotonic, Rotation, Void
from a2ml_tamp.language.grounding import ground
from a2ml_tamp.language.parser import parse, parse_file
from a2ml_tamp.language.primitives import BasicPrimitive, Primitive, all_primitives, complement
from a2ml_tamp.language.printer import to_text
from a2ml_tamp.language.profiles import BasicReference, SegmentReference, SpaceState, progress
from a2ml_tamp.language.structure import DEFAULT_OVERLAP_FRACTION, Action, Segment, Task
from a2ml_tamp.language.values import Orientation, Position
from a2ml_tamp.language.variables import (
    Kind,
    Space,
    StateVariable,
    ValueKind,
    complete_variables,
    velocity_rows,
)

__all__ = [
    "DEFAULT_OVERLAP_FRACTION",
    "Action",
    "Axis",
    "BasicPrimitive",
    "BasicReference",
    "Expr",
    "Feature",
    "GoalConstraint",
    "Kind",
    "Linear",
    "MappingResolver",
    "Monotonic",
    "Orientation",
    "PathConstraint",
    "Position",
    "Primitive",
    "Resolver",
    "Rotation",
    "Segment",
    "SegmentReference",
    "Space",
    "SpaceState",
    "StateVariable",
    "Strength",
    "Task",
    "ValueKind",
    "Void",
    "all_primitives",
    "blend",
    "complement",
    "complete_variables",
    "evaluate",
    "ground",
    "parse",
    "parse_file",
    "progress",
    "to_text",
    "transition_weight",
    "velocity_rows",
]
