"""Task-and-motion planning: grounding, the geometric world state, the feedback loop."""
