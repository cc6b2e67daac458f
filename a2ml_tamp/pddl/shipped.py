"""The shipped domains and problems, by name: `push_box`, `push_box/paper_task`."""

from __future__ import annotations

from pathlib import Path

from a2ml_tamp.errors import UnknownNameError
from a2ml_tamp.resources import shipped_dir


def shipped_domains() -> tuple[str, ...]:
    """The names of the shipped domains."""
    root = shipped_dir("domains")
    return tuple(sorted(p.parent.name for p in root.glob("*/domain.pddl")))


def shipped_domain_file(name: str) -> Path:
    """The domain.pddl of the shipped domain `name`."""
    if name not in shipped_domains():
        raise UnknownNameError("domain", name, shipped_domains())
    return shipped_dir("domains") / name / "domain.pddl"


def shipped_problems(domain: str) -> tuple[str, ...]:
    """The names of the shipped problems of `domain` (file names without .pddl)."""
    shipped_domain_file(domain)
    return tuple(sorted(p.stem for p in (shipped_dir("problems") / domain).glob("*.pddl")))


def shipped_problem_file(domain: str, problem: str) -> Path:
    """The file of the shipped problem `problem` of `domain` (also written 'domain/problem')."""
    if problem not in shipped_problems(domain):
        raise UnknownNameError(f"problem of {domain}", problem, shipped_problems(domain))
    return shipped_dir("problems") / domain / f"{problem}.pddl"
