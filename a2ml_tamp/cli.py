"""The `a2ml-tamp` command line.

Exit codes (docs/ARCHITECTURE.md): 0 solved / ok; 1 no plan found; 2 bad input (the message names
the file, line and what is wrong); 3 timeout. Errors are printed without tracebacks.
Heavy modules are imported inside the commands, so `a2ml-tamp --help` starts fast.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from collections.abc import Callable, Iterable, Sequence
from typing import Any, TextIO

from a2ml_tamp.budget import DEFAULT_TIMEOUT_S
from a2ml_tamp.errors import A2mlError
from a2ml_tamp.motion.solver_names import BACKENDS
from a2ml_tamp.status import TaskStatus, task_status

EXIT_OK = 0
EXIT_NO_PLAN = 1
EXIT_BAD_INPUT = 2
EXIT_TIMEOUT = 3
BACKEND_HELP = " | ".join(BACKENDS)  # the segment solver: auto, or one for every segment
EXIT_CODES = {
    TaskStatus.SOLVED: EXIT_OK,
    TaskStatus.UNSOLVABLE: EXIT_NO_PLAN,
    TaskStatus.GEOMETRIC_FAILURE: EXIT_NO_PLAN,
    TaskStatus.TIMEOUT: EXIT_TIMEOUT,
}


def _parse_q(text: str, degrees: bool) -> list[float]:
    parts = [p for p in text.replace(" ", "").split(",") if p]
    if len(parts) != 7:
        raise A2mlError(f"--q needs 7 comma-separated joint values, got {len(parts)}")
    try:
        values = [float(p) for p in parts]
    except ValueError:
        raise A2mlError(f"--q: not a number in {text!r}") from None
    return [math.radians(v) for v in values] if degrees else values


def _command_robots(args: argparse.Namespace, out: TextIO) -> int:
    from a2ml_tamp.arm import load_arm, robot_names

    arms = [load_arm(name) for name in robot_names()]
    if args.json:
        json.dump([arm.summary() for arm in arms], out, indent=2)
        out.write("\n")
        return EXIT_OK
    for arm in arms:
        out.write(f"{arm.name}  (upper arm {arm.l_u:.4f} m, forearm {arm.l_f:.4f} m)\n")
        if arm.description:
            out.write(f"  {arm.description}\n")
        for warning in arm.warnings:
            out.write(f"  warning: {warning}\n")
        for joint, lo, hi, vel in zip(
            arm.joint_names, arm.lower, arm.upper, arm.velocity_limit, strict=True
        ):
            out.write(f"  {joint:<20} [{lo:+8.4f}, {hi:+8.4f}] rad   {vel:6.2f} rad/s\n")
    return EXIT_OK


def _fmt(vector: Iterable[float]) -> str:
    return "[" + ", ".join(f"{v:+.4f}" for v in vector) + "]"


def _command_inspect(args: argparse.Namespace, out: TextIO) -> int:
    import numpy as np

    from a2ml_tamp.arm import load_arm

    arm = load_arm(args.robot)
    q = arm.home.tolist() if args.q is None else _parse_q(args.q, args.deg)
    violations = arm.limit_violations(np.asarray(q, dtype=float))
    cpsa, hat = arm.states(q)
    if args.json:
        payload = {
            "robot": arm.name,
            "joint_names": list(arm.joint_names),
            "q": list(q),
            "within_limits": not violations,
            "cpsa": cpsa.as_dict(),
            "hat": hat.as_dict(),
            "l_u": arm.l_u,
            "l_f": arm.l_f,
            "arm_class": arm.arm_class.as_dict(),
            "notes": list(arm.notes),
        }
        json.dump(payload, out, indent=2)
        out.write("\n")
        return EXIT_OK
    out.write(f"{arm.name}   q = {_fmt(q)} rad\n")
    out.write(f"  {arm.arm_class.describe()}\n")
    for note in arm.notes:
        out.write(f"  note: {note}\n")
    for name, value, lo, hi in violations:
        out.write(f"  warning: {name} = {value:.4f} outside [{lo:.4f}, {hi:.4f}]\n")
    out.write("CPSA  (base frame, relative to the shoulder centre)\n")
    out.write(f"  P_w      = {_fmt(cpsa.P_w)} m   |P_w| = {math.dist(cpsa.P_w, (0, 0, 0)):.4f} m\n")
    out.write(f"  f        = {_fmt(cpsa.f)}\n  p        = {_fmt(cpsa.p)}\n")
    out.write(f"  theta_sw = {cpsa.theta_sw:+.4f} rad ({math.degrees(cpsa.theta_sw):+.2f}°)\n")
    out.write("HAT\n")
    out.write(f"  r        = {_fmt(hat.r)}\n  l        = {_fmt(hat.l)}\n")
    out.write(f"  alpha    = {hat.alpha:.4f} rad ({math.degrees(hat.alpha):.2f}°)\n")
    out.write(f"  f        = {_fmt(hat.f)}\n  p        = {_fmt(hat.p)}\n")
    return EXIT_OK


def _command_parse(args: argparse.Namespace, out: TextIO) -> int:
    from a2ml_tamp.language.command import run_parse_command

    return run_parse_command(args.text, out, sys.stderr)


def _print_summary(result: Any, out: TextIO) -> None:
    out.write(f"status: {result.status}")
    if result.message:
        out.write(f" — {result.message}")
    out.write("\n")
    for warning in result.arm.warnings:
        out.write(f"warning: {warning}\n")
    for replan in result.replans:
        facts = ", ".join(replan.facts_added) or "none"
        out.write(
            f"replan {replan.iteration}: {replan.failed_action} failed ({replan.reason}); "
            f"added {facts}; replanned from the {replan.replanned_from}\n"
        )
    for step in result.steps:
        kind = step.result.decomposition.type.value if step.result is not None else "symbolic"
        backends = ",".join(r.backend for r in step.result.segments) if step.result else ""
        out.write(
            f"  {step.index + 1:>2}. {step.action!s:<34} type {kind:<4} "
            f"{step.t_start:7.2f}–{step.t_end:7.2f} s  {backends}\n"
        )
    v = result.verification
    clearance = v.get("min_clearance")
    clearance_text = f"{clearance * 1000:.1f} mm" if isinstance(clearance, float) else "n/a"
    out.write(
        f"verification: {'ok' if v.get('ok') else 'NOT ok'}; max limit violation "
        f"{v.get('max_limit_violation', 0.0):.2e} rad; min clearance {clearance_text}\n"
    )
    t = result.timings
    out.write(
        f"timings: symbolic {t.get('symbolic_s', 0):.2f} s, geometric "
        f"{t.get('geometric_s', 0):.2f} s, total {t.get('total_s', 0):.2f} s; "
        f"trajectory {result.trajectory.duration:.2f} s\n"
    )


def _command_solve(args: argparse.Namespace, out: TextIO) -> int:
    from pathlib import Path

    from a2ml_tamp.facade import solve
    from a2ml_tamp.outputs.exports import write_export
    from a2ml_tamp.outputs.progress import progress_reporter
    from a2ml_tamp.outputs.result import result_to_json

    quiet = args.quiet or not sys.stdout.isatty()
    with progress_reporter(enabled=not quiet) as progress:
        result = solve(
            args.domain,
            args.problem,
            scene=args.scene,
            robot=args.robot,
            planner=args.planner,
            backend=args.backend,
            timeout_s=args.timeout_s,
            seed=args.seed,
            progress=progress,
        )
    if not args.quiet:
        _print_summary(result, out)
    data = result_to_json(result)
    if args.out:
        write_export(data, Path(args.out), args.format)
        if not args.quiet:
            out.write(f"wrote {args.out} ({args.format})\n")
    if args.plot:
        from a2ml_tamp.outputs.plots import write_plots

        written = write_plots(data, Path(args.plot))
        if not args.quiet:
            out.write(f"wrote {len(written)} plots to {args.plot}\n")
    return EXIT_CODES[TaskStatus(result.status)]


def _load_result(path: str) -> dict[str, Any]:
    from pathlib import Path

    from a2ml_tamp.outputs.result import load_result

    return load_result(Path(path))


def _command_plot(args: argparse.Namespace, out: TextIO) -> int:
    from pathlib import Path

    from a2ml_tamp.outputs.plots import write_plots

    written = write_plots(_load_result(args.result), Path(args.directory))
    for path in written:
        out.write(f"{path}\n")
    return EXIT_OK


def _command_view(args: argparse.Namespace, out: TextIO) -> int:
    from pathlib import Path

    from a2ml_tamp.outputs.viewer import write_viewer

    target = Path(args.out) if args.out else Path(args.result).with_suffix(".html")
    write_viewer(_load_result(args.result), target)
    out.write(f"{target}\n")
    return EXIT_OK


def _command_serve(args: argparse.Namespace, out: TextIO) -> int:
    import os
    from pathlib import Path

    from a2ml_tamp.api.server import run
    from a2ml_tamp.arm.registry import ROBOTS_DIR_VARIABLE

    if args.robots:
        folder = Path(args.robots).resolve()
        if not folder.is_dir():
            raise A2mlError(f"--robots: {args.robots!r} is not a folder")
        os.environ[ROBOTS_DIR_VARIABLE] = str(folder)  # the planning workers inherit it

    return run(host=args.host, port=args.port, workers=args.workers)


def _command_act(args: argparse.Namespace, out: TextIO) -> int:
    from pathlib import Path

    from a2ml_tamp.facade import plan_action, resolve_robot, resolve_scene
    from a2ml_tamp.outputs.exports import write_export

    scene = resolve_scene(args.scene, None)
    arm = resolve_robot(args.robot, scene)
    if args.q:
        q_start: Any = _parse_q(args.q, args.deg)
    else:
        based = scene.in_base_frame(arm.shoulder_centre, arm.name)
        q_start = based.start_configuration(arm.name)
        q_start = arm.home if q_start is None else q_start
    action = plan_action(
        arm,
        scene,
        q_start,
        args.action,
        backend=args.backend,
        timeout_s=args.timeout_s,
        seed=args.seed,
    )
    data = action.to_json()
    if not args.quiet:
        out.write(f"status: {action.status}")
        out.write(f" — {action.message}\n" if action.message else "\n")
        for warning in arm.warnings:
            out.write(f"warning: {warning}\n")
        if action.segments:
            out.write(f"a2ml: {action.a2ml}\n")
        v = data["verification"]
        clearance = v.get("min_clearance")
        text = f"{clearance * 1000:.1f} mm" if isinstance(clearance, float) else "n/a"
        out.write(
            f"verification: {'ok' if v.get('ok') else 'NOT ok'}; min clearance {text}; "
            f"trajectory {action.trajectory.duration:.2f} s; planned in "
            f"{data['timings']['total_s']:.2f} s\n"
        )
    if args.out:
        write_export(data, Path(args.out), args.format)
        if not args.quiet:
            out.write(f"wrote {args.out} ({args.format})\n")
    return EXIT_CODES[task_status(action.status)]


def _command_setup(args: argparse.Namespace, out: TextIO) -> int:
    from pathlib import Path

    from a2ml_tamp.arm.setup_draft import check_descriptor, draft_descriptor, draft_yaml

    if args.check:
        lines = check_descriptor(args.urdf)
        for line in lines:
            out.write(f"{line}\n")
        problems = [line for line in lines if ": warning: " not in line]
        if not problems:
            out.write(f"{args.urdf}: ok\n")
        return EXIT_BAD_INPUT if problems else EXIT_OK
    if not args.base or not args.hand:
        raise A2mlError("setup needs --base FRAME and --hand FRAME (or --check DESCRIPTOR)")
    output = Path(args.output) if args.output else None
    draft = draft_descriptor(
        args.urdf,
        args.base,
        args.hand,
        name=args.name,
        output=output,
        package_dirs=tuple(args.package_dir or ()),
        samples=args.samples,
        seed=args.seed,
    )
    text = draft_yaml(draft)
    if output is None:
        out.write(text)
        return EXIT_OK
    output.write_text(text, encoding="utf-8")
    for note in draft.notes:
        out.write(f"note: {note}\n")
    out.write(f"{output}\n")
    return EXIT_OK


def _add_timeout_argument(parser: argparse.ArgumentParser) -> None:
    """The one time-budget option of the planning commands."""
    parser.add_argument(
        "--timeout-s",
        "--timeout",
        dest="timeout_s",
        type=float,
        default=DEFAULT_TIMEOUT_S,
        help=f"time budget [s] (default {DEFAULT_TIMEOUT_S:g}; --timeout is its former name)",
    )


def _command_worker(args: argparse.Namespace, out: TextIO) -> int:
    try:
        from a2ml_tamp.api.celery_app import run_worker
    except ImportError:
        sys.stderr.write("a2ml-tamp worker: needs pip install 'a2ml-tamp[cluster]'\n")
        return EXIT_BAD_INPUT

    return run_worker(args.broker, args.concurrency, args.hostname, args.loglevel)


def _command_batch(args: argparse.Namespace, out: TextIO) -> int:
    from a2ml_tamp.api.batch import run_batch

    return run_batch(
        args.problems,
        out=args.out,
        robot=args.robot,
        domain=args.domain,
        workers=args.workers,
        broker=args.broker,
        planner=args.planner,
        backend=args.backend,
        timeout_s=args.timeout_s,
        seed=args.seed,
        stream=out,
    )


_Commands = argparse._SubParsersAction  # the parser's sub-command group


def _add_robots_command(sub: _Commands) -> None:
    """`robots`: the shipped robots, their joints and limits."""
    robots = sub.add_parser("robots", help="list the shipped robots, their joints and limits")
    robots.add_argument("--json", action="store_true", help="machine-readable output")
    robots.set_defaults(handler=_command_robots)


def _add_inspect_command(sub: _Commands) -> None:
    """`inspect`: an arm's CPSA and HAT states at q."""
    inspect = sub.add_parser("inspect", help="print an arm's CPSA and HAT states at q")
    inspect.add_argument("robot", help="a shipped robot's name or a descriptor path")
    inspect.add_argument("--q", help="7 comma-separated joint values (default: the arm's home)")
    inspect.add_argument("--deg", action="store_true", help="--q is in degrees")
    inspect.add_argument("--json", action="store_true", help="machine-readable output")
    inspect.set_defaults(handler=_command_inspect)


