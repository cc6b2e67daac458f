"""The viewer: a self-contained page (nothing from the network), its animation data (the
arm's collision shapes, objects carried rigidly, removed objects hidden), and the page in
headless Chromium: it loads without console errors or requests, plays, shows the current
action and segment, and draws the scene (a screenshot that is not blank)."""

from __future__ import annotations

import base64
import io
import json
import re

import numpy as np
import pytest
from matplotlib.image import imread

from a2ml_tamp.outputs.animation import animation_payload
from a2ml_tamp.outputs.result_arm import arm_of_result
from a2ml_tamp.outputs.viewer import viewer_html, write_viewer
from a2ml_tamp.scene import Pose
from tests.outputs.chromium import open_page
from tests.system_programs import require_program

BACKGROUND = np.array([0xF4, 0xF6, 0xF8]) / 255.0


def _poses(payload):
    frames = len(payload["times"])
    raw = np.frombuffer(base64.b64decode(payload["poses"]), dtype="<f4")
    return raw.reshape(frames, payload["tracks"], 7).astype(float)


def _track(payload, name):
    return next(b for b in payload["bodies"] if b["name"] == name)["track"]


def test_the_page_is_self_contained(tiny_data):
    page = viewer_html(tiny_data)
    assert page.startswith("<!DOCTYPE html>")
    assert not re.search(r"(src|href)\s*=\s*[\"']?(https?:)?//", page)
    assert "<script src" not in page and "@import" not in page
    assert "default-src 'none'" in page  # the page may not fetch anything
    payload = json.loads(re.search(r'id="a2ml-data">(.*?)</script>', page, re.S).group(1))
    assert payload["meta"]["robot"] == "coman_right_arm"


def test_the_arm_bodies_are_its_collision_shapes(tiny_data):
    payload = animation_payload(tiny_data)
    arm = arm_of_result(tiny_data)
    arm_bodies = [b for b in payload["bodies"] if b["kind"] == "arm"]
    assert len(arm_bodies) == len(arm.collision_model.geometryObjects)
    assert {b["shape"] for b in arm_bodies} == {"box", "capsule"}
    names = {b["name"] for b in payload["bodies"]}
    assert {"table", "post", "box", "ball"} <= names
    times = np.array(payload["times"])
    assert times[0] == 0.0 and times[-1] == pytest.approx(tiny_data["trajectory"]["t"][-1])
    assert len(times) == pytest.approx(25 * times[-1], abs=2)


def test_a_carried_object_rides_rigidly_with_the_hand(tiny_data):
    payload = animation_payload(tiny_data)
    arm = arm_of_result(tiny_data)
    poses = _poses(payload)
    box = _track(payload, "box")
    times = np.array(payload["times"])
    push = tiny_data["plan"][1]
    placement = push["carried"][0]["placement_in_hand"]
    initial = tiny_data["scene"]["objects"][0]["pose"]["xyz"]
    trajectory = tiny_data["trajectory"]
    for f, t in enumerate(times):
        if t <= push["t_start"]:  # still where it stood
            np.testing.assert_allclose(poses[f, box, 0:3], initial, atol=1e-6)
        else:  # the hand's pose composed with the placement
            k = int(np.argmin(np.abs(np.array(trajectory["t"]) - t)))
            if abs(trajectory["t"][k] - t) > 1e-9:
                continue
            hand = arm.pose(trajectory["q"][k])
            expected = Pose.from_rotation(hand.hand_position, hand.hand_rotation) @ Pose(
                tuple(placement["xyz"]), tuple(placement["quat_xyzw"])
            )
            np.testing.assert_allclose(poses[f, box, 0:3], expected.position, atol=1e-6)
    after = tiny_data["scene"]["object_poses"][1]["poses"]["box"]["xyz"]
    np.testing.assert_allclose(poses[-1, box, 0:3], after, atol=1e-5)
    ball = _track(payload, "ball")
    assert np.ptp(poses[:, ball, 0:3], axis=0).max() == 0.0  # not carried: it stays


