"""The sampling segment solver: the RRT in joint space or in a segment's constrained
CPSA/HAT space (through the OMPL adapter), path shortcutting and smoothing, and timing."""
