"""The QP segment solver of eq. 7 on every shipped arm: tracking, goals, limits, obstacles,
the goal-weight schedule, solver choice, budget, misuse.

Every number below comes from geometry: a 10 cm line, the state of a known configuration,
the elbow's flexion limit (the elbow alone sets |P_w| = √(l_u² + l_f² − 2 l_u l_f cos α)),
a ball on the wrist's way, velocity limits that bind at the reference's peak speed.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from a2ml_tamp.backends.base import SegmentStatus
from a2ml_tamp.backends.qp.kernel import installed_solvers
from a2ml_tamp.backends.qp.solver import QpSolver
from a2ml_tamp.backends.qp.weights import WeightSchedule
from a2ml_tamp.backends.registry import get_solver
from a2ml_tamp.errors import A2mlError, OutOfLimitsError, UnknownNameError
from a2ml_tamp.language import (
    BasicPrimitive,
    Linear,
    Primitive,
    Segment,
    SegmentReference,
    Space,
    SpaceState,
    StateVariable,
    parse,
    progress,
)
from a2ml_tamp.scene import CollisionWorld, scene_from_data, validate_trajectory

LINE = "Pw^p(linear, d=[0, 0, 1], S=0.1, T=2) +Pa Pw^-p(void, T=2)"


def _away_from_the_wrist_singularity(arm):
    """Home with the middle wrist joint turned by −0.3 rad: on the Centauro arm the line from
    home crosses q6 = 0, where wrist joints 5 and 7 align and O_w is hard to hold."""
    q = np.array(arm.home)
    q[5] = max(q[5] - 0.3, arm.lower[5] + 0.02)
    return q


def _angle(R1, R2):
    return math.acos(max(-1.0, min(1.0, (np.trace(R1 @ R2.T) - 1.0) / 2.0)))


def _elbow_limit_segment(arm, q0, beyond: float):
    """P_w straight towards the shoulder, `beyond` [m] further than the elbow's flexion limit
    allows, O_w and θ_sw held. Returns the segment and the elbow angle α the end would need."""
    geometry = arm.geometry
    alpha_limit = abs(math.remainder(geometry.elbow_angle_offset + arm.lower[3], 2 * math.pi))
    shortest = math.sqrt(arm.l_u**2 + arm.l_f**2 - 2 * arm.l_u * arm.l_f * math.cos(alpha_limit))
    start = arm.cpsa(q0).P_w
    distance = float(np.linalg.norm(start))
    end = shortest - beyond
    needed = math.acos((arm.l_u**2 + arm.l_f**2 - end**2) / (2 * arm.l_u * arm.l_f))
    towards = tuple((-start / distance).tolist())
    path = BasicPrimitive.path_constrained(StateVariable.P_W, Linear(towards), distance - end, 2.0)
    return Segment.holding_rest(Primitive((path,)), Space.CPSA), alpha_limit - needed


def test_a_type_one_line_is_tracked_within_a_millimetre(arm):
    """P_w^p(linear) with O_w and θ_sw held: the wrist stays within 1 mm of the line and of
    its eq. 9 timing, O_w and θ_sw within 1 mrad, along the whole (Hermite) trajectory."""
    q0 = _away_from_the_wrist_singularity(arm)
    result = QpSolver().solve(arm, CollisionWorld(arm), parse(LINE), q0, time_budget=30)
    assert result.status is SegmentStatus.REACHED, result.message
    start = arm.cpsa(q0)
    trajectory = result.trajectory
    for time in np.linspace(0.0, trajectory.t_end, 301):
        q, _ = trajectory.at(float(time))
        state = arm.cpsa(q)
        offset = state.P_w - start.P_w
        assert np.linalg.norm(offset[0:2]) < 1e-3
        assert abs(offset[2] - 0.1 * progress(time, 2.0)[0]) < 1e-3
        assert _angle(state.O_w, start.O_w) < 1e-3
        assert abs(math.remainder(state.theta_sw - start.theta_sw, 2 * math.pi)) < 1e-3
    assert result.residuals["Pw"] < 1e-3
    assert validate_trajectory(arm, CollisionWorld(arm), trajectory).ok


def test_the_trajectory_is_the_trapezoid_rule_from_rest_to_rest(arm):
    result = QpSolver(dt=0.02).solve(arm, None, parse(LINE), arm.home, time_budget=30)
    t, q, qd = result.trajectory.t, result.trajectory.q, result.trajectory.qd
    np.testing.assert_allclose(np.diff(t), 0.02, atol=1e-12)
    np.testing.assert_allclose(np.diff(q, axis=0), 0.01 * (qd[1:] + qd[:-1]), atol=1e-12)
    assert not qd[0].any() and not qd[-1].any()
    np.testing.assert_array_equal(q[0], arm.home)
    assert result.stats["steps"] >= 100 and result.stats["mean_step_us"] > 0.0


@pytest.mark.parametrize("space", [Space.CPSA, Space.HAT])
def test_a_goal_segment_converges_to_the_state_of_a_known_configuration(arm, space):
    q_goal = np.clip(
        arm.home + np.array([0.2, -0.15, 0.2, 0.3, 0.2, 0.1, 0.2]),
        arm.lower + 0.05,
        arm.upper - 0.05,
    )
    cpsa, hat = arm.states(q_goal)
    if space is Space.CPSA:
        goals = ((StateVariable.P_W, cpsa.P_w), (StateVariable.O_W, cpsa.O_w))
        goals += ((StateVariable.THETA_SW, cpsa.theta_sw),)
    else:
        goals = ((StateVariable.O_S, hat.O_s), (StateVariable.THETA_E, hat.theta_e))
        goals += ((StateVariable.O_W, hat.O_w),)
    segment = Segment(Primitive(tuple(BasicPrimitive.goal_directed(v, g, 2.0) for v, g in goals)))
    result = QpSolver().solve(arm, CollisionWorld(arm), segment, arm.home, time_budget=30)
    assert result.status is SegmentStatus.REACHED, result.message
    assert set(result.residuals) == {v.symbol for v, _ in goals}
    # the state fixes the joints up to IK branches; a small motion stays on the start's
    np.testing.assert_allclose(result.q_final, q_goal, atol=1e-3)


def test_a_segment_crossing_a_joint_limit_stops_at_it(arm):
    """The wrist is sent 3 cm closer to the shoulder than the elbow's flexion limit allows:
    the elbow stops at its limit (never beyond), 3 cm short."""
    segment, _ = _elbow_limit_segment(arm, arm.home, beyond=0.03)
    world = CollisionWorld(arm)
    result = QpSolver().solve(arm, world, segment, arm.home, time_budget=30)
    assert result.status is SegmentStatus.STALLED
    elbow = arm.joint_names[3]
    assert f"{elbow} at its lower limit" in result.message
    report = validate_trajectory(arm, world, result.trajectory)
    assert report.ok and report.max_limit_violation == 0.0
    assert result.trajectory.q[:, 3].min() >= arm.lower[3]
    assert result.q_final[3] - arm.lower[3] < 1e-3
    # 3 cm short when the elbow is the only joint at a limit; more when holding O_w also
    # drives a wrist joint to its limit (the human arm's narrow deviation range)
    at_limit = result.message.count(" at its ")
    if at_limit == 1:
        assert result.residuals["Pw"] == pytest.approx(0.03, abs=1e-3)
    else:
        assert 0.03 - 1e-3 <= result.residuals["Pw"] <= 0.04, result.message
    assert result.stats["limit_excess"] == {}


def test_an_obstacle_on_the_path_is_never_penetrated(arm):
    """A ball 16 cm above the wrist, on its 20 cm way up: the dampers stop the arm at the
    safety distance; the result is STALLED, short of the line's end, at rest."""
    wrist = arm.pose(arm.home).wrist
    scene = scene_from_data(
        {
            "obstacles": [
                {
                    "name": "ball",
                    "shape": "sphere",
                    "radius": 0.03,
                    "pose": {"xyz": (wrist + np.array([0.0, 0.0, 0.16])).tolist()},
                }
            ]
        }
    )
    world = CollisionWorld(arm, scene)
    solver = QpSolver()

    def to_the_ball(q):
        distances = world.distances(q)
        return min(
            d
            for d, p in zip(distances.distance, distances.pairs, strict=True)
            if p.other_body == "ball"
        )

    assert to_the_ball(arm.home) > solver.influence_distance
    segment = parse("Pw^p(linear, d=[0, 0, 1], S=0.2, T=2) +Pa Pw^-p(void, T=2)")
    result = solver.solve(arm, world, segment, arm.home, time_budget=30)
    assert result.status is SegmentStatus.STALLED, result.message
    assert "ball" in result.message
    report = validate_trajectory(arm, world, result.trajectory)
    assert report.ok
    closest = min(to_the_ball(q) for q in result.trajectory.q)
    assert solver.safety_distance - 5e-4 < closest < solver.safety_distance + 2e-3
    assert result.residuals["Pw"] > 0.02
    assert result.stats["max_collision_rows"] >= 1
    assert not result.trajectory.qd[-1].any()


