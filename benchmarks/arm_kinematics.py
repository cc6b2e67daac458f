"""Per-call cost of the arm layer on every shipped arm: FK + both states, both Jacobians,
each IK. Run: `python benchmarks/arm_kinematics.py [--calls N]`.

Each figure is the median over 7 repeats of N calls at N random configurations inside
the limits (min and max shown); one Arm object is built per robot and reused.
"""

from __future__ import annotations

import argparse
import platform
import statistics
import time

import numpy as np

from a2ml_tamp import load_arm, robot_names


def per_call_us(function, arguments, repeats: int = 7) -> tuple[float, float, float]:
    samples = []
    for _ in range(repeats):
        start = time.perf_counter()
        for args in arguments:
            function(*args)
        samples.append((time.perf_counter() - start) / len(arguments) * 1e6)
    return statistics.median(samples), min(samples), max(samples)


def _states_and_jacobians(arm):
    def run(q):
        differential = arm.differential(q)
        return differential.cpsa, differential.hat, differential.J_cs, differential.J_tr

    return run


def _evaluators(arm):
    cpsa, hat = arm.evaluator("cpsa"), arm.evaluator("hat")

    def run(q):
        cpsa.update(q)
        hat.update(q)
        return cpsa.state, cpsa.jacobian, hat.state, hat.jacobian

    return run


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--calls", type=int, default=2000)
    options = parser.parse_args()
    print(
        f"machine: {platform.processor() or platform.machine()}, Python {platform.python_version()}"
    )
    print(f"{'robot':<20} {'operation':<28} {'median µs':>10} {'min':>8} {'max':>8}")
    rng = np.random.default_rng(0)
    for name in robot_names():
        arm = load_arm(name)
        qs = rng.uniform(arm.lower + 0.05, arm.upper - 0.05, size=(options.calls, 7))
        cpsa = [(arm.cpsa(q), q) for q in qs]
        hat = [(arm.hat(q), q) for q in qs]
        rows = [
            ("FK + both states", arm.states, [(q,) for q in qs]),
            ("both Jacobians (+ pose)", arm.differential, [(q,) for q in qs]),
            ("states + Jacobians, one pass", _states_and_jacobians(arm), [(q,) for q in qs]),
            ("evaluators: both spaces", _evaluators(arm), [(q,) for q in qs]),
            ("evaluator: CPSA state + J_cs", arm.evaluator("cpsa").update, [(q,) for q in qs]),
            ("evaluator: HAT state + J_tr", arm.evaluator("hat").update, [(q,) for q in qs]),
            ("IK from CPSA", arm.ik_cpsa, cpsa),
            ("IK from HAT", arm.ik_hat, hat),
            ("IK from CPSA, all branches", arm.ik_cpsa_all, cpsa),
        ]
        for label, function, arguments in rows:
            median, low, high = per_call_us(function, arguments)
            print(f"{name:<20} {label:<28} {median:>10.1f} {low:>8.1f} {high:>8.1f}")


if __name__ == "__main__":
    main()