def _add_solve_command(sub: _Commands) -> None:
    """`solve`: a PDDL task planned into a validated joint trajectory."""
    solve = sub.add_parser("solve", help="plan a PDDL task into a validated joint trajectory")
    solve.add_argument("domain", help="a shipped domain's name or a domain.pddl file")
    solve.add_argument("problem", help="a shipped problem (domain/name) or a problem.pddl file")
    solve.add_argument("--scene", help="scene file (default: <problem>.scene.yaml beside it)")
    solve.add_argument("--robot", help="a shipped robot's name or a descriptor path")
    solve.add_argument("--planner", default="pyperplan", help="pyperplan | fast-downward")
    solve.add_argument("--backend", default="auto", help=BACKEND_HELP)
    _add_timeout_argument(solve)
    solve.add_argument("--seed", type=int, default=0)
    solve.add_argument("--out", help="write the plan result here")
    solve.add_argument(
        "--format",
        default="json",
        choices=("json", "csv", "ros"),
        help="--out as the plan result JSON, CSV (t, q1..q7, qd1..qd7) or a ROS-style "
        "joint trajectory JSON",
    )
    solve.add_argument("--plot", metavar="DIR", help="write PNG plots of the result here")
    solve.add_argument("--quiet", action="store_true", help="print nothing but errors")
    solve.set_defaults(handler=_command_solve)


