"""The walls of a solid container: a space tagged ``solid`` gets a floor and three side
walls just outside its box, open on the side that faces the robot (the hand reaches in from
there) and at the top: the hand descends onto the pre-grasp pose in front of the space with
its fingers reaching over the space's front edge, so a lid would be hit (a bin or a tray,
not a closed cupboard). Walls are ``WALL`` thick and named ``{space}/floor``,
``{space}/back``, ``{space}/left``, ... by the space's own axes."""

from __future__ import annotations

import numpy as np

from ..geometry import Box, Pose
from ..scene.model import Item

WALL = 0.005   # metres


def container_walls(space: Item, robot_base: np.ndarray) -> list[Box]:
    """Four boxes around ``space``; the side whose outward normal points most towards the
    robot base (in the table plane) stays open, and so does the top."""
    R, c, h = space.pose.rotation, space.pose.position, np.asarray(space.size) / 2.0
    to_robot = np.asarray(robot_base, float) - c
    to_robot[2] = 0.0
    sides = [(ax, sg) for ax in (0, 1) for sg in (-1.0, 1.0)]
    open_side = max(sides, key=lambda s: float(s[1] * R[:, s[0]] @ to_robot))
    names = {(0, -1.0): "back", (0, 1.0): "front", (1, -1.0): "right", (1, 1.0): "left",
             (2, -1.0): "floor", (2, 1.0): "ceiling"}
    out = []
    for ax, sg in [*sides, (2, -1.0)]:
        if (ax, sg) == open_side:
            continue
        size = 2 * h + 2 * WALL
        size[ax] = WALL
        local = np.zeros(3)
        local[ax] = sg * (h[ax] + WALL / 2)
        out.append(Box(f"{space.name}/{names[(ax, sg)]}", size,
                       Pose(c + R @ local, R), "support"))
    return out
