"""`a2ml-tamp setup` on the packaged robots, `--check`, and the sampled collision matrix."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest
import yaml

from a2ml_tamp import load_arm
from a2ml_tamp.arm.collision_matrix import DEFAULT_SAMPLES, sample_collision_matrix
from a2ml_tamp.arm.descriptor import read_descriptor
from a2ml_tamp.arm.model import Arm
from a2ml_tamp.arm.registry import descriptor_path
from a2ml_tamp.arm.setup_draft import draft_descriptor
from a2ml_tamp.errors import NotAnthropomorphicError, RobotModelError
from a2ml_tamp.scene import CollisionWorld
from tests.real_robots.conftest import ERD, copy_package

EXE = str(Path(sys.executable).with_name("a2ml-tamp"))
ROMEO = f"{ERD}/romeo_description/urdf/romeo.urdf"


def run(*args: str, cwd: Path | None = None) -> subprocess.CompletedProcess:
    return subprocess.run([EXE, *args], capture_output=True, text=True, timeout=300, cwd=cwd)


@pytest.mark.slow
def test_setup_writes_a_descriptor_that_loads_and_plans_like_the_shipped_one(tmp_path):
    out = tmp_path / "romeo.yaml"
    result = run(
        "setup",
        ROMEO,
        "--base",
        "torso",
        "--hand",
        "r_wrist",
        "-o",
        str(out),
        "--name",
        "romeo_right_arm",
    )
    assert result.returncode == 0, result.stderr
    assert "collision matrix" in result.stdout and "hand axes" in result.stdout
    text = out.read_text()
    assert text.startswith("# a2ml-tamp arm descriptor") and "# note:" in text
    drafted = yaml.safe_load(text)
    shipped = yaml.safe_load(descriptor_path("romeo_right_arm").read_text())
    for key in ("urdf", "base_frame", "joints", "hand", "home"):
        assert drafted[key] == shipped[key], key
    assert drafted["collision"]["exclude"] == shipped["collision"]["exclude"]
    arm = Arm(read_descriptor(out))
    assert arm.within_limits(arm.home)
    assert CollisionWorld(arm).clearance(arm.home) > 0.01
    check = run("setup", "--check", str(out))
    assert check.returncode == 0 and check.stdout.strip().endswith("ok"), check.stdout


def test_setup_locks_the_joints_before_the_arm_and_fills_what_it_can():
    draft = draft_descriptor(
        f"{ERD}/human_description/robots/human.urdf", "middle_thorax", "right_hand", samples=200
    )
    assert draft.fields["joints"][0] == "right_shoulder_Z"  # the clavicle joint is locked
    assert any("no collision geometry" in note for note in draft.notes)
    lower_upper = load_arm("human_model_right_arm")
    home = np.array(draft.fields["home"])
    assert lower_upper.within_limits(home)


def test_setup_refuses_a_chain_that_is_not_seven_joints():
    with pytest.raises(
        RobotModelError, match=r"7 revolute joints.*found 4 joint\(s\): RShoulderPitch"
    ):
        draft_descriptor(ROMEO, "torso", "RElbowYawLink", samples=10)
    with pytest.raises(RobotModelError, match="not below base frame"):
        draft_descriptor(ROMEO, "r_wrist", "torso", samples=10)
    with pytest.raises(RobotModelError, match="frame 'tors' is not in the URDF"):
        draft_descriptor(ROMEO, "tors", "r_wrist", samples=10)


def test_setup_refuses_only_what_the_arm_class_refuses_with_its_numbers(tmp_path):
    # Kinova Jaco j2s6s200: a real arm of 6 revolute joints
    with pytest.raises(RobotModelError, match=r"7 revolute joints.*found 6 joint\(s\)"):
        draft_descriptor(
            f"{ERD}/kinova_description/robots/kinova.urdf",
            "j2s6s200_link_base",
            "j2s6s200_end_effector",
            samples=10,
        )
    # Franka Panda with its last joint moved 35 cm off the wrist: W misses axis 7 by more
    # than the documented bound (60 % of the shorter link, `a2ml_tamp.arm.arm_class`)
    folder = copy_package(tmp_path, "panda_description")
    urdf = folder / "urdf" / "panda.urdf"
    text = urdf.read_text()
    origin = '<origin rpy="1.5707963267948966 0 0" xyz="0.088 0 0"/>'
    assert text.count(origin) == 1
    urdf.write_text(text.replace(origin, origin.replace("0.088", "0.35")))
    with pytest.raises(
        NotAnthropomorphicError,
        match=r"the wrist axes miss their centre by too much: W to axis 7 0\.35\d* m, more than "
        r"60% of the shorter link \(0\.3\d+ m\); axis distances .*6-7",
    ):
        draft_descriptor(str(urdf), "panda_link0", "panda_link8", samples=10)


@pytest.mark.slow
@pytest.mark.parametrize(
    ("urdf", "base", "hand", "offset"),
    [
        ("panda_description/urdf/panda.urdf", "panda_link0", "panda_link8", "W to axis 7 88.00 mm"),
        (
            "g1_description/urdf/g1_29dof_rev_1_0.urdf",
            "torso_link",
            "right_rubber_hand",
            "S to axis 1 8.08 mm",
        ),
    ],
)
def test_setup_writes_a_near_descriptor_that_loads_and_passes_check(
    tmp_path, urdf, base, hand, offset
):
    out = tmp_path / "arm.yaml"
    result = run(
        "setup", f"{ERD}/{urdf}", "--base", base, "--hand", hand, "-o", str(out), "--samples", "500"
    )
    assert result.returncode == 0, result.stderr
    assert "arm class: near-anthropomorphic" in result.stdout and offset in result.stdout
    assert f"# note: arm class: near-anthropomorphic: {offset}" in out.read_text()
    arm = Arm(read_descriptor(out))
    assert arm.arm_class.kind == "near"
    assert arm.within_limits(arm.home)
    # the home is off the shoulder's and wrist's gimbal singularity (Panda's q = 0 is on both)
    assert np.linalg.svd(arm.jacobian_cpsa(arm.home), compute_uv=False)[-1] > 1e-3
    assert CollisionWorld(arm).clearance(arm.home) > 0.0
    check = run("setup", "--check", str(out))
    assert check.returncode == 0, check.stdout
    assert check.stdout.strip().endswith("ok"), check.stdout


def test_setup_gives_a_base_frame_that_is_not_z_up_its_up():
    """iCub's chest frame is y-up: the draft says so (`up:`) instead of being refused."""
    draft = draft_descriptor(
        f"{ERD}/icub_description/robots/icub.urdf", "chest", "r_hand", samples=50
    )
    assert draft.fields["up"] == [0.0, 1.0, 0.0]
    assert any(note.startswith("up: base_frame 'chest' is not z-up") for note in draft.notes)
    assert "arm class: anthropomorphic (axes meet)" in draft.notes