def _add_act_command(sub: _Commands) -> None:
    """`act`: one A²ML action planned into a validated joint trajectory."""
    act = sub.add_parser("act", help="plan one A²ML action into a validated joint trajectory")
    act.add_argument("robot", help="a shipped robot's name or a descriptor path")
    act.add_argument("action", help='the action, e.g. "GC(A) = {...}; PC(A) = {...}"')
    act.add_argument("--scene", help="scene file (default: an empty scene)")
    act.add_argument("--q", help="start: 7 comma-separated joint values (default: the scene's)")
    act.add_argument("--deg", action="store_true", help="--q is in degrees")
    act.add_argument("--backend", default="auto", help=BACKEND_HELP)
    _add_timeout_argument(act)
    act.add_argument("--seed", type=int, default=0)
    act.add_argument("--out", help="write the plan result (one step) here")
    act.add_argument("--format", default="json", choices=("json", "csv", "ros"))
    act.add_argument("--quiet", action="store_true", help="print nothing but errors")
    act.set_defaults(handler=_command_act)


def _add_plot_command(sub: _Commands) -> None:
    """`plot`: PNG plots of a plan result JSON."""
    plot = sub.add_parser("plot", help="write PNG plots of a plan result JSON")
    plot.add_argument("result", metavar="PLAN.json")
    plot.add_argument("directory", metavar="DIR")
    plot.set_defaults(handler=_command_plot)


