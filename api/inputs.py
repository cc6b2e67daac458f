"""What a request may name, and nothing else: the safety edge of the service.

Clients never name server files. A robot, a domain or a problem is a shipped one's name,
checked against the shipped lists before anything else happens; a domain or a problem may
instead be PDDL text (recognised by its parentheses); a scene is data. A string that looks
like a path is refused with a 422 that says so, a name that is not shipped with a 404 listing
the valid ones. The worker receives a `PlanJob`, in which a shipped name is resolved to the
server's own file there and then, so no string of a request ever reaches `open`.
"""

from __future__ import annotations

import re
from dataclasses import asdict, dataclass
from typing import Any

from a2ml_tamp.api.json_depth import data_depth
from a2ml_tamp.arm import robot_names
from a2ml_tamp.errors import InputError, Location, UnknownNameError
from a2ml_tamp.pddl import shipped_domains, shipped_problems

NAME = re.compile(r"[A-Za-z0-9][A-Za-z0-9_\-]*\Z")
"""A shipped robot's, domain's or problem's name (a folder or file name without extension)."""
REQUEST = "<request>"


def _is_pddl_text(value: str) -> bool:
    return "(" in value


def _refuse_path(value: str, field: str, what: str) -> InputError:
    return InputError(
        f"{value[:80]!r} is not {what}: this service takes names and data only and never "
        "opens a file a request names",
        Location(REQUEST, field=field),
    )


def shipped_robot(name: str, field: str = "robot") -> str:
    """`name` if it is a shipped robot's; else a 422 (path-like) or a 404 (valid names)."""
    valid = robot_names()
    if name in valid:
        return name
    if not NAME.match(name):
        raise _refuse_path(name, field, "a shipped robot's name")
    raise UnknownNameError("robot", name, valid)


def shipped_domain(name: str, field: str = "domain") -> str:
    """`name` if it is a shipped domain's; else a 422 (path-like) or a 404 (valid names)."""
    valid = shipped_domains()
    if name in valid:
        return name
    if not NAME.match(name):
        raise _refuse_path(name, field, "a shipped domain's name or PDDL text")
    raise UnknownNameError("domain", name, valid)


def all_problems() -> list[str]:
    """Every shipped problem as 'domain/name'."""
    return [f"{d}/{p}" for d in shipped_domains() for p in shipped_problems(d)]


def shipped_problem(value: str, domain: str | None, field: str = "problem") -> tuple[str, str]:
    """(domain, problem) of a shipped problem written 'domain/name' (or 'name' when the
    request's domain is a shipped one); else a 422 (path-like) or a 404 (valid names)."""
    parts = value.split("/")
    if not all(NAME.match(part) for part in parts) or len(parts) > 2:
        raise _refuse_path(value, field, "a shipped problem ('domain/name') or PDDL text")
    owner, name = (parts[0], parts[1]) if len(parts) == 2 else (domain, parts[0])
    if owner in shipped_domains() and name in shipped_problems(owner):
        return owner, name
    valid = [f"{owner}/{p}" for p in shipped_problems(owner)] if owner in shipped_domains() else []
    raise UnknownNameError("problem", value, valid or all_problems())


def check_scene_size(scene: dict[str, Any], max_depth: int, max_bodies: int) -> None:
    """Refuse (422) a scene nested deeper than `max_depth` (the scene itself is level 1 of
    the body's 2) or with more than `max_bodies` obstacles and objects."""
    depth = data_depth(scene, max_depth)
    if depth + 1 > max_depth:
        raise InputError(
            f"the scene nests deeper than {max_depth} levels of arrays and objects (counted "
            "from the body's top; this server reads no deeper)",
            Location(REQUEST, field="scene"),
        )
    for kind in ("obstacles", "objects"):
        items = scene.get(kind)
        if isinstance(items, list) and len(items) > max_bodies:
            raise InputError(
                f"the scene has {len(items)} {kind}; this server plans with at most "
                f"{max_bodies} obstacles and objects together",
                Location(REQUEST, field=f"scene.{kind}"),
            )
    lists = [scene.get(kind) for kind in ("obstacles", "objects")]
    bodies = sum(len(items) for items in lists if isinstance(items, list))
    if bodies > max_bodies:
        raise InputError(
            f"the scene has {bodies} obstacles and objects; this server plans with at most "
            f"{max_bodies}",
            Location(REQUEST, field="scene"),
        )


