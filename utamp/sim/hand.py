"""The hand as three boxes in the hand frame: a palm and two fingers.

Hand frame (as in utamp.geometry.grasps): the approach direction is +z, finger 1 on -y,
finger 2 on +y, the origin at the contact point of the palm. The palm lies behind the
contact plane (z < 0); the fingers reach forward (z > 0) along the object's sides, opened
to the object's width between the finger parts.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..geometry import Pose
from ..geometry.grasps import FINGER_LENGTH
from ..geometry.parts import axis

PALM_THICKNESS = 0.01   # metres, along the approach axis
PALM_HEIGHT = 0.03      # along x_hand
FINGER_THICKNESS = 0.008
FINGER_WIDTH = 0.015    # along x_hand
# along the approach axis, at most the object's depth (utamp.geometry.grasps, where the
# abstraction's top-grasp reduction asks for it too)


@dataclass(frozen=True)
class HandPart:
    name: str               # "palm" | "finger1" | "finger2"
    offset: Pose            # in the hand frame
    size: np.ndarray


def hand_parts(grasp: tuple[str, str, str] | None, object_size) -> list[HandPart]:
    """The palm and fingers for ``grasp`` of an object of ``object_size`` (fingers opened
    to its width); with no grasp (moving empty) they are opened to 8 cm."""
    if grasp is None:
        span, depth = 0.08, FINGER_LENGTH
    else:
        s = np.asarray(object_size, float)
        span = float(s[axis(grasp[1])])
        depth = float(s[axis(grasp[0])])
    length = min(FINGER_LENGTH, depth)
    width = span + 2 * FINGER_THICKNESS
    eye = np.eye(3)
    return [
        HandPart("palm", Pose(np.array([0.0, 0.0, -PALM_THICKNESS / 2]), eye),
                 np.array([PALM_HEIGHT, width, PALM_THICKNESS])),
        HandPart("finger1", Pose(np.array([0.0, -(span + FINGER_THICKNESS) / 2, length / 2]),
                                 eye), np.array([FINGER_WIDTH, FINGER_THICKNESS, length])),
        HandPart("finger2", Pose(np.array([0.0, (span + FINGER_THICKNESS) / 2, length / 2]),
                                 eye), np.array([FINGER_WIDTH, FINGER_THICKNESS, length])),
    ]
