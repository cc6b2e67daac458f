"""benchmarks/real_robots.py's side-by-side timer: the order rotates, every call is timed on
both clocks, and time spent off the CPU counts in wall time only."""

from __future__ import annotations

import sys
import time
from pathlib import Path

BENCHMARKS = Path(__file__).resolve().parents[2] / "benchmarks"
sys.path.insert(0, str(BENCHMARKS))

import real_robots  # noqa: E402


def _busy(seconds: float) -> None:
    end = time.thread_time() + seconds
    while time.thread_time() < end:
        pass


def test_side_by_side_rotates_and_separates_waiting_from_computing():
    calls: list[str] = []
    functions = {
        "sleeps": (lambda: (calls.append("sleeps"), time.sleep(0.004)), [(), ()]),
        "computes": (lambda: (calls.append("computes"), _busy(0.002)), [(), ()]),
    }
    wall, cpu = real_robots.side_by_side(functions, 3)
    assert calls[:4] == ["sleeps"] * 2 + ["computes"] * 2
    assert calls[4:8] == ["computes"] * 2 + ["sleeps"] * 2  # the order rotates
    assert all(len(t.samples) == 3 for t in (*wall.values(), *cpu.values()))
    assert wall["sleeps"].low >= 0.004 and cpu["sleeps"].high < 0.001
    assert cpu["computes"].low >= 0.002 and wall["computes"].low >= cpu["computes"].low
