"""Do two oriented boxes intersect? The separating-axis test on the 15 candidate axes."""

from __future__ import annotations

import numpy as np

from .pose import Pose


def boxes_overlap(pose_a: Pose, size_a, pose_b: Pose, size_b, margin: float = 0.0) -> bool:
    """True when the interiors intersect by more than ``margin`` metres along every axis
    (boxes that only touch, or interpenetrate less than ``margin``, do not overlap)."""
    Ra, Rb = pose_a.rotation, pose_b.rotation
    ha, hb = np.asarray(size_a, float) / 2.0, np.asarray(size_b, float) / 2.0
    d = pose_b.position - pose_a.position
    axes = [Ra[:, i] for i in range(3)] + [Rb[:, i] for i in range(3)]
    axes += [np.cross(Ra[:, i], Rb[:, j]) for i in range(3) for j in range(3)]
    for ax in axes:
        n = float(np.linalg.norm(ax))
        if n < 1e-9:
            continue
        ax = ax / n
        ra = float(ha @ np.abs(Ra.T @ ax))
        rb = float(hb @ np.abs(Rb.T @ ax))
        if abs(float(d @ ax)) >= ra + rb - margin:
            return False
    return True