def test_the_goal_weights_dip_lets_the_goal_leave_its_path_mid_motion(arm, monkeypatch):
    """Sec. 5.3.1: a P_w line with O_w and θ_sw goals, so fast that the reference needs 1.6×
    the joint velocity limits at its peak (T/2): eq. 7 cannot track all of it. With equal
    base weights, a constant W spreads the error over P_w and the goals; the dipping goal
    weights keep P_w on its line and let the goals lag mid-motion; both end on the goal.
    The velocity limits are what binds here: the acceleration limits (20 rad/s², which a
    reference this fast breaks too, and which then dominate the lag on Centauro) are lifted
    for this test of the weights."""
    monkeypatch.setattr(arm, "acceleration_limit", np.full(7, 1e4))
    q0 = np.array(arm.home)
    start = arm.cpsa(q0)
    turn = np.array([[math.cos(0.5), -math.sin(0.5), 0.0], [math.sin(0.5), math.cos(0.5), 0.0]])
    turn = np.vstack([turn, [0.0, 0.0, 1.0]])

    def segment(duration):
        line = BasicPrimitive.path_constrained(
            StateVariable.P_W, Linear((0.0, 0.0, 1.0)), 0.1, duration
        )
        goals = (
            BasicPrimitive.goal_directed(StateVariable.O_W, turn @ start.O_w, duration),
            BasicPrimitive.goal_directed(StateVariable.THETA_SW, start.theta_sw + 0.5, duration),
        )
        return Segment(Primitive((line,)), Primitive(goals))

    world = CollisionWorld(arm)
    probe = QpSolver().solve(arm, world, segment(2.0), q0, time_budget=30)
    peak = np.max(np.abs(probe.trajectory.qd) / arm.velocity_limit)
    duration = 2.0 * peak / 1.6  # joint speeds scale as 1/T along the same path

    def deviations(dip):
        solver = QpSolver(weights=WeightSchedule(path=1.0, goal=1.0, dip=dip))
        fast = segment(duration)
        result = solver.solve(arm, world, fast, q0, time_budget=30)
        assert result.status is SegmentStatus.REACHED, result.message
        reference = SegmentReference(fast, SpaceState.from_states(start))
        times = result.trajectory.t
        wanted = reference.state(times)
        reached = [arm.cpsa(q) for q in result.trajectory.q]
        path = [np.linalg.norm(s.P_w - p) for s, p in zip(reached, wanted.P_w, strict=True)]
        swivel = [
            abs(math.remainder(s.theta_sw - g, 2 * math.pi))
            for s, g in zip(reached, wanted.theta_sw, strict=True)
        ]
        assert result.stats["max_velocity_ratio"] <= 1.0 + 1e-9
        return max(path), max(swivel), times[int(np.argmax(swivel))]

    constant_path, constant_goal, _ = deviations(0.0)
    dipped_path, dipped_goal, when = deviations(0.9)
    assert dipped_path < 0.5 * constant_path
    assert dipped_goal > 1.3 * constant_goal
    assert 0.25 * duration < when < 1.5 * duration  # the goal lags mid-motion, not at the end


