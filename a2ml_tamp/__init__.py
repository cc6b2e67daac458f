"""a2ml-tamp: task-and-motion planning for 7-DoF anthropomorphic arms with A²ML.

The facade (docs/ARCHITECTURE.md, "Contracts"):

    from a2ml_tamp import load_arm, robot_names, solve, plan_action
    arm = load_arm("coman_right_arm")
    s = arm.cpsa(q); h = arm.hat(q)
    arm.jacobian_cpsa(q), arm.jacobian_hat(q)
    arm.ik_cpsa(s, q_seed), arm.ik_hat(h, q_seed)
    result = solve("push_box", "push_box/paper_task", robot="coman_right_arm")
    action = plan_action(arm, scene, q0, "GC(A) = {…}; PC(A) = {…}")
"""

from a2ml_tamp.arm import Arm, CpsaState, HatState, load_arm, robot_names
from a2ml_tamp.errors import A2mlError
from a2ml_tamp.facade import plan_action, solve

__version__ = "0.1.0"

__all__ = [
    "A2mlError",
    "Arm",
    "CpsaState",
    "HatState",
    "__version__",
    "load_arm",
    "plan_action",
    "robot_names",
    "solve",
]