def _add_view_command(sub: _Commands) -> None:
    """`view`: a self-contained HTML viewer of a plan result."""
    view = sub.add_parser("view", help="write a self-contained HTML viewer of a plan result")
    view.add_argument("result", metavar="PLAN.json")
    view.add_argument("--out", metavar="FILE.html", help="default: PLAN.html beside the result")
    view.set_defaults(handler=_command_view)


def _add_serve_command(sub: _Commands) -> None:
    """`serve`: the HTTP service."""
    serve = sub.add_parser("serve", help="run the HTTP service (POST /plan)")
    serve.add_argument("--host", default="127.0.0.1")
    serve.add_argument("--port", type=int, default=8000)
    serve.add_argument("--workers", type=int, default=2, help="planning worker processes")
    serve.add_argument(
        "--robots",
        metavar="DIR",
        help="a folder of the operator's robots (one sub-folder with an arm.yaml each); "
        "requests name them like shipped robots (default: $A2ML_TAMP_ROBOTS_DIR)",
    )
    serve.set_defaults(handler=_command_serve)


def _add_setup_command(sub: _Commands) -> None:
    """`setup`: a descriptor draft for the arm of a URDF, or `--check` of a descriptor."""
    setup = sub.add_parser(
        "setup",
        help="draft a descriptor for the arm of a URDF (or --check an existing descriptor)",
    )
    setup.add_argument("urdf", metavar="URDF|DESCRIPTOR", help="a URDF path or package:// name")
    setup.add_argument("--base", metavar="FRAME", help="the base frame (on the arm's mount)")
    setup.add_argument("--hand", metavar="FRAME", help="the hand frame (moved by joint 7)")
    setup.add_argument("-o", "--output", metavar="arm.yaml", help="default: print the draft")
    setup.add_argument("--name", help="the robot's name (default: URDF name and hand frame)")
    setup.add_argument(
        "--package-dir", action="append", metavar="DIR", help="a folder of packages (repeat)"
    )
    setup.add_argument("--samples", type=int, default=10_000, help="collision-matrix samples")
    setup.add_argument("--seed", type=int, default=0, help="collision-matrix sampling seed")
    setup.add_argument(
        "--check", action="store_true", help="report every problem of descriptor URDF|DESCRIPTOR"
    )
    setup.set_defaults(handler=_command_setup)