@pytest.mark.parametrize("name", ["daqp", "osqp"])
def test_other_solvers_give_the_same_motion(arm, name):
    world = CollisionWorld(arm)
    reference = QpSolver().solve(arm, world, parse(LINE), arm.home, time_budget=30)
    other = QpSolver(solver=name).solve(arm, world, parse(LINE), arm.home, time_budget=30)
    assert other.status is SegmentStatus.REACHED
    assert other.stats["solver"] == name
    assert other.trajectory.q.shape == reference.trajectory.q.shape
    np.testing.assert_allclose(other.trajectory.q, reference.trajectory.q, atol=1e-6)


def test_an_unknown_solver_is_refused_with_the_installed_ones():
    with pytest.raises(UnknownNameError) as error:
        QpSolver(solver="cplex-of-dreams")
    for name in installed_solvers():
        assert name in str(error.value)


def test_the_time_budget_is_honoured(arm):
    result = QpSolver().solve(arm, None, parse(LINE), arm.home, time_budget=1e-9)
    assert result.status is SegmentStatus.TIMEOUT
    np.testing.assert_array_equal(result.q_final, arm.home)


def test_a_start_in_collision_is_reported_unsafe(arm):
    hand = arm.pose(arm.home).hand_position
    scene = scene_from_data(
        {
            "obstacles": [
                {"name": "block", "shape": "sphere", "radius": 0.03, "pose": {"xyz": hand.tolist()}}
            ]
        }
    )
    world = CollisionWorld(arm, scene)
    assert world.in_collision(arm.home)
    result = QpSolver().solve(arm, world, parse(LINE), arm.home, time_budget=30)
    assert result.status is SegmentStatus.UNSAFE
    assert result.stats["first_violation"]["kind"] == "collision"
    assert "unsafe: collision" in result.message


