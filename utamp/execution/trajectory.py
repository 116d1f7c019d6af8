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

from ..geometry import Pose
from ..geometry.motion import Trajectory
from ..geometry.rotations import quaternions_wxyz


def spline_trajectory(waypoints: list[Pose], samples: int = 50) -> Trajectory:
    """Through every waypoint in order (chord-length times in [0, 1]), at rest at both ends.
    Consecutive equal waypoints are merged.

    The position between two waypoints is the cubic Hermite curve with zero end
    velocities (``p0 + (3s^2 - 2s^3)(p1 - p0)``), the orientation the shortest-arc slerp
    of their quaternions: what scipy's ``CubicHermiteSpline`` and ``Slerp`` give
    (tests/test_trajectory.py compares them), written out since their set-up cost 2.8 ms
    a motion, a second on a 400-step plan."""
    return spline_trajectories([waypoints], samples)[0]


def spline_trajectories(motions: list[list[Pose]], samples: int = 50) -> list[Trajectory]:
    """:func:`spline_trajectory` of each motion's waypoints, computed for all motions at
    once (a plan's motions one by one spent 0.45 ms each in numpy's per-call overhead,
    a second on Towers of Hanoi's 2,254 steps)."""
    if samples < 3:
        raise ValueError(f"samples must be at least 3, got {samples}")
    if not motions:
        return []
    P, R, first, key_t = _keyframe_arrays(motions)
    m = len(motions)
    t = np.linspace(0.0, 1.0, samples)
    # each motion's key times shifted by 2 per motion: one sorted array for all of them
    shift = 2.0 * np.repeat(np.arange(m), np.diff(first))
    tq = (t[None, :] + 2.0 * np.arange(m)[:, None]).ravel()
    i = np.searchsorted(key_t + shift, tq, side="right") - 1
    lo = np.repeat(first[:-1], samples)
    hi = np.repeat(first[1:] - 2, samples)
    i = np.clip(i, lo, hi)
    tt = np.tile(t, m)
    s = (tt - key_t[i]) / (key_t[i + 1] - key_t[i])
    # piecewise cubic Hermite with zero velocity at every waypoint: each segment is a
    # straight, eased motion, so the path never overshoots a waypoint into an obstacle
    ease = (3.0 - 2.0 * s) * s * s
    pos = P[i] + ease[:, None] * (P[i + 1] - P[i])
    q = quaternions_wxyz(R)
    rot = _matrices(_slerp(q[i], q[i + 1], s))
    return [Trajectory(t, pos[k * samples:(k + 1) * samples],
                       rot[k * samples:(k + 1) * samples]) for k in range(m)]


def keyframes(waypoints: list[Pose]) -> tuple[list[Pose], np.ndarray]:
    """The waypoints with consecutive equal ones merged (at least two), and their times in
    [0, 1] by chord length (a pure rotation still takes time)."""
    pts: list[Pose] = []
    for w in waypoints:
        if not pts or not w.isclose(pts[-1], atol=1e-9):
            pts.append(w)
    if len(pts) == 1:
        pts.append(pts[0])
    P = np.stack([w.position for w in pts])
    seg = np.maximum(np.linalg.norm(np.diff(P, axis=0), axis=1), 1e-6)
    return pts, np.concatenate([[0.0], np.cumsum(seg)]) / seg.sum()


def _keyframe_arrays(motions: list[list[Pose]]
                     ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """:func:`keyframes` of every motion as flat arrays: positions (n, 3), rotations
    (n, 3, 3), each motion's first row (and the end), and the key times."""
    for k, w in enumerate(motions):
        if not w:
            raise ValueError(f"motion {k} has no waypoints")
    Pw = np.array([w.position for ws in motions for w in ws], dtype=float)
    Rw = np.array([w.rotation for ws in motions for w in ws], dtype=float)
    mid = np.repeat(np.arange(len(motions)), [len(ws) for ws in motions])
    # Pose.isclose with atol 1e-9 (np.allclose's rtol of 1e-5) against the row before
    same = np.zeros(len(Pw), dtype=bool)
    same[1:] = ((mid[1:] == mid[:-1])
                & (np.abs(Pw[1:] - Pw[:-1]) <= 1e-9 + 1e-5 * np.abs(Pw[:-1])).all(axis=1)
                & (np.abs(Rw[1:] - Rw[:-1]) <= 1e-9 + 1e-5 * np.abs(Rw[:-1])).all(axis=(1, 2)))
    keep = np.flatnonzero(~same)
    counts = np.bincount(mid[keep], minlength=len(motions))
    keep = np.repeat(keep, np.where(counts == 1, 2, 1)[mid[keep]])   # one merged: twice
    counts = np.maximum(counts, 2)
    first = np.concatenate([[0], np.cumsum(counts)])
    P, R = Pw[keep], Rw[keep]
    # chord lengths summed along each motion (a row each, so as exact as one at a time)
    seg = np.maximum(np.linalg.norm(np.diff(P, axis=0), axis=1), 1e-6)
    rows = np.repeat(np.arange(len(motions)), counts - 1)
    inner = np.ones(len(seg), dtype=bool)
    inner[first[1:-1] - 1] = False          # the step from one motion into the next
    cols = np.flatnonzero(inner) - first[:-1][rows]
    pad = np.zeros((len(motions), int(counts.max()) - 1))
    pad[rows, cols] = seg[inner]
    cum = np.cumsum(pad, axis=1)
    key = np.concatenate([np.zeros((len(motions), 1)), cum], axis=1) / cum[:, -1:]
    col = np.arange(len(P)) - np.repeat(first[:-1], counts)
    return P, R, first, key[np.repeat(np.arange(len(motions)), counts), col]


def _slerp(q0: np.ndarray, q1: np.ndarray, s: np.ndarray) -> np.ndarray:
    """Row-wise spherical linear interpolation along the shorter arc."""
    dot = np.einsum("ij,ij->i", q0, q1)
    q1 = np.where(dot[:, None] < 0.0, -q1, q1)
    dot = np.abs(dot)
    theta = np.arccos(np.clip(dot, -1.0, 1.0))
    sin = np.sin(theta)
    small = sin < 1e-9
    safe = np.where(small, 1.0, sin)
    a = np.where(small, 1.0 - s, np.sin((1.0 - s) * theta) / safe)
    b = np.where(small, s, np.sin(s * theta) / safe)
    q = a[:, None] * q0 + b[:, None] * q1
    return q / np.linalg.norm(q, axis=1, keepdims=True)


def _matrices(q: np.ndarray) -> np.ndarray:
    """Rotation matrices of unit quaternions (w, x, y, z), one a row."""
    w, x, y, z = q.T
    return np.stack([
        np.stack([1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)], -1),
        np.stack([2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)], -1),
        np.stack([2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)], -1),
    ], axis=1)
