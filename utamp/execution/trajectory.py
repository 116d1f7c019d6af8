"""6D trajectories for moveF/moveH: a cubic spline through waypoints for the position,
spherical-linear interpolation (Slerp) of the orientation.

The paper (III-F) passes through (ξ_ini, ξ_pg, ξ_end). Between two manipulations that curve
cuts through whatever stands between the last contact and the next pre-pose (replaying the
paper's three keypoints on green-blocks, the hand's origin alone entered other blocks at 36
samples). So motions here first retreat to the last pre-pose, rise to a safe height, travel
there, descend onto the next pre-pose and approach: ``tamp.motion_waypoints``. Keyframe
times follow the chord length between waypoints. The position is a piecewise cubic
(Hermite) with zero velocity at each waypoint: a global C2 spline through these corners
overshot them, back into the object just released."""

from __future__ import annotations

import numpy as np
from scipy.interpolate import CubicHermiteSpline
from scipy.spatial.transform import Rotation, Slerp

from ..geometry import Pose
from ..geometry.motion import Trajectory


def spline_trajectory(waypoints: list[Pose], samples: int = 50) -> Trajectory:
    """Through every waypoint in order (chord-length times in [0, 1]), at rest at both ends.
    Consecutive equal waypoints are merged."""
    if samples < 3:
        raise ValueError(f"samples must be at least 3, got {samples}")
    pts: list[Pose] = []
    for w in waypoints:
        if not pts or not w.isclose(pts[-1], atol=1e-9):
            pts.append(w)
    if len(pts) == 1:
        pts.append(pts[0])
    P = np.stack([w.position for w in pts])
    seg = np.linalg.norm(np.diff(P, axis=0), axis=1)
    seg = np.maximum(seg, 1e-6)  # pure rotations still take time
    key_t = np.concatenate([[0.0], np.cumsum(seg)]) / seg.sum()
    t = np.linspace(0.0, 1.0, samples)
    # piecewise cubic Hermite with zero velocity at every waypoint: each segment is a
    # straight, eased motion, so the path never overshoots a waypoint into an obstacle
    pos = CubicHermiteSpline(key_t, P, np.zeros_like(P))(t)
    rots = Slerp(key_t, Rotation.from_matrix(np.stack([w.rotation for w in pts])))
    return Trajectory(t, pos, rots(t).as_matrix())