def test_misuse_raises(arm):
    solver = QpSolver()
    incomplete = parse("Pw^p(linear, d=[0, 0, 1]) +Pa Pw^-p(void)")
    assert not solver.supports(incomplete) and solver.supports(parse(LINE))
    with pytest.raises(A2mlError):
        solver.solve(arm, None, incomplete, arm.home, time_budget=1.0)
    outside = np.array(arm.home)
    outside[3] = arm.upper[3] + 0.1
    with pytest.raises(OutOfLimitsError, match=arm.joint_names[3]):
        solver.solve(arm, None, parse(LINE), outside, time_budget=1.0)
    with pytest.raises(A2mlError):
        solver.solve(arm, None, parse(LINE), arm.home, time_budget=0.0)


@pytest.mark.parametrize(
    "options",
    [
        {"safety_distance": 0.05, "influence_distance": 0.05},
        {"gain": 200.0},
        {"limit_gain": 0.0},
        {"dt": -0.01},
        {"weights": {"dip": 1.5}},
        {"weights": "heavy"},
    ],
)
def test_bad_options_are_refused(options):
    with pytest.raises(A2mlError):
        QpSolver(**options)


def test_the_registry_builds_it_with_options():
    solver = get_solver("qp", dt=0.02, weights={"variables": {"Pw": 5.0}}, solver="daqp")
    assert isinstance(solver, QpSolver) and solver.name == "qp"
    assert solver.weights == WeightSchedule(variables={"Pw": 5.0})
    assert solver.dt == 0.02 and solver.solver == "daqp"


def _straight_elbow(evaluator, q: np.ndarray) -> float:
    """q_4 where the evaluator's α = |ψ| reaches π (ψ = ψ0 + q_4): from a grid, refined."""
    from scipy.optimize import minimize_scalar

    def alpha(q4: float) -> float:
        trial = q.copy()
        trial[3] = q4
        evaluator.update(trial)
        return float(evaluator.state[9])

    grid = np.linspace(-math.pi, math.pi, 721)
    best = float(grid[int(np.argmax([alpha(v) for v in grid]))])
    step = float(grid[1] - grid[0])
    found = minimize_scalar(
        lambda v: -alpha(v),
        bounds=(best - step, best + step),
        method="bounded",
        options={"xatol": 1e-12},
    )
    return float(found.x)


def test_the_arm_plane_normal_is_held_through_the_straight_arm(arm):
    """At α = π (the elbow straight) the evaluator's l = ±z_4 flips with the sign of sin ψ;
    the QP holds it: l keeps its sense, α continues beyond π, θ_e's row changes sign."""
    from a2ml_tamp.backends.qp.solver import _hold_arm_plane_normal

    evaluator = arm.evaluator("hat")
    q = np.array(arm.home, dtype=float)
    straight = _straight_elbow(evaluator, q)  # q_4 where ψ = π
    samples = []
    held = None
    for q4 in (straight - 0.01, straight + 0.01):
        q[3] = q4
        evaluator.update(q)
        raw = (evaluator.state[1], evaluator.state[4], evaluator.state[7])
        row = evaluator.jacobian[3, 3]
        held = _hold_arm_plane_normal(evaluator, held)
        samples.append((np.array(raw), np.array(held), evaluator.state[9], row))
    (raw0, held0, alpha0, row0), (raw1, held1, alpha1, row1) = samples
    assert raw0 @ raw1 < 0.0  # the evaluator's l flipped ...
    assert held0 @ held1 > 0.99  # ... the held one did not
    assert alpha0 == pytest.approx(math.pi - 0.01, abs=1e-9)
    assert alpha1 == pytest.approx(math.pi + 0.01, abs=1e-9)  # continuous through π
    assert evaluator.jacobian[3, 3] == pytest.approx(-row1) and row0 == pytest.approx(-row1)


