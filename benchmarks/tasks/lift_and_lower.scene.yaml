# An empty scene: the arm's own body (self-collisions) is all there is to avoid.
obstacles: []
