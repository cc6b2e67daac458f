"""The time budget: one name (`timeout_s`, seconds), one default, one check.

The CLI (`--timeout-s`), the facade (`solve`, `plan_action`), the TAMP loop (`solve_task`),
one action (`execution.plan_action`) and the symbolic planner (`pddl.plan`) all take
`timeout_s`; the HTTP service's default budget is the same constant. The budget bounds the
wall time of the call it is given to; a loop hands each step what is left of its own.
"""

from __future__ import annotations

import math
import warnings

from a2ml_tamp.errors import InputError, Location

DEFAULT_TIMEOUT_S = 60.0  # [s] the budget of a task or an action when none is given


def checked_timeout_s(value: object, field: str = "timeout_s") -> float:
    """`value` as a budget [s]: a finite positive number, else an InputError naming `field`."""
    if isinstance(value, bool) or not isinstance(value, int | float) or not math.isfinite(value):
        raise InputError(
            f"the time budget must be a finite number of seconds, got {value!r}",
            Location(field=field),
        )
    if value <= 0:
        raise InputError(f"the time budget must be positive, got {value!r}", Location(field=field))
    return float(value)


def renamed_timeout(timeout_s: float, old_value: float | None, old_name: str, where: str) -> float:
    """The budget of a call that still accepts its former keyword `old_name`: that value, with a
    DeprecationWarning, when it was given; else `timeout_s`."""
    if old_value is None:
        return timeout_s
    message = f"{where}({old_name}=...) is deprecated; use timeout_s=..."
    warnings.warn(message, DeprecationWarning, stacklevel=3)
    return old_value
