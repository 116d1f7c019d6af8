"""Motion types and constants that the arm, execution and the simulator share: the sampled
6D ``Trajectory``, the sampling ``RESOLUTION`` that makes one dense enough to check, and the
contact ``TOLERANCE``. They sit here, below all three, so that none imports another for them.

A trajectory is dense enough to check when no point of the hand or of the held object moves
more than ``RESOLUTION`` between two checked samples. Between two given samples the motion
is read as linear in position and spherical-linear in orientation. With steps of at most s,
a moving part at least a thick and an obstacle w thick overlap by more than the tolerance t
at some sample whenever a + w - 2t >= s and both exceed t: with s = 4 mm, the 8 mm fingers
(the thinnest part) and t = 1 mm, no solid thicker than 1 mm can be passed through between
samples.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.spatial.transform import Rotation

from .pose import Pose

RESOLUTION = 0.004   # metres: the largest step of any point of the moving parts
TOLERANCE = 1e-3     # metres of interpenetration that still count as touching


@dataclass(frozen=True)
class Trajectory:
    """A sampled 6D path of the hand frame: times in [0, 1], positions, rotations."""
    times: np.ndarray        # (n,) in [0, 1]
    positions: np.ndarray    # (n, 3) metres
    rotations: np.ndarray    # (n, 3, 3)

    def pose(self, i: int) -> Pose:
        return Pose(self.positions[i], self.rotations[i])

    def to_json(self) -> dict:
        quats = Rotation.from_matrix(self.rotations).as_quat()  # x, y, z, w
        return {"t": self.times.tolist(), "position": self.positions.tolist(),
                "quaternion_xyzw": quats.tolist()}


def densify(traj: Trajectory, reach: float, resolution: float = RESOLUTION) -> Trajectory:
    """``traj`` with samples inserted so that no point within ``reach`` metres of the hand
    frame's origin moves more than ``resolution`` metres from one sample to the next."""
    if resolution <= 0:
        raise ValueError(f"resolution must be positive, got {resolution}")
    P, R, T = traj.positions, traj.rotations, traj.times
    if len(T) < 2:
        return traj
    rel = Rotation.from_matrix(np.einsum("kji,kjl->kil", R[:-1], R[1:]))  # R_k^T R_k+1
    rotvec = rel.as_rotvec()
    step = np.linalg.norm(np.diff(P, axis=0), axis=1) + np.linalg.norm(rotvec, axis=1) * reach
    n = np.maximum(1, np.ceil(step / resolution - 1e-9).astype(int))   # sub-steps per step
    seg = np.repeat(np.arange(len(n)), n)
    first = np.repeat(np.cumsum(n) - n, n)                 # index of each step's first sample
    frac = (np.arange(len(seg)) - first) / n[seg]
    pos = P[seg] + frac[:, None] * (P[seg + 1] - P[seg])
    rot = R[seg] @ Rotation.from_rotvec(frac[:, None] * rotvec[seg]).as_matrix()
    t = T[seg] + frac * (T[seg + 1] - T[seg])
    return Trajectory(np.append(t, T[-1]), np.vstack([pos, P[-1:]]),
                      np.concatenate([rot, R[-1:]]))