def _add_worker_command(sub: _Commands) -> None:
    """`worker`: a Celery planning worker for the service."""
    worker = sub.add_parser("worker", help="run a Celery planning worker for the service")
    worker.add_argument("--broker", help="redis://host:port/db (default: $A2ML_TAMP_BROKER_URL)")
    worker.add_argument("--concurrency", type=int, default=1, help="planning processes")
    worker.add_argument("--hostname", help="the worker's name (default: a2ml-tamp@HOST)")
    worker.add_argument("--loglevel", default="INFO")
    worker.set_defaults(handler=_command_worker)


def _add_batch_command(sub: _Commands) -> None:
    """`batch`: many problems planned in parallel, one result file each."""
    batch = sub.add_parser("batch", help="plan many problems in parallel, one result file each")
    batch.add_argument("problems", nargs="+", metavar="PROBLEM", help="domain/name or a file")
    batch.add_argument("--out", required=True, metavar="DIR", help="where the results go")
    batch.add_argument("--robot", help="a shipped robot's name (default: the scene's)")
    batch.add_argument("--domain", help="the domain file of problem files (default: beside)")
    where = batch.add_mutually_exclusive_group()
    where.add_argument("--workers", type=int, help="processes on this machine (default: cores)")
    where.add_argument("--broker", help="redis://host:port/db: plan on the Celery workers")
    batch.add_argument("--planner", default="pyperplan")
    batch.add_argument("--backend", default="auto", help=BACKEND_HELP)
    _add_timeout_argument(batch)
    batch.add_argument("--seed", type=int, default=0)
    batch.set_defaults(handler=_command_batch)


