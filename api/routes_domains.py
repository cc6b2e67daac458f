"""GET /domains and GET /domains/{name}: the shipped annotated domains and their problems."""

from __future__ import annotations

from fastapi import APIRouter

from a2ml_tamp.api.inputs import shipped_domain
from a2ml_tamp.api.schemas import DomainDetail, DomainSummary, ErrorResponse, ProblemSummary
from a2ml_tamp.facade import resolve_scene
from a2ml_tamp.pddl import (
    shipped_domain_file,
    shipped_domains,
    shipped_problem_file,
    shipped_problems,
)

router = APIRouter(tags=["domains"])


@router.get("/domains", response_model=list[DomainSummary], summary="The shipped domains")
def list_domains() -> list[DomainSummary]:
    """Every shipped domain and its problems, as POST /plan names them."""
    return [
        DomainSummary(name=name, problems=[f"{name}/{p}" for p in shipped_problems(name)])
        for name in shipped_domains()
    ]


@router.get(
    "/domains/{name}",
    response_model=DomainDetail,
    summary="One shipped domain: its annotated PDDL and its problems",
    responses={
        404: {"model": ErrorResponse, "description": "Not a shipped domain (lists the valid)"},
        422: {"model": ErrorResponse, "description": "A path instead of a name"},
    },
)
def get_domain(name: str) -> DomainDetail:
    """The domain file (GC/PC annotations included) and, per problem, its PDDL and the scene
    that `scene: null` stands for in POST /plan (edit it and send it as `scene`)."""
    name = shipped_domain(name, field="name")
    problems = []
    for problem in shipped_problems(name):
        path = shipped_problem_file(name, problem)
        problems.append(
            ProblemSummary(
                name=f"{name}/{problem}",
                pddl=path.read_text(encoding="utf-8"),
                scene=resolve_scene(None, path).to_data(),
            )
        )
    return DomainDetail(
        name=name,
        pddl=shipped_domain_file(name).read_text(encoding="utf-8"),
        problems=problems,
    )
