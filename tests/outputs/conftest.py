"""Plan results to look at, made fast: a two-action task on COMAN (a wrist goal, then a
push that carries a box with the hand, then a symbolic step), and a symbolic-only task."""

from __future__ import annotations

import copy

import pytest

from a2ml_tamp.facade import solve
from a2ml_tamp.outputs.result import result_to_json

TINY_DOMAIN = """
(define (domain tiny)
  (:requirements :strips :typing)
  (:types thing)
  (:constants box - thing)
  (:predicates (low) (high) (pushed))
  (:action lift
    :parameters ()
    ;; @gc {Pw^g(Pw=[0.20, -0.10, -0.05])}
    :precondition (low)
    :effect (and (not (low)) (high)))
  (:action push
    :parameters ()
    ;; @pc {Pw Ow theta_sw^p(Pw=(linear, d=[0, 1, 0], S=0.08), Ow=void, theta_sw=void)}
    ;; @carries box
    :precondition (high)
    :effect (pushed))
  (:action note
    :parameters ()
    :precondition (pushed)
    :effect (and (not (high)) (low))))
"""
TINY_PROBLEM = "(define (problem p) (:domain tiny) (:init (low)) (:goal (and (pushed) (low))))"
TINY_SCENE = {
    "frame": "shoulder",
    "obstacles": [
        {
            "name": "table",
            "shape": "box",
            "size": [0.3, 0.5, 0.04],
            "pose": {"xyz": [0.27, 0, -0.3]},
        },
        {
            "name": "post",
            "shape": "cylinder",
            "radius": 0.02,
            "length": 0.3,
            "pose": {"xyz": [0.32, -0.3, -0.15]},
        },
    ],
    "objects": [
        {
            "name": "box",
            "shape": "box",
            "size": [0.04, 0.04, 0.04],
            "pose": {"xyz": [0.25, -0.02, -0.05]},
        },
        {"name": "ball", "shape": "sphere", "radius": 0.03, "pose": {"xyz": [0.3, -0.2, -0.25]}},
    ],
}

SYMBOLIC_DOMAIN = """
(define (domain words)
  (:requirements :strips)
  (:predicates (a) (b))
  (:action go :parameters () :precondition (a) :effect (and (not (a)) (b))))
"""
SYMBOLIC_PROBLEM = "(define (problem w) (:domain words) (:init (a)) (:goal (b)))"


@pytest.fixture(scope="session")
def tiny_task():
    """The TaskResult of the tiny task (solved)."""
    result = solve(
        TINY_DOMAIN, TINY_PROBLEM, scene=TINY_SCENE, robot="coman_right_arm", timeout_s=60
    )
    assert result.status == "solved", result.message
    return result


@pytest.fixture(scope="session")
def _tiny_data(tiny_task):
    return result_to_json(tiny_task)


@pytest.fixture
def tiny_data(_tiny_data):
    """The tiny task's plan result JSON (a fresh copy per test)."""
    return copy.deepcopy(_tiny_data)


@pytest.fixture(scope="session")
def symbolic_data():
    """The plan result of a task without geometry: one sample, no segments."""
    result = solve(SYMBOLIC_DOMAIN, SYMBOLIC_PROBLEM, robot="coman_right_arm", timeout_s=30)
    assert result.status == "solved", result.message
    return result_to_json(result)
