"""Action types I–VII: GC(A), PC(A) in, movement segments out, with Opt1 / Opt2."""