def test_the_shipped_near_arms_are_what_setup_drafts():
    """G1, TALOS, Panda and iCub ship as `a2ml-tamp setup` wrote them (10 000 samples): the
    chain, home and sampled collision matrix unchanged; the hand axes were set (and checked),
    and each change after the draft is a `# note:` (TALOS's hand frame and one excluded wrist
    pair, Panda's hand size)."""
    for name in ("g1_right_arm", "talos_right_arm", "panda_arm", "icub_right_arm"):
        text = descriptor_path(name).read_text()
        assert text.startswith("# a2ml-tamp arm descriptor, drafted by `a2ml-tamp setup`")
        assert "(10000 sampled configurations, seed 0" in text
        assert "axes_guessed" not in text
        arm = load_arm(name)
        if name == "g1_right_arm":  # the URDF's rubber hand has a visual mesh only
            assert arm.warnings == (
                "arm link(s) right_rubber_hand have a visual but no collision geometry in the "
                "URDF: they are checked against neither obstacles nor the body",
            )
            assert "no collision geometry" in arm.description
        else:
            assert arm.warnings == ()
        assert f"# note: arm class: {arm.arm_class.describe()}" in text
        assert len(arm.collision_model.geometryObjects) >= 10  # the robot's own meshes
        assert CollisionWorld(arm).clearance(arm.home) > 0.0


def test_check_reports_every_problem(tmp_path):
    fields = yaml.safe_load(descriptor_path("romeo_right_arm").read_text())
    fields["joints"][2] = "RElbowRol"
    fields["collision"]["exclude"][0] = ["torsoo", "RElbowYawLink"]
    fields["collision"]["static_links"] = ["hed"]
    path = tmp_path / "arm.yaml"
    path.write_text(yaml.safe_dump(fields))
    result = run("setup", "--check", str(path))
    assert result.returncode == 2
    assert "joint 'RElbowRol' is not in the URDF" in result.stdout
    assert "[collision.exclude[0]]: unknown link 'torsoo'" in result.stdout
    assert "[collision.static_links]: unknown link 'hed'" in result.stdout


@pytest.mark.slow  # 10 000 sampled configurations, twice
def test_the_collision_matrix_is_deterministic_by_seed_and_sound():
    arm = load_arm("romeo_right_arm")
    assert DEFAULT_SAMPLES >= 10_000
    first = sample_collision_matrix(arm, 1500, seed=7)
    again = sample_collision_matrix(arm, 1500, seed=7)
    other = sample_collision_matrix(arm, 1500, seed=8)
    assert first == again
    assert first.samples == 1500 and first.seed == 7
    reasons = {reason for *_, reason in first.disabled}
    assert reasons == {"adjacent", "always", "never"}
    # "never" pairs stay clear of the margin on configurations the sampler did not see
    never = {frozenset(p[:2]) for p in first.disabled if p[2] == "never"}
    always = {frozenset(p[:2]) for p in first.disabled if p[2] == "always"}
    assert never and always
    assert len(never ^ {frozenset(p[:2]) for p in other.disabled if p[2] == "never"}) <= 0.1 * len(
        never
    )
    world = CollisionWorld(arm)
    rng = np.random.default_rng(123)
    distances = {}
    probe = pin
    geometry = arm.collision_model.copy()
    names = [arm.model.frames[g.parentFrame].name for g in geometry.geometryObjects]
    geometry.removeAllCollisionPairs()
    index = {}
    for i in range(len(names)):
        for j in range(i + 1, len(names)):
            key = frozenset((names[i], names[j]))
            if key in never or key in always:
                geometry.addCollisionPair(probe.CollisionPair(i, j))
                index[len(index)] = key
    data = geometry.createData()
    for _ in range(300):
        q = rng.uniform(arm.lower, arm.upper)
        probe.computeDistances(arm.model, arm.model.createData(), geometry, data, q)
        for k, result in enumerate(data.distanceResults):
            distances.setdefault(index[k], []).append(result.min_distance)
    for key in never:
        assert min(distances[key]) > 0.0, key  # never touching
    assert np.mean([np.mean(np.array(distances[key]) < first.margin) for key in always]) > 0.9
    disabled = {frozenset(pair) for pair in arm.collision_exclude}  # the shipped matrix
    assert all(frozenset((p.arm_body, p.other_body)) not in disabled for p in world.pairs)
