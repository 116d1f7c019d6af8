"""The 36 (+ ``in``/``in``) placements and the pose each fixes for o1 on its support o2.

A placement names the part ``part1`` of the placed object o1 that touches the part
``part2`` of the support o2. The object-support pose 2ξ1 (o1 in o2's frame):

- 2R1 is the *minimal* rotation taking n1(part1) onto -n2(part2): the identity if they
  already agree, a quarter turn about their cross product if they are perpendicular, and a
  half turn (about z when z is perpendicular to them, else about x) if they are opposite;
- 2p1 = n2(part2) * (Δ2[axis(part2)] + Δ1[axis(part1)]) / 2: the faces touch, centred.

``in``/``in`` (an object inside a container space) is the identity. This reproduces all four
rows of the paper's placement table (tests/test_geometry.py).
"""

from __future__ import annotations

from functools import cache, lru_cache

import numpy as np

from .errors import GeometryError
from .parts import SIDES, axis, check_part, normal, size_key
from .pose import Pose, frozen

Placement = tuple[str, str]  # (part1 of the placed object, part2 of the support)


@cache
def legal_placements() -> tuple[Placement, ...]:
    """The 36 side pairs, then ("in", "in")."""
    return (*((a, b) for a in SIDES for b in SIDES), ("in", "in"))


def check_placement(part1: str, part2: str) -> Placement:
    check_part(part1)
    check_part(part2)
    if (part1 == "in") != (part2 == "in"):
        raise GeometryError(f"({part1}, {part2}): 'in' only pairs with 'in' (object in space)")
    return part1, part2


def _axis_angle(k: np.ndarray, angle: float) -> np.ndarray:
    k = k / np.linalg.norm(k)
    K = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    return np.eye(3) + np.sin(angle) * K + (1 - np.cos(angle)) * (K @ K)


def minimal_rotation(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """The rotation of least angle taking unit axis vector ``a`` onto ``b``; for opposite
    vectors a half turn about z if z is perpendicular to them, else about x."""
    d = float(a @ b)
    if d > 0.5:
        return np.eye(3)
    if d < -0.5:
        k = np.array([0.0, 0.0, 1.0]) if abs(a[2]) < 0.5 else np.array([1.0, 0.0, 0.0])
        return np.rint(_axis_angle(k, np.pi))
    return np.rint(_axis_angle(np.cross(a, b), np.pi / 2))


def placement_rotation(part1: str, part2: str) -> np.ndarray:
    """2R1 for the placement (part1 of o1 on part2 of o2)."""
    check_placement(part1, part2)
    if part1 == "in":
        return np.eye(3)
    return minimal_rotation(normal(part1), -normal(part2))


def placement_pose(part1: str, part2: str, size1, size2) -> Pose:
    """2ξ1: the pose of o1 (size ``size1``) in the frame of its support o2 (``size2``)."""
    return _placement_pose(part1, part2, size_key(size1, "size1"), size_key(size2, "size2"))


@lru_cache(maxsize=4096)
def _placement_pose(part1: str, part2: str, size1: tuple[float, ...],
                    size2: tuple[float, ...]) -> Pose:
    s1, s2 = np.array(size1), np.array(size2)
    R = placement_rotation(part1, part2)
    if part1 == "in":
        return frozen(Pose(np.zeros(3), R))
    gap = (s2[axis(part2)] + s1[axis(part1)]) / 2.0
    return frozen(Pose(normal(part2) * gap, R))
