"""Rigid poses: a position (metres) and a rotation matrix, composed as 4x4 transforms."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .errors import GeometryError
from .rotations import check_rotation, rotation_from_rpy, rpy_from_rotation


def check_vector(v, name: str) -> np.ndarray:
    v = np.asarray(v, dtype=float)
    if v.shape != (3,):
        raise GeometryError(f"{name} must have 3 components, got shape {v.shape}")
    if not np.all(np.isfinite(v)):
        raise GeometryError(f"{name} has NaN or infinite components: {v.tolist()}")
    return v


@dataclass(frozen=True)
class Pose:
    """``frame_a ξ frame_b``: where frame b is, seen from frame a. ``a @ b`` composes."""

    position: np.ndarray
    rotation: np.ndarray

    def __post_init__(self):
        object.__setattr__(self, "position", check_vector(self.position, "position"))
        object.__setattr__(self, "rotation", check_rotation(self.rotation))

    @staticmethod
    def identity() -> Pose:
        return Pose(np.zeros(3), np.eye(3))

    @staticmethod
    def from_rpy(position, roll: float = 0.0, pitch: float = 0.0, yaw: float = 0.0) -> Pose:
        return Pose(position, rotation_from_rpy(roll, pitch, yaw))

    def rpy(self) -> tuple[float, float, float]:
        return rpy_from_rotation(self.rotation)

    @staticmethod
    def _of_checked(position: np.ndarray, rotation: np.ndarray) -> Pose:
        """A pose made from parts of checked poses (a composition, an inverse): their
        product is a rotation and finite, so the check, the dearest part of making a pose
        in the arm's feasibility pass, is not made again. The same values either way."""
        p = object.__new__(Pose)
        object.__setattr__(p, "position", position)
        object.__setattr__(p, "rotation", rotation)
        return p

    def __matmul__(self, other: Pose) -> Pose:
        """Composition: (a ξ b) @ (b ξ c) = a ξ c."""
        return Pose._of_checked(self.position + self.rotation @ other.position,
                                self.rotation @ other.rotation)

    def inverse(self) -> Pose:
        Rt = self.rotation.T
        return Pose._of_checked(-Rt @ self.position, Rt)

    def apply(self, points) -> np.ndarray:
        """Points given in frame b, expressed in frame a (one point or an (n, 3) array)."""
        p = np.asarray(points, dtype=float)
        return p @ self.rotation.T + self.position

    def matrix(self) -> np.ndarray:
        m = np.eye(4)
        m[:3, :3] = self.rotation
        m[:3, 3] = self.position
        return m

    def isclose(self, other: Pose, atol: float = 1e-9) -> bool:
        """``np.allclose`` of positions and rotations (its rtol of 1e-5), without its
        overhead (a plan's trajectories called it thousands of times)."""
        return bool((np.abs(self.position - other.position)
                     <= atol + 1e-5 * np.abs(other.position)).all()
                    and (np.abs(self.rotation - other.rotation)
                         <= atol + 1e-5 * np.abs(other.rotation)).all())


def frozen(p: Pose) -> Pose:
    """``p`` with arrays that cannot be written: for a pose shared through a cache."""
    p.position.setflags(write=False)
    p.rotation.setflags(write=False)
    return p
