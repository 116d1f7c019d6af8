"""Roll-pitch-yaw with the paper's "XYZ" sequence: R = Rx(roll) · Ry(pitch) · Rz(yaw).

This composition (intrinsic X, then Y, then Z; scipy's ``from_euler("XYZ", ...)``) is the
only one under which the paper's grasp table rows A and B hold. The paper's printed
extraction formulas belong to the other order (Rz·Ry·Rx); :func:`rpy_from_rotation` inverts
*this* composition. Angles in radians.
"""

from __future__ import annotations

import numpy as np

from .errors import GeometryError

GIMBAL_EPS = 1e-9


def _rx(a: float) -> np.ndarray:
    c, s = np.cos(a), np.sin(a)
    return np.array([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]])


def _ry(a: float) -> np.ndarray:
    c, s = np.cos(a), np.sin(a)
    return np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])


def _rz(a: float) -> np.ndarray:
    c, s = np.cos(a), np.sin(a)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def _finite(name: str, value) -> float:
    v = float(value)
    if not np.isfinite(v):
        raise GeometryError(f"{name} must be a finite number, got {value!r}")
    return v


def rotation_from_rpy(roll: float, pitch: float, yaw: float) -> np.ndarray:
    """The 3x3 rotation matrix Rx(roll) @ Ry(pitch) @ Rz(yaw)."""
    r, p, y = (_finite(n, v) for n, v in (("roll", roll), ("pitch", pitch), ("yaw", yaw)))
    return _rx(r) @ _ry(p) @ _rz(y)


def check_rotation(R, name: str = "rotation", tol: float = 1e-6) -> np.ndarray:
    """``R`` as a float 3x3 array, or GeometryError if it is not a proper rotation."""
    R = np.asarray(R, dtype=float)
    if R.shape != (3, 3):
        raise GeometryError(f"{name} must be a 3x3 matrix, got shape {R.shape}")
    if not np.all(np.isfinite(R)):
        raise GeometryError(f"{name} has NaN or infinite entries")
    err = np.abs(R.T @ R - np.eye(3)).max()
    if err > tol:
        raise GeometryError(f"{name} is not orthonormal (|RᵀR - I| = {err:.2g})")
    det = np.linalg.det(R)
    if abs(det - 1.0) > tol:
        raise GeometryError(f"{name} is not a rotation (det = {det:.6g}; a reflection?)")
    return R


def rpy_from_rotation(R) -> tuple[float, float, float]:
    """(roll, pitch, yaw) with rotation_from_rpy(*result) == R; pitch in [-π/2, π/2].

    Near gimbal lock (|pitch| = π/2, where roll and yaw turn about the same axis) only
    roll ± yaw is determined: yaw is set to 0 and roll carries the whole angle, so the
    returned angles still reproduce R.
    """
    R = check_rotation(R)
    s = float(np.clip(R[0, 2], -1.0, 1.0))
    pitch = float(np.arcsin(s))
    if 1.0 - abs(s) > GIMBAL_EPS:
        roll = float(np.arctan2(-R[1, 2], R[2, 2]))
        yaw = float(np.arctan2(-R[0, 1], R[0, 0]))
    else:
        yaw = 0.0
        angle = float(np.arctan2(R[1, 0], R[1, 1]))  # roll + yaw (pitch +π/2) or yaw - roll
        roll = angle if s > 0 else -angle
    return roll, pitch, yaw


def quaternion_wxyz(R: np.ndarray) -> np.ndarray:
    """The unit quaternion (w, x, y, z) of a rotation matrix (Shepperd's method: from the
    largest of the trace and the diagonal, so never dividing by a small number; a tenth of
    scipy's ``Rotation.from_matrix`` time on one matrix, which pybullet asks for each body it
    places)."""
    tr = R[0, 0] + R[1, 1] + R[2, 2]
    k = int(np.argmax([tr, R[0, 0], R[1, 1], R[2, 2]]))
    if k == 0:
        r = np.sqrt(1.0 + tr) * 2.0
        q = [0.25 * r, (R[2, 1] - R[1, 2]) / r, (R[0, 2] - R[2, 0]) / r,
             (R[1, 0] - R[0, 1]) / r]
    elif k == 1:
        r = np.sqrt(1.0 + R[0, 0] - R[1, 1] - R[2, 2]) * 2.0
        q = [(R[2, 1] - R[1, 2]) / r, 0.25 * r, (R[0, 1] + R[1, 0]) / r,
             (R[0, 2] + R[2, 0]) / r]
    elif k == 2:
        r = np.sqrt(1.0 + R[1, 1] - R[0, 0] - R[2, 2]) * 2.0
        q = [(R[0, 2] - R[2, 0]) / r, (R[0, 1] + R[1, 0]) / r, 0.25 * r,
             (R[1, 2] + R[2, 1]) / r]
    else:
        r = np.sqrt(1.0 + R[2, 2] - R[0, 0] - R[1, 1]) * 2.0
        q = [(R[1, 0] - R[0, 1]) / r, (R[0, 2] + R[2, 0]) / r, (R[1, 2] + R[2, 1]) / r,
             0.25 * r]
    q = np.asarray(q)
    return q / np.linalg.norm(q)


def quaternions_wxyz(R: np.ndarray) -> np.ndarray:
    """:func:`quaternion_wxyz` of each of ``R``'s (n, 3, 3)
    matrices, row-wise: Shepperd's method with the same branch (the largest of the trace
    and the diagonal, the first on a tie) and the same arithmetic."""
    r00, r01, r02 = R[:, 0, 0], R[:, 0, 1], R[:, 0, 2]
    r10, r11, r12 = R[:, 1, 0], R[:, 1, 1], R[:, 1, 2]
    r20, r21, r22 = R[:, 2, 0], R[:, 2, 1], R[:, 2, 2]
    tr = r00 + r11 + r22
    k = np.argmax(np.stack([tr, r00, r11, r22], axis=1), axis=1)
    q = np.empty((len(R), 4))
    for b in range(4):
        m = k == b
        if not m.any():
            continue
        a00, a01, a02, a10, a11, a12, a20, a21, a22 = (
            x[m] for x in (r00, r01, r02, r10, r11, r12, r20, r21, r22))
        if b == 0:
            r = np.sqrt(1.0 + tr[m]) * 2.0
            q[m] = np.stack([0.25 * r, (a21 - a12) / r, (a02 - a20) / r, (a10 - a01) / r], 1)
        elif b == 1:
            r = np.sqrt(1.0 + a00 - a11 - a22) * 2.0
            q[m] = np.stack([(a21 - a12) / r, 0.25 * r, (a01 + a10) / r, (a02 + a20) / r], 1)
        elif b == 2:
            r = np.sqrt(1.0 + a11 - a00 - a22) * 2.0
            q[m] = np.stack([(a02 - a20) / r, (a01 + a10) / r, 0.25 * r, (a12 + a21) / r], 1)
        else:
            r = np.sqrt(1.0 + a22 - a00 - a11) * 2.0
            q[m] = np.stack([(a10 - a01) / r, (a02 + a20) / r, (a12 + a21) / r, 0.25 * r], 1)
    return q / np.linalg.norm(q, axis=1, keepdims=True)
