"""The scene layer: obstacles, the arm's collision geometry, distances, trajectory validation."""
