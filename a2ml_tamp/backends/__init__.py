"""Segment solvers behind one protocol: QP (eq. 7), RRT (OMPL), GPM baseline (eqs. 15–16)."""
