"""What the segment solvers, the decomposer and the PDDL reader share about motion: the
action-type table of fig. 3, the local state variables as plain values (and where a path
primitive moves its variable), and the eq. 9 durations of segments."""
