"""Round trips: a plan of ours (and strokes that are not), described, replayed on each arm.

Tolerances (wrist centre paths as point sets, symmetric Hausdorff distance, against the
recorded path scaled by k = reach ratio):
- on the arm that made it: 3 mm;
- on another arm, a CPSA-only motion (wrist lines): 1 % of the target's reach;
- on another arm, a motion with HAT segments: 5 % of the target's reach. HAT primitives
  keep angles (the upper arm's turn about r, the elbow's θ_e), and the wrist moves by those
  angles through the target's own upper-arm/forearm proportions (l_u/l_f: COMAN 0.92,
  Centauro 1.18, human 1.11), so scaling by the total length alone cannot make the paths
  equal; the measured gaps are 2.1 cm (Centauro) and 1.7 cm (human).
Every replayed trajectory is checked by the project's validator.
"""

from __future__ import annotations

import pytest

from a2ml_tamp import load_arm
from a2ml_tamp.scene import CollisionWorld, validate_trajectory
from a2ml_tamp.transfer import Recording, describe, replay

from .conftest import signature

ROBOTS = ("coman_right_arm", "centauro_right_arm", "human_right_arm")


def _replayed_description(transfer):
    trajectory = transfer.task_result.trajectory
    return describe(transfer.target, Recording(trajectory.t, trajectory.q, "<replay>"))


def _validated(transfer) -> bool:
    world = CollisionWorld(transfer.target)
    return validate_trajectory(transfer.target, world, transfer.task_result.trajectory).ok


def test_the_plan_is_described_by_the_primitives_it_was_planned_with(coman, planned):
    _, recording = planned
    description = describe(coman, recording)
    assert signature(description) == [
        ("CPSA", (("Ow", "void"), ("Pw", "linear"), ("theta_sw", "void"))),
        ("HAT", (("Os", "rotation about r"), ("theta_e", "void"), ("Ow", "void"))),
        ("HAT", (("Os", "void"), ("theta_e", "monotonic"), ("Ow", "rotation about l"))),
    ]
    sizes = [fit.segment.basics for fit in description.segments]
    assert sizes[0][1].size == pytest.approx(0.08, abs=0.002)  # Pw S [m]
    assert sizes[1][0].size == pytest.approx(0.3, abs=0.01)  # Os S [rad]
    assert sizes[2][1].size == pytest.approx(-0.4, abs=0.01)  # theta_e S [rad]
    assert len(description.actions) == 1  # one action: +Tr, +Tr (the plan's blends)
    overlaps = description.task.actions[0].overlaps
    assert all(0.05 < o < 0.2 for o in overlaps)  # the plan's: 20 % of 0.6–0.67 s


@pytest.mark.parametrize("robot", ROBOTS)
def test_a_plan_replayed_on_each_arm(coman, planned, robot):
    _, recording = planned
    description = describe(coman, recording)
    transfer = replay(description, load_arm(robot))
    assert transfer.ok, transfer.problems
    assert _validated(transfer)
    assert signature(_replayed_description(transfer)) == signature(description)
    reach = transfer.target.l_u + transfer.target.l_f
    limit = 0.003 if robot == "coman_right_arm" else 0.05 * reach
    assert transfer.wrist_errors()["hausdorff"] < limit


@pytest.mark.parametrize("robot", ROBOTS)
def test_noisy_minimum_jerk_strokes_replayed_on_each_arm(coman, strokes_recording, robot):
    description = describe(coman, strokes_recording.with_noise(0.002, 5))
    transfer = replay(description, load_arm(robot))
    assert transfer.ok, transfer.problems
    assert _validated(transfer)
    assert signature(_replayed_description(transfer)) == signature(description)
    reach = transfer.target.l_u + transfer.target.l_f
    limit = 0.003 if robot == "coman_right_arm" else 0.01 * reach
    assert transfer.wrist_errors()["hausdorff"] < limit


