"""Annotated PDDL domains and the symbolic planners (unified-planning)."""
