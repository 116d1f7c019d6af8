"""hypothesis strategies for geometry: sizes, angles, poses, grasps, placements, scenes."""

from __future__ import annotations

import numpy as np
from hypothesis import strategies as st

from utamp.geometry import Box, Pose, legal_grasps, legal_placements, rotation_from_rpy

angles = st.floats(-np.pi, np.pi, allow_nan=False)
sizes = st.tuples(*(st.floats(0.02, 0.4) for _ in range(3))).map(np.array)
positions = st.tuples(*(st.floats(-2, 2) for _ in range(3))).map(np.array)
grasps = st.sampled_from(legal_grasps())
side_placements = st.sampled_from(legal_placements()[:-1])
quarter = st.integers(0, 3).map(lambda k: k * np.pi / 2)


@st.composite
def poses(draw):
    return Pose(draw(positions), rotation_from_rpy(draw(angles), draw(angles), draw(angles)))


@st.composite
def upright_poses(draw, position):
    """Any yaw, tilted by multiples of π/2 (the poses perception supports)."""
    return Pose(position, rotation_from_rpy(draw(quarter), draw(quarter), draw(angles)))


@st.composite
def tabletop_scenes(draw, max_objects: int = 5):
    """A table, well separated boxes standing on it (any yaw), and their tabletop parts.

    Objects sit on a grid of 0.5 m cells, so any two are at least 0.5 m apart: "free room".
    """
    from utamp.geometry import tabletop_parts
    table = Box("table", np.array([2.0, 2.0, 0.1]), Pose(np.array([0.0, 0.0, -0.05]),
                                                          np.eye(3)), "support")
    n = draw(st.integers(1, max_objects))
    cells = draw(st.lists(st.tuples(st.integers(0, 3), st.integers(0, 3)), min_size=n,
                          max_size=n, unique=True))
    objects = []
    for i, (cx, cy) in enumerate(cells):
        size = np.array([draw(st.floats(0.04, 0.12)) for _ in range(3)])
        yaw = draw(angles)
        pos = np.array([-0.75 + 0.5 * cx, -0.75 + 0.5 * cy, size[2] / 2.0])
        objects.append(Box(f"b{i}", size, Pose(pos, rotation_from_rpy(0, 0, yaw))))
    parts = tabletop_parts(table, objects, free_room=False)
    return objects, parts