def test_a_segment_too_fast_for_the_acceleration_limits_is_stretched_to_one_bell(arm):
    """A 10 cm line in 0.15 s needs ~20 m/s² at the wrist: the step's velocity change bound
    clips the tracking, which then lags and catches up in a second surge. The QP solves the
    segment again at a longer T until the bound no longer clips (eq. 9's accelerations scale
    as 1/T²), and reports the stretch; the wrist speed is then one bell."""
    from a2ml_tamp.backends.qp.solver import BELL_CLIPPED_SHARE
    from a2ml_tamp.outputs.likeness import motion_likeness

    q0 = _away_from_the_wrist_singularity(arm)
    fast = "Pw^p(linear, d=[0, 0, 1], S=0.1, T=0.15) +Pa Pw^-p(void, T=0.15)"
    result = QpSolver().solve(arm, CollisionWorld(arm), parse(fast), q0, time_budget=30)
    assert result.status is SegmentStatus.REACHED, result.message
    assert result.stats["stretched_by"] >= 1.5
    assert "T stretched by" in result.stats["bell_stretch"] in result.message
    assert result.stats["acceleration_bound_share"] <= BELL_CLIPPED_SHARE
    assert motion_likeness(arm, result.trajectory).wrist.peaks == 1
    assert validate_trajectory(arm, CollisionWorld(arm), result.trajectory).ok


def _swivel_jumps(arm, trajectory) -> float:
    """The largest change of θ_sw between two samples [rad] (wrapped to (−π, π])."""
    theta = np.array([arm.cpsa(q).theta_sw for q in trajectory.q])
    return float(np.max(np.abs(np.remainder(np.diff(theta) + math.pi, 2 * math.pi) - math.pi)))


def test_the_elbow_bound_sits_at_the_straight_arm_on_the_bent_side(arm):
    """On a triangle ⟂ the elbow axis α = |ψ0 + q4|: the bound puts q4 where α = π − δ on the
    side the elbow bends to, δ shrinks to the start's or the end's own distance from the
    straight arm, and a hyperextended start (the other side) is not bounded."""
    from a2ml_tamp.backends.qp.kinematics import STRAIGHT_MARGIN, elbow_off_straight

    triangle = arm._ik.triangle
    assert triangle.flat  # the shipped arms are ideal
    q4 = float(arm.home[3])
    low, high = elbow_off_straight(arm, q4, 1.0)
    bound = high if math.isfinite(high) else low
    assert abs(triangle.psi(bound)) == pytest.approx(math.pi - STRAIGHT_MARGIN, abs=1e-9)
    assert abs(triangle.psi(q4 + 0.5 * (bound - q4))) < math.pi - STRAIGHT_MARGIN
    _, closer = elbow_off_straight(arm, q4, math.pi - 0.01)
    assert abs(triangle.psi(closer)) == pytest.approx(math.pi - 0.01, abs=1e-9)
    straight = q4 + (math.copysign(math.pi, triangle.psi(q4)) - triangle.psi(q4))
    beyond = straight + 0.05 * math.copysign(1.0, straight - q4)
    assert elbow_off_straight(arm, beyond, 1.0) == (-math.inf, math.inf)


def test_a_reach_beyond_the_arm_stops_at_the_straight_arm_without_a_swivel_jump(arm):
    """P_w straight out of the shoulder 3 cm beyond the arm's reach, O_w and θ_sw held: the
    elbow straightens, and at α = π the arm-plane normal l (and θ_sw) would flip. The QP
    stops the elbow at the straight arm: θ_sw never jumps, the accelerations keep their
    limits and the residual is the unreachable 3 cm (not a hyperextended elbow that went
    through and back, tens of cm away)."""
    from a2ml_tamp.trajectory import hermite_accelerations

    q0 = np.array(arm.home, dtype=float)
    P_w = arm.cpsa(q0).P_w
    out = P_w / np.linalg.norm(P_w)
    beyond = arm.l_u + arm.l_f - float(np.linalg.norm(P_w)) + 0.03
    segment = parse(
        f"Pw^p(linear, d=[{out[0]}, {out[1]}, {out[2]}], S={beyond}, T=2) +Pa Pw^-p(void, T=2)"
    )
    result = QpSolver().solve(arm, CollisionWorld(arm), segment, q0, time_budget=30)
    trajectory = result.trajectory
    assert _swivel_jumps(arm, trajectory) < 0.05
    if " at its " in result.message:  # a joint limit stopped it before the straight arm
        # (the human arm: holding O_w drives the narrow wrist deviation to its limit)
        assert result.residuals["Pw"] < 0.1, result.message
    else:
        assert result.residuals["Pw"] < 0.032, result.message
    acceleration = np.abs(hermite_accelerations(trajectory.t, trajectory.q, trajectory.qd))
    assert np.all(acceleration.reshape(-1, 7) <= arm.acceleration_limit * (1 + 1e-6))
    assert max(arm.pose(q).alpha for q in trajectory.q) <= math.pi
