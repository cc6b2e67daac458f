"""The benchmark harness: its statistics and markdown, and run.py end to end on a few suites
with quick repeat counts (seconds, not minutes)."""

from __future__ import annotations

import sys
import time
from pathlib import Path

import pytest

BENCHMARKS = Path(__file__).resolve().parents[2] / "benchmarks"
sys.path.insert(0, str(BENCHMARKS))

import harness  # noqa: E402
import run as benchmark_run  # noqa: E402


def test_timing_is_median_min_max_in_a_fitting_unit():
    timing = harness.Timing.of([3e-6, 1e-6, 2e-6, 10e-6])
    assert (timing.median, timing.low, timing.high) == pytest.approx((2.5e-6, 1e-6, 10e-6))
    assert str(timing) == "2.5 µs (1–10 µs)"
    assert harness.format_seconds(0.0123) == "12.3 ms"
    assert harness.format_seconds(123.4) == "123 s"
    with pytest.raises(ValueError):
        harness.Timing.of([])


def test_interleaved_rotates_the_order_and_keeps_every_sample():
    calls: list[str] = []

    def sample(name: str):
        return lambda repeat: calls.append(name) or float(repeat)

    timings = harness.interleaved({"ours": sample("ours"), "peer": sample("peer")}, 4)
    assert calls == ["ours", "peer", "peer", "ours", "ours", "peer", "peer", "ours"]
    assert timings["ours"].samples == (0.0, 1.0, 2.0, 3.0)
    per_call = harness.interleaved_per_call({"f": (lambda x: x, [(1,), (2,)])}, 3)
    assert len(per_call["f"].samples) == 3


def test_main_table_has_ratio_peer_and_pending_rows():
    rows = [
        harness.Row("fast", harness.Timing.of([1.0]), harness.Timing.of([4.0])),
        harness.Row("alone", harness.Timing.of([2e-3])),
        *harness.pending_suite("slot", "A slot", ["x", "y"], "not yet").rows,
    ]
    text = harness.main_table(rows, "test machine")
    lines = text.splitlines()
    assert lines[0] == "| figure | ours | peer | ratio | machine |"
    assert "| fast | 1 s (1–1 s) | 4 s (4–4 s) | 0.25 | test machine |" in lines
    assert "| alone | 2 ms (2–2 ms) | — | — | test machine |" in lines
    assert "| A slot | *pending* | — | — | test machine |" in lines
    assert "cores" in harness.machine() and "Python" in harness.machine()


@pytest.mark.slow
def test_run_writes_benchmarks_md_with_tables_and_plots(tmp_path):
    output, figures = tmp_path / "BENCHMARKS.md", tmp_path / "figures"
    only = ["kinematics", "rrt", "obstacles", "boxes"]
    options = ["--quick", "--only", *only, "--output", str(output), "--figures", str(figures)]
    assert benchmark_run.main(options) == 0
    text = output.read_text(encoding="utf-8")
    assert "## Main table" in text and "| figure | ours | peer | ratio | machine |" in text
    assert "RRT segment around a ball" in text and "plain OMPL" in text
    assert "(failed)" not in text
    assert "R² =" in text  # the obstacle scaling's linear fit
    assert (figures / "obstacle_scaling.png").stat().st_size > 0
    assert (figures / "ratios.png").stat().st_size > 0
    assert "](figures/obstacle_scaling.png)" in text
    # the action scaling: 16 posts pushed (63 actions), solved, and its line fitted
    assert "push 16 posts (63 actions), end to end" in text
    assert (figures / "box_scaling.png").stat().st_size > 0
    assert "| *pending* |" not in text  # every slot measured


@pytest.mark.slow
def test_replanning_loop_splits_a_solve_into_its_iterations():
    import replanning_loop

    began = time.perf_counter()
    spans, result = replanning_loop.iterations("push_box", "push_box/paper_task")
    wall = time.perf_counter() - began
    assert result.status == "solved" and len(result.replans) == 1
    assert len(spans) == 2  # the plan that failed at (push box-a), the one that solved
    assert all(symbolic > 0 and refinement > 0 for symbolic, refinement in spans)
    assert sum(map(sum, spans)) <= wall
