"""The Panda by its old names: ``Panda`` is :class:`~utamp.arm.robot.RobotArm` with the
Panda's model (utamp/scene/robots/panda.toml), and its constants as module names."""

from __future__ import annotations

import numpy as np

from ..scene.robots import arm_model
from .robot import (
    ANGLE_TOL,
    ITERATIONS,
    LIMIT_EPS,
    POSITION_TOL,
    SOLVE_TOL,
    IKResult,
    RobotArm,
    _quat_xyzw,
    angle_between,
    arm_chain,
    fmt_length,
    hand_to_tool,
    skeleton,
)

__all__ = ["ANGLE_TOL", "ARM_JOINTS", "FINGER_TRAVEL", "HAND_TO_TARGET", "ITERATIONS",
           "LIMIT_EPS", "POSITION_TOL", "REST", "SOLVE_TOL", "IKResult", "Panda",
           "_quat_xyzw", "angle_between", "fmt_length", "panda_chain", "skeleton"]

_M = arm_model("panda")
REST: np.ndarray = _M.rest
FINGER_TRAVEL: float = _M.finger_travel
HAND_TO_TARGET = hand_to_tool("panda")
ARM_JOINTS = len(_M.rest)


class Panda(RobotArm):
    """A :class:`RobotArm` that is the Panda."""

    def __init__(self, base: np.ndarray, facing: np.ndarray | None = None,
                 yaw: float | None = None, model: str = "panda") -> None:
        super().__init__(base, facing, yaw, model)


def panda_chain():
    """The Panda's chain from its URDF (no pybullet client needed)."""
    return arm_chain("panda")