@pytest.mark.slow
def test_the_shipped_wave_and_point_task_replayed_on_coman(coman):
    """The whole shipped receptionist task (RRT and QP segments, five actions): the replay
    has the same segments with the same held variables and turns, the same connections,
    and reaches every segment's end within 2 mm. Its first segment was an RRT path (its
    O_w 47° off the shortest turn): a goal-directed primitive, replayed along the shortest
    path (QP), so only its end is compared."""
    from a2ml_tamp import solve
    from a2ml_tamp.outputs.result import result_to_json
    from a2ml_tamp.transfer import recording_from_data

    result = solve("wave_and_point", "wave_and_point/one_visitor", robot=coman, timeout_s=60)
    assert result.solved
    recording = recording_from_data(result_to_json(result), "<wave_and_point>")
    description = describe(coman, recording)
    transfer = replay(description, coman)
    assert transfer.ok, transfer.problems
    assert _validated(transfer)
    assert transfer.wrist_errors()["goal_max"] < 0.002
    again = _replayed_description(transfer)
    connections = [fit.window.after for fit in description.segments]
    assert connections == [fit.window.after for fit in again.segments]
    assert connections.count("transition") == 2  # point-at: MS1 +Tr MS2 +Tr MS3
    replayed = signature(again)
    recorded = signature(description)
    assert len(replayed) == len(recorded)
    for (space, fits), (space2, fits2) in zip(recorded, replayed, strict=True):
        assert space == space2
        for (name, feature), (name2, feature2) in zip(fits, fits2, strict=True):
            assert name == name2
            if feature != "goal" and feature2 != "goal":  # a goal's path is free
                assert (feature == "void") == (feature2 == "void")
                assert feature.startswith("rotation") == feature2.startswith("rotation")


def test_what_cannot_be_reproduced_is_reported_with_why(coman, strokes_recording):
    """A box where the second stroke ends: that action is reported as a collision with it
    and skipped; the others are replayed, and the joined trajectory is validated."""
    from a2ml_tamp.scene import scene_from_data

    description = describe(coman, strokes_recording)
    second_end = description.series.P_w[description.segments[1].window.stop]
    shoulder = coman.shoulder_centre
    scene = scene_from_data(
        {
            "obstacles": [
                {
                    "name": "post",
                    "shape": "box",
                    "size": [0.05, 0.05, 0.05],
                    "pose": {"xyz": (shoulder + second_end).tolist()},
                }
            ]
        },
        "<scene>",
    )
    transfer = replay(description, coman, scene)
    assert not transfer.ok
    assert [r.problem is None for r in transfer.replays] == [True, False, True]
    assert "collision" in transfer.problems[0] and "post" in transfer.problems[0]
    assert transfer.task_result.verification["ok"]
    world = CollisionWorld(coman, scene)
    assert validate_trajectory(coman, world, transfer.task_result.trajectory).ok


def test_a_joint_limit_on_the_target_is_reported(coman, planned):
    """The plan's upper-arm turn about r, made larger than Centauro's shoulder allows."""
    from dataclasses import replace as copy

    from a2ml_tamp.language import Action, Primitive, Segment, Task

    _, recording = planned
    description = describe(coman, recording)
    action = description.task.actions[0]
    turn = action.segments[1].primitive
    bigger = Primitive(
        tuple(copy(b, size=2.5) if b.variable.symbol == "Os" else b for b in turn.basics)
    )
    segments = (action.segments[0], Segment(bigger), action.segments[2])
    task = Task((Action(segments, action.overlaps),))
    transfer = replay(copy(description, task=task), load_arm("centauro_right_arm"))
    assert not transfer.ok
    assert transfer.problems[0].startswith("action 1: a joint limit: segment 2: qp: stalled")
    assert "j_arm2_" in transfer.problems[0]  # the joints at their limits are named


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_noise_on_the_plan_changes_no_primitive(coman, planned, seed):
    """2 mrad of joint noise (0.7 mm at COMAN's wrist): the same primitives, connections
    and parameters within the tolerances."""
    _, recording = planned
    clean = describe(coman, recording)
    noisy = describe(coman, recording.with_noise(0.002, seed))
    assert signature(noisy) == signature(clean)
    assert [len(a) for a in noisy.actions] == [len(a) for a in clean.actions]
    for a, b in zip(clean.segments, noisy.segments, strict=True):
        for fit_a, fit_b in zip(a.fits, b.fits, strict=True):
            if fit_a.basic.size is not None:
                assert fit_b.basic.size == pytest.approx(fit_a.basic.size, abs=fit_a.tolerance)


def test_axes_base_keeps_the_recorded_orientations(coman, planned):
    """r and l of the recording as fixed vectors: O_w at every segment end as recorded
    (within 0.3°), where the target's own r and l (the default) turn it elsewhere."""
    from a2ml_tamp.errors import UnknownNameError

    _, recording = planned
    description = describe(coman, recording)
    centauro = load_arm("centauro_right_arm")
    own = replay(description, centauro).wrist_errors()["orientation_max"]
    fixed = replay(description, centauro, axes="base")
    assert fixed.ok and _validated(fixed)
    assert fixed.wrist_errors()["orientation_max"] < min(own, 0.005)
    assert "axis=r" not in fixed.replays[0].text and "axis=l" not in fixed.replays[0].text
    with pytest.raises(UnknownNameError):
        replay(description, centauro, axes="tool")
