"""The arm layer: a 7-DoF anthropomorphic arm in the CPSA and HAT spaces (section 4.2)."""

from a2ml_tamp.arm.model import Arm, ArmDifferential, ArmPose
from a2ml_tamp.arm.registry import load_arm, robot_names
from a2ml_tamp.arm.states import CpsaState, HatState

__all__ = ["Arm", "ArmDifferential", "ArmPose", "CpsaState", "HatState", "load_arm", "robot_names"]
