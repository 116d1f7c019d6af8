"""The 24 legal grasps and the hand pose each one fixes in the object frame (1ξh).

A grasp names three parts of the object: the one the palm touches and the ones finger 1
and finger 2 touch. Hand frame: the approach direction (palm towards object) is +z_hand;
finger 1 sits on the -y_hand side, finger 2 on +y_hand. Hence, in the object frame,
``R[:, 2] = -n(palm)``, ``R[:, 1] = -n(finger1)``, ``R[:, 0] = R[:, 1] x R[:, 2]``, and the
hand's origin is the centroid of the palm's face. 24 = 6 palm sides x 2 finger axes
perpendicular to the palm x 2 finger orders: the 24 rotations of a cube.
"""

from __future__ import annotations

from functools import cache, lru_cache

import numpy as np

from .errors import GeometryError
from .parts import SIDES, centroid, check_part, normal, opposite, part_from_normal, size_key
from .pose import Pose, frozen

Grasp = tuple[str, str, str]  # (palm, finger1, finger2)

# how far the simulated hand's fingers reach beyond the palm (utamp.sim.hand): a grasp
# whose palm is on a box's top needs the box at least this tall, or the fingertips meet
# the surface it stands on
FINGER_LENGTH = 0.04


@cache
def legal_grasps() -> tuple[Grasp, ...]:
    """Every (palm, finger1, finger2): fingers on opposite sides perpendicular to the palm."""
    out = []
    for palm in SIDES:
        for f1 in SIDES:
            if abs(float(normal(palm) @ normal(f1))) < 0.5:
                out.append((palm, f1, opposite(f1)))
    return tuple(out)


def check_grasp(palm: str, finger1: str, finger2: str) -> Grasp:
    for p in (palm, finger1, finger2):
        check_part(p, allow_in=False)
    g = (palm, finger1, finger2)
    if g not in legal_grasps():
        raise GeometryError(f"({palm}, {finger1}, {finger2}) is not a legal grasp: the fingers "
                            "must touch opposite sides perpendicular to the palm's side")
    return g


def grasp_rotation(palm: str, finger1: str, finger2: str) -> np.ndarray:
    """1R_h: the hand's orientation in the object frame."""
    check_grasp(palm, finger1, finger2)
    R = np.empty((3, 3))
    R[:, 2] = -normal(palm)
    R[:, 1] = -normal(finger1)
    R[:, 0] = np.cross(R[:, 1], R[:, 2])
    return R


def grasp_pose(palm: str, finger1: str, finger2: str, size) -> Pose:
    """1ξh: the hand pose in the object frame for this grasp of a box of ``size``."""
    return _grasp_pose(palm, finger1, finger2, size_key(size))


@lru_cache(maxsize=4096)
def _grasp_pose(palm: str, finger1: str, finger2: str, size: tuple[float, ...]) -> Pose:
    # poses are immutable, and a task asks for the same few grasps of the same few sizes
    # thousands of times (the arm's feasibility pass)
    return frozen(Pose(centroid(palm, np.array(size)), grasp_rotation(palm, finger1,
                                                                     finger2)))



def grasp_from_pose(hand_in_object: Pose) -> Grasp:
    """The grasp whose rotation 1R_h is the given one (inverse of grasp_rotation)."""
    R = hand_in_object.rotation
    palm = part_from_normal(-R[:, 2])
    f1 = part_from_normal(-R[:, 1])
    return check_grasp(palm, f1, opposite(f1))
