"""Request and response bodies of the HTTP service, apart from the library's domain types.

The plan result itself is the library's (docs/ARCHITECTURE.md, "Plan result JSON";
`a2ml_tamp/outputs/plan_result.schema.json`): `PlanResponse` documents its main fields and
lets the rest through, so the OpenAPI page shows its shape without a second definition of it.
"""

from __future__ import annotations

from typing import Any, Literal

from pydantic import BaseModel, ConfigDict, Field, StrictInt

from a2ml_tamp.motion.solver_names import Backend

PLANNERS = ("pyperplan", "fast-downward")
"""The symbolic planners (a2ml_tamp.pddl.PLANNERS; a test keeps the two equal)."""
MAX_TIMEOUT_S = 3600.0
"""The ceiling no server goes above; the OpenAPI page states the server's own
(`max_timeout_s`, main.py writes it into the schema)."""
NAME_PATTERN = r"^[A-Za-z0-9][A-Za-z0-9_\-]*$"
"""A shipped robot's name (inputs.NAME); the server answers another with a 422 or a 404."""

Planner = Literal["pyperplan", "fast-downward"]

TINY_DOMAIN = """(define (domain corridor)
  (:requirements :strips)
  (:predicates (at ?room) (door ?from ?to))
  (:action walk
    :parameters (?from ?to)
    :precondition (and (at ?from) (door ?from ?to))
    :effect (and (at ?to) (not (at ?from)))))"""
TINY_PROBLEM = """(define (problem two-doors)
  (:domain corridor)
  (:objects hall kitchen garden)
  (:init (at hall) (door hall kitchen) (door kitchen garden))
  (:goal (at garden)))"""

FLAGSHIP_EXAMPLE: dict[str, Any] = {
    "domain": "push_box",
    "problem": "push_box/paper_task",
    "scene": None,
    "robot": "coman_right_arm",
    "planner": "pyperplan",
    "backend": "auto",
    "timeout_s": 60,
    "seed": 0,
}
SYMBOLIC_EXAMPLE: dict[str, Any] = {
    "domain": TINY_DOMAIN,
    "problem": TINY_PROBLEM,
    "scene": {"obstacles": [], "objects": []},
    "robot": "human_right_arm",
    "planner": "pyperplan",
    "backend": "auto",
    "timeout_s": 10,
    "seed": 0,
}
PLAN_EXAMPLES: dict[str, dict[str, Any]] = {
    "flagship": {
        "summary": "The paper's push-box task (sec. 6.4) on COMAN, with its shipped scene",
        "value": FLAGSHIP_EXAMPLE,
    },
    "symbolic": {
        "summary": "A plain PDDL domain as text: a symbolic plan, no motion",
        "value": SYMBOLIC_EXAMPLE,
    },
}


class PlanRequest(BaseModel):
    """The inputs of `solve` as JSON (docs/ARCHITECTURE.md, "HTTP"). Robots, domains and
    problems are named; the scene is data: the service never opens a file a request names."""

    model_config = ConfigDict(extra="forbid", json_schema_extra={"examples": [SYMBOLIC_EXAMPLE]})

    domain: str = Field(
        min_length=1,
        description="PDDL domain text (with GC/PC annotations in ;; comments), or the name of "
        "a shipped domain (GET /domains)",
    )
    problem: str = Field(
        min_length=1,
        description="PDDL problem text, or a shipped problem 'domain/name' (GET /domains/{name})",
    )
    scene: dict[str, Any] | None = Field(
        None,
        description="The scene as JSON (obstacles, objects, named_poses, initial_q, frame, "
        "scale, held); null: the shipped problem's own scene (none for a text problem)",
    )
    robot: str | None = Field(
        None,
        description="A shipped robot's name (GET /robots); null: the scene's robot, else "
        "coman_right_arm",
        json_schema_extra={"pattern": NAME_PATTERN},
    )
    planner: Planner = Field("pyperplan", description="The symbolic planner")
    backend: Backend = Field("auto", description="The segment solver: auto (QP, RRT fallback)")
    timeout_s: float | None = Field(
        None,
        gt=0,
        le=MAX_TIMEOUT_S,
        allow_inf_nan=False,
        description="The plan's time budget [s], at most the server's `max_timeout_s`; null: "
        "the server's default. POST /plan counts the wait for a worker in it; a job "
        "(POST /jobs) waits in the queue without spending it. A plan over its budget is "
        "answered with status 'timeout'.",
    )
    seed: StrictInt = Field(
        0, ge=0, le=2**31 - 1, description="Seed of the sampling solvers (an integer)"
    )


class RobotInResult(BaseModel):
    """The robot of a plan result: enough to check the trajectory without the inputs."""

    model_config = ConfigDict(extra="allow")

    name: str
    urdf: str = Field(description="The URDF text itself")
    joint_names: list[str]
    lower: list[float] = Field(description="Joint position lower limits [rad]")
    upper: list[float] = Field(description="Joint position upper limits [rad]")
    velocity_limit: list[float] = Field(description="Joint velocity limits [rad/s]")


class TrajectoryInResult(BaseModel):
    """The joint trajectory: samples t [s], q [rad] and qd [rad/s] (7 values each)."""

    model_config = ConfigDict(extra="allow")

    t: list[float]
    q: list[list[float]]
    qd: list[list[float]]


class VerificationInResult(BaseModel):
    """The check every trajectory passes: limits and clearance [m] (null: nothing to check)."""

    model_config = ConfigDict(extra="allow")

    max_limit_violation: float
    min_clearance: float | None
    ok: bool


