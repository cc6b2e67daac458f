"""The A²ML motion language (Fang et al., RAS 2019, sec. 4): state variables, primitives,
segments, actions, tasks, action constraints, the notation (parser and printer), the timing of
eq. 9 and the connections of App. A. See NOTATION.md for the notation."""
