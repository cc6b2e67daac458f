"""GET /robots and GET /robots/{name}: the shipped arms, their joints, limits and URDF."""

from __future__ import annotations

from fastapi import APIRouter

from a2ml_tamp.api.inputs import shipped_robot
from a2ml_tamp.api.schemas import ErrorResponse, RobotDetail, RobotSummary
from a2ml_tamp.arm import load_arm, robot_names

router = APIRouter(tags=["robots"])


@router.get("/robots", response_model=list[RobotSummary], summary="The shipped robots")
def list_robots() -> list[RobotSummary]:
    """Every shipped 7-DoF arm: the names POST /plan takes as `robot`."""
    return [RobotSummary(**load_arm(name).summary()) for name in robot_names()]


@router.get(
    "/robots/{name}",
    response_model=RobotDetail,
    summary="One shipped robot, with its URDF",
    responses={
        404: {"model": ErrorResponse, "description": "Not a shipped robot (lists the valid)"},
        422: {"model": ErrorResponse, "description": "A path instead of a name"},
    },
)
def get_robot(name: str) -> RobotDetail:
    """A shipped robot's joints, limits [rad, rad/s], frames, home and URDF text."""
    arm = load_arm(shipped_robot(name, field="name"))
    return RobotDetail(
        **arm.summary(),
        urdf=arm.urdf_text,
        base_frame=arm.descriptor.base_frame,
        hand_frame=arm.descriptor.hand_frame,
        home=arm.home.tolist(),
        shoulder_centre=arm.shoulder_centre.tolist(),
    )