def _add_parse_command(sub: _Commands) -> None:
    """`parse`: an A²ML text or file checked and printed in its normal form."""
    parse = sub.add_parser("parse", help="check an A²ML text or file; print its normal form")
    parse.add_argument("text", metavar="TEXT|FILE")
    parse.set_defaults(handler=_command_parse)


_COMMANDS: tuple[Callable[[_Commands], None], ...] = (
    _add_robots_command,
    _add_inspect_command,
    _add_solve_command,
    _add_act_command,
    _add_plot_command,
    _add_view_command,
    _add_serve_command,
    _add_setup_command,
    _add_worker_command,
    _add_batch_command,
    _add_parse_command,
)
"""The sub-commands in the order `--help` lists them."""


def build_parser() -> argparse.ArgumentParser:
    """The CLI's parser: one sub-command per `_add_*_command`, then the transfer commands."""
    parser = argparse.ArgumentParser(
        prog="a2ml-tamp",
        description="Task-and-motion planning for 7-DoF anthropomorphic arms with A²ML.",
    )
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")
    for add_command in _COMMANDS:
        add_command(sub)
    from a2ml_tamp.transfer.command import add_commands as add_transfer_commands

    add_transfer_commands(sub)
    return parser


def main(argv: Sequence[str] | None = None, out: TextIO | None = None) -> int:
    """Run the CLI; returns the exit code."""
    out = out or sys.stdout
    parser = build_parser()
    args = parser.parse_args(argv)
    handler: Callable[[argparse.Namespace, TextIO], int] = args.handler
    try:
        return handler(args, out)
    except A2mlError as exc:
        sys.stderr.write(f"a2ml-tamp {args.command}: {exc}\n")
        return EXIT_BAD_INPUT
    except BrokenPipeError:  # e.g. piped into `head`
        sys.stdout = open(__import__("os").devnull, "w")  # noqa: SIM115
        return EXIT_OK
    except KeyboardInterrupt:
        sys.stderr.write("interrupted\n")
        return 130


if __name__ == "__main__":
    raise SystemExit(main())