def test_a_removed_object_is_hidden(tiny_data):
    for entry in tiny_data["scene"]["object_poses"][1:]:
        del entry["poses"]["ball"]
    payload = animation_payload(tiny_data)
    poses = _poses(payload)
    ball = _track(payload, "ball")
    gone = np.array(payload["times"]) >= tiny_data["scene"]["object_poses"][1]["t"] - 1e-9
    assert np.all(np.isnan(poses[gone, ball, 0])) and not np.any(np.isnan(poses[~gone, ball]))


@pytest.fixture(scope="module")
def browser_ready():
    require_program("chromium")  # skipped without it on a developer's machine; CI: required


def _canvas_ink(page) -> float:
    """Fraction of the canvas's pixels clearly unlike the background (bodies, not grid)."""
    box = page.evaluate("JSON.stringify(document.getElementById('view').getBoundingClientRect())")
    rect = json.loads(box)
    image = imread(io.BytesIO(page.screenshot()), format="png")[..., :3]
    top, left = int(rect["top"]) + 1, int(rect["left"]) + 1
    crop = image[top : top + int(rect["height"]) - 2, left : left + int(rect["width"]) - 2]
    assert crop.size > 0
    return float(np.mean(np.max(np.abs(crop - BACKGROUND), axis=-1) > 0.2))


@pytest.mark.slow  # headless Chromium
def test_the_page_runs_in_headless_chromium(browser_ready, tiny_data, tmp_path):
    path = tmp_path / "plan.html"
    write_viewer(tiny_data, path)
    with open_page(path.as_uri()) as page:
        page.settle(0.3)
        assert page.problems() == []
        assert page.requests() == [path.as_uri()]
        assert any(m.startswith("a2ml viewer ready") for m in page.console_messages())
        viewer = json.loads(page.evaluate("JSON.stringify(window.a2mlViewer)"))
        assert viewer["frames"] == len(animation_payload(tiny_data)["times"])
        assert _canvas_ink(page) > 0.02, "the canvas is blank"
        push = tiny_data["plan"][1]
        middle = 0.5 * (push["t_start"] + push["t_end"])
        page.evaluate(f"window.a2mlViewer.setTime({middle})")
        state = json.loads(page.evaluate("JSON.stringify(window.a2mlViewer.state())"))
        assert state["action"]["label"] == "A2" and state["action"]["action"] == "(push)"
        assert state["segment"]["backend"] == "qp" and state["index"] == 0
        assert "A2 (push)" in page.evaluate("document.getElementById('action').textContent")
        page.evaluate("window.a2mlViewer.setTime(0); window.a2mlViewer.play()")
        page.settle(0.5)
        state = json.loads(page.evaluate("JSON.stringify(window.a2mlViewer.state())"))
        assert state["playing"] and state["t"] > 0.1
        assert page.problems() == []


@pytest.mark.slow  # headless Chromium
def test_a_page_without_motion_loads_too(browser_ready, symbolic_data, tmp_path):
    path = tmp_path / "still.html"
    write_viewer(symbolic_data, path)
    with open_page(path.as_uri()) as page:
        page.settle(0.2)
        assert page.problems() == []
        assert _canvas_ink(page) > 0.01
        text = page.evaluate("document.getElementById('action').textContent")
        assert text == "no geometric action"


@pytest.mark.slow  # headless Chromium
def test_a_broken_page_is_caught(browser_ready, tmp_path):
    """The harness itself: an exception and a console.error are reported."""
    path = tmp_path / "broken.html"
    path.write_text(
        "<!DOCTYPE html><html><head><link rel='icon' href='data:,'></head><body><script>"
        "console.error('boom'); undefinedFunction();</script></body></html>",
        encoding="utf-8",
    )
    with open_page(path.as_uri()) as page:
        page.settle(0.2)
        problems = page.problems()
    assert any("boom" in p for p in problems)
    assert any("undefinedFunction" in p for p in problems)
