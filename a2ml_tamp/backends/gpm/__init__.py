"""The gradient projection baseline of eqs. 15-16 and its wrist path."""
