"""Stopping a process and everything it started, whatever session its children put
themselves in.

A planning worker starts the symbolic planner's worker in a session of its own, which may start
Fast Downward in yet another: killing the worker's process group would orphan them. So the
tree is found through the parent links of /proc, frozen (SIGSTOP, so nothing forks while it is
collected), then killed (SIGKILL) process by process and group by group. Where /proc is
missing (not Linux), the worker's own process group is killed.
"""

from __future__ import annotations

import contextlib
import os
import signal
from pathlib import Path

_PROC = Path("/proc")


def _parents() -> dict[int, int]:
    """pid -> parent pid of every process visible in /proc."""
    parents: dict[int, int] = {}
    for entry in _PROC.iterdir() if _PROC.is_dir() else ():
        if not entry.name.isdigit():
            continue
        try:
            stat = (entry / "stat").read_text()
        except OSError:
            continue  # ended meanwhile
        # "pid (comm) state ppid ...": comm may hold spaces and parentheses
        fields = stat[stat.rfind(")") + 2 :].split()
        if len(fields) >= 2:
            parents[int(entry.name)] = int(fields[1])
    return parents


def descendants(pid: int) -> list[int]:
    """The processes started, directly or not, by `pid` (not `pid` itself)."""
    children: dict[int, list[int]] = {}
    for child, parent in _parents().items():
        children.setdefault(parent, []).append(child)
    found: list[int] = []
    stack = list(children.get(pid, ()))
    while stack:
        child = stack.pop()
        found.append(child)
        stack.extend(children.get(child, ()))
    return found


def _signal(pid: int, sig: int) -> None:
    with contextlib.suppress(ProcessLookupError, PermissionError):
        os.kill(pid, sig)


def kill_tree(pid: int) -> None:
    """SIGKILL `pid`, every process below it, and their process groups (except our own)."""
    own_group = os.getpgrp()
    frozen: set[int] = set()
    tree = [pid]
    for _ in range(5):  # freeze until no new process appears below a frozen one
        for member in tree:
            if member not in frozen:
                _signal(member, signal.SIGSTOP)
                frozen.add(member)
        tree = [pid, *descendants(pid)]
        if set(tree) <= frozen:
            break
    groups: set[int] = set()
    for member in frozen | set(tree):
        with contextlib.suppress(ProcessLookupError, PermissionError):
            groups.add(os.getpgid(member))
        _signal(member, signal.SIGKILL)
    for group in groups - {own_group}:
        with contextlib.suppress(ProcessLookupError, PermissionError):
            os.killpg(group, signal.SIGKILL)
