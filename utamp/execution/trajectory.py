"""6D trajectories for moveF/moveH: a cubic spline through (start, pre-pose, end) for the
position, spherical-linear interpolation (Slerp) of the orientation (paper, III-F, with the
keypoints read as (ξ_ini, ξ_pg, ξ_end))."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.interpolate import CubicSpline
from scipy.spatial.transform import Rotation, Slerp

from ..geometry import Pose


@dataclass(frozen=True)
class Trajectory:
    times: np.ndarray        # (n,) in [0, 1]
    positions: np.ndarray    # (n, 3) metres
    rotations: np.ndarray    # (n, 3, 3)

    def pose(self, i: int) -> Pose:
        return Pose(self.positions[i], self.rotations[i])

    def to_json(self) -> dict:
        quats = Rotation.from_matrix(self.rotations).as_quat()  # x, y, z, w
        return {"t": self.times.tolist(), "position": self.positions.tolist(),
                "quaternion_xyzw": quats.tolist()}


def spline_trajectory(start: Pose, pre: Pose, end: Pose, samples: int = 50,
                      t_pre: float = 0.6) -> Trajectory:
    """Through start (t = 0), pre (t = t_pre) and end (t = 1), at rest at both ends."""
    if samples < 3:
        raise ValueError(f"samples must be at least 3, got {samples}")
    key_t = np.array([0.0, t_pre, 1.0])
    pos = CubicSpline(key_t, np.stack([start.position, pre.position, end.position]),
                      bc_type="clamped")
    rots = Slerp(key_t, Rotation.from_matrix(np.stack([start.rotation, pre.rotation,
                                                       end.rotation])))
    t = np.linspace(0.0, 1.0, samples)
    return Trajectory(t, pos(t), rots(t).as_matrix())
