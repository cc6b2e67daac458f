"""The one root exception of a2ml-tamp and its kinds.

Misuse and bad input raise; expected planning failures are results (a status), not
exceptions. Every exception carries what a user needs to fix the problem: the file,
line and column of bad text, the field of a bad value, the joint and its limits.
"""

from __future__ import annotations

from dataclasses import dataclass


class A2mlError(Exception):
    """Root of every error a2ml-tamp raises on purpose."""


@dataclass(frozen=True)
class Location:
    """Where in a user's input something is: a file (or '<text>'), a line, a column, a field."""

    source: str = "<input>"
    line: int | None = None
    column: int | None = None
    field: str | None = None

    def __str__(self) -> str:
        text = self.source
        if self.line is not None:
            text += f":{self.line}"
            if self.column is not None:
                text += f":{self.column}"
        if self.field:
            text += f" [{self.field}]"
        return text


class InputError(A2mlError):
    """Bad user input (a file, a text, a field); the message starts with its location."""

    def __init__(self, message: str, location: Location | None = None) -> None:
        self.location = location or Location()
        self.message = message
        super().__init__(f"{self.location}: {message}")


class A2mlSyntaxError(InputError):
    """A text in A²ML notation that does not parse: line, column and what was expected."""

    def __init__(self, message: str, location: Location, expected: tuple[str, ...] = ()) -> None:
        self.expected = expected
        if expected:
            message = f"{message}; expected one of: {', '.join(expected)}"
        super().__init__(message, location)


class LanguageRuleError(A2mlError):
    """A combination the A²ML grammar forbids; `rule` names the rule (e.g. 'eq. 4 line 9')."""

    def __init__(self, message: str, rule: str) -> None:
        self.rule = rule
        super().__init__(f"{message} (breaks {rule})")


class RobotModelError(InputError):
    """A robot descriptor or URDF that cannot be used (missing joint, bad frame, bad limits)."""


class NotAnthropomorphicError(RobotModelError):
    """A chain that is not a 7-DoF anthropomorphic arm; says which axes miss by how much."""


class UnknownNameError(A2mlError):
    """A name (robot, domain, solver, planner) that is not known; lists the valid names."""

    def __init__(self, kind: str, name: str, valid: list[str] | tuple[str, ...]) -> None:
        self.kind = kind
        self.name = name
        self.valid = tuple(valid)
        super().__init__(f"unknown {kind} {name!r}; valid: {', '.join(self.valid) or '(none)'}")


class UnreachableError(A2mlError):
    """An arm state no joint configuration realises (out of reach, or outside the limits)."""


class OutOfLimitsError(UnreachableError):
    """A state reachable by the chain, but only outside the joint position limits."""

    def __init__(
        self, message: str, violations: tuple[tuple[str, float, float, float], ...]
    ) -> None:
        # each violation: (joint name, value, lower, upper) of the nearest solution
        self.violations = violations
        super().__init__(message)


class DependencyError(A2mlError):
    """An optional backend or planner whose package is not installed; says what to install."""
