"""Short names of the five local state variables, as the language tests write them."""

from a2ml_tamp.language import StateVariable

Os, th_e, Ow, Pw, th_sw = (
    StateVariable.O_S,
    StateVariable.THETA_E,
    StateVariable.O_W,
    StateVariable.P_W,
    StateVariable.THETA_SW,
)