class PlanResponse(BaseModel):
    """The plan result (docs/ARCHITECTURE.md), and `plan_id`, which names it for
    GET /plans/{plan_id} and its viewer page GET /plans/{plan_id}/view. A planning failure
    is a 200 whose status says so."""

    model_config = ConfigDict(extra="allow")

    plan_id: str = Field(description="Names this result on this server (the last few are kept)")
    status: Literal["solved", "unsolvable", "geometric_failure", "timeout"]
    message: str = ""
    robot: RobotInResult
    scene: dict[str, Any] = Field(description="Obstacles and objects in the base frame")
    plan: list[dict[str, Any]] = Field(description="The actions, their types, A²ML, segments")
    trajectory: TrajectoryInResult
    replans: list[dict[str, Any]]
    verification: VerificationInResult
    timings: dict[str, float] = Field(description="symbolic_s, geometric_s, total_s")


class ErrorLocation(BaseModel):
    """Where in the request something is wrong: a text (line and column, 1-based) or a field."""

    source: str = Field(description="'<domain>', '<problem>', '<scene>', a shipped file, ...")
    line: int | None = None
    column: int | None = None
    field: str | None = Field(None, description="A field path, e.g. 'obstacles[0].size'")


class FieldError(BaseModel):
    """One invalid field of a request body."""

    field: str
    message: str


class ErrorResponse(BaseModel):
    """Every 4xx/5xx answer: what kind of error, a message, and where (when known)."""

    model_config = ConfigDict(
        json_schema_extra={
            "examples": [
                {
                    "error": "invalid_input",
                    "message": "bad PDDL domain: Expected ')', found end of text",
                    "location": {"source": "<domain>", "line": 7, "column": 31},
                },
                {
                    "error": "unknown_name",
                    "message": "unknown robot 'nao'; valid: centauro_right_arm, ...",
                    "kind": "robot",
                    "name": "nao",
                    "valid": ["centauro_right_arm", "coman_right_arm", "human_right_arm"],
                },
            ]
        }
    )

    error: str = Field(
        description="invalid_input | invalid_request | unknown_name | not_found | "
        "request_too_large | over_memory_limit | busy | worker_lost | cancelled | "
        "not_implemented | internal"
    )
    message: str
    location: ErrorLocation | None = None
    errors: list[FieldError] | None = Field(None, description="Every invalid field")
    kind: str | None = Field(None, description="For unknown names: robot, domain, problem, ...")
    name: str | None = None
    valid: list[str] | None = Field(None, description="For unknown names: the valid ones")


class RobotSummary(BaseModel):
    """A shipped robot: its joints and limits, and its arm lengths [m]."""

    name: str
    description: str
    joint_names: list[str]
    lower: list[float] = Field(description="[rad]")
    upper: list[float] = Field(description="[rad]")
    velocity_limit: list[float] = Field(description="[rad/s]")
    l_u: float = Field(description="Upper arm length [m]")
    l_f: float = Field(description="Forearm length [m]")
    warnings: list[str] = Field(
        default_factory=list,
        description="Notes on the model (no collision geometry, locked joints outside their "
        "limits, guessed hand axes)",
    )


class RobotDetail(RobotSummary):
    """A shipped robot with its URDF text, frames and home configuration."""

    urdf: str
    base_frame: str
    hand_frame: str
    home: list[float] = Field(description="The start configuration when a scene gives none")
    shoulder_centre: list[float] = Field(description="S in the base frame [m]")


class ProblemSummary(BaseModel):
    """A shipped problem of a domain: its name for POST /plan, its PDDL, its scene."""

    name: str = Field(description="'domain/problem', as POST /plan takes it")
    pddl: str
    scene: dict[str, Any] = Field(
        description="The scene `scene: null` stands for in POST /plan, as JSON (empty when the "
        "problem ships none); edit it and send it back as `scene`"
    )


class DomainSummary(BaseModel):
    """A shipped domain and the names of its problems."""

    name: str
    problems: list[str]


class DomainDetail(BaseModel):
    """A shipped domain: the annotated PDDL text and its problems."""

    name: str
    pddl: str = Field(description="The domain file, GC/PC annotations included")
    problems: list[ProblemSummary]


class WorkerStatus(BaseModel):
    """The planning engine: `embedded` (this server's pool: processes, how many are free,
    busy or starting, restarts) or `celery` (workers elsewhere: `ready` is 1 while the queue
    answers, `queued` the jobs waiting in it)."""

    engine: Literal["embedded", "celery"] = "embedded"
    size: int
    ready: int
    busy: int
    starting: int
    in_flight: int = Field(description="Plans running or waiting for a worker")
    max_in_flight: int
    restarts: int = Field(description="Workers replaced (stopped at a deadline, or ended)")
    queued: int | None = Field(None, description="Jobs waiting in the queue (celery)")


class Health(BaseModel):
    """`ok` once a planning worker is ready; `starting` before."""

    status: Literal["ok", "starting"]
    version: str
    workers: WorkerStatus
    kept_plans: int | None = Field(None, description="Jobs kept in memory (embedded)")


class JobResponse(BaseModel):
    """A plan job (POST /jobs, GET /jobs/{id}). `result` is the plan result once `done`
    (whatever the plan's status); `error` an ErrorResponse body once `failed`. Times are
    seconds since the epoch."""

    model_config = ConfigDict(extra="allow")

    id: str = Field(description="The job's id; its plan result is also GET /plans/{id}")
    state: Literal["queued", "running", "done", "failed"]
    created_at: float
    started_at: float | None = None
    finished_at: float | None = None
    budget_s: float = Field(description="The plan's time budget [s]")
    attempts: int = Field(description="How many times a worker started it (2: redelivered)")
    worker: str | None = None
    result: dict[str, Any] | None = Field(None, description="The plan result (when done)")
    error: dict[str, Any] | None = Field(None, description="An ErrorResponse (when failed)")