@dataclass(frozen=True)
class PlanJob:
    """A checked plan request: shipped names or texts, the scene as data, the budget [s].

    `shipped_domain` / `shipped_problem` name shipped inputs; otherwise `domain_text` /
    `problem_text` hold PDDL. `robot` is a shipped name or None (the shipped scene's robot,
    else the facade's default)."""

    planner: str
    backend: str
    timeout_s: float
    seed: int
    scene: dict[str, Any] | None = None
    robot: str | None = None
    shipped_domain: str | None = None
    domain_text: str | None = None
    shipped_problem: tuple[str, str] | None = None
    problem_text: str | None = None

    @property
    def domain_label(self) -> str:
        """The domain's name as a result reports it (a text's `(domain NAME)`)."""
        if self.shipped_domain is not None:
            return self.shipped_domain
        found = re.search(r"\(\s*domain\s+([^\s()]+)", self.domain_text or "", re.IGNORECASE)
        return found.group(1).lower() if found else ""

    @property
    def problem_label(self) -> str:
        """The problem's name as a result reports it (a text's `(problem NAME)`)."""
        if self.shipped_problem is not None:
            return self.shipped_problem[1]
        found = re.search(r"\(\s*problem\s+([^\s()]+)", self.problem_text or "", re.IGNORECASE)
        return found.group(1).lower() if found else ""

    def to_data(self) -> dict[str, Any]:
        """The job as JSON data (for a job record and a Celery message)."""
        data = asdict(self)
        data["shipped_problem"] = list(self.shipped_problem) if self.shipped_problem else None
        return data

    @classmethod
    def from_data(cls, data: dict[str, Any]) -> PlanJob:
        values = dict(data)
        shipped = values.get("shipped_problem")
        values["shipped_problem"] = tuple(shipped) if shipped else None
        return cls(**values)

    def message(self, budget_s: float) -> dict[str, Any]:
        """The job as the worker reads it (worker.py), with the budget left at dispatch."""
        return {
            "domain": {"shipped": self.shipped_domain}
            if self.shipped_domain is not None
            else {"text": self.domain_text},
            "problem": {"shipped": list(self.shipped_problem)}
            if self.shipped_problem is not None
            else {"text": self.problem_text},
            "scene": self.scene,
            "robot": self.robot,
            "planner": self.planner,
            "backend": self.backend,
            "timeout_s": budget_s,
            "seed": self.seed,
        }


def plan_job(
    *,
    domain: str,
    problem: str,
    scene: dict[str, Any] | None,
    robot: str | None,
    planner: str,
    backend: str,
    timeout_s: float | None,
    seed: int,
    default_timeout_s: float,
    max_timeout_s: float,
    max_json_depth: int = 32,
    max_scene_bodies: int = 1000,
) -> PlanJob:
    """The checked job of a plan request (see the module docstring); raises InputError (422)
    or UnknownNameError (404) naming the field."""
    budget = default_timeout_s if timeout_s is None else float(timeout_s)
    if budget > max_timeout_s:
        raise InputError(
            f"the time budget may be at most {max_timeout_s:g} s on this server, got {budget:g}",
            Location(REQUEST, field="timeout_s"),
        )
    if scene is not None:
        check_scene_size(scene, max_json_depth, max_scene_bodies)
    domain_name = None if _is_pddl_text(domain) else shipped_domain(domain)
    problem_name = None if _is_pddl_text(problem) else shipped_problem(problem, domain_name)
    if robot is not None:
        robot = shipped_robot(robot)
    elif scene is not None and isinstance(scene.get("robot"), str):
        robot = shipped_robot(scene["robot"], field="scene.robot")
    return PlanJob(
        planner=planner,
        backend=backend,
        timeout_s=budget,
        seed=seed,
        scene=scene,
        robot=robot,
        shipped_domain=domain_name,
        domain_text=domain if domain_name is None else None,
        shipped_problem=problem_name,
        problem_text=problem if problem_name is None else None,
    )
