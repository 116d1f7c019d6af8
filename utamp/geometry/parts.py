"""The functional parts of a bounding box (paper, Tables "oph" and "ops").

Object frame: ``front`` +x, ``back`` -x, ``left`` +y, ``right`` -y, ``on`` +z, ``under`` -z;
``in`` is the inside. Sizes are the box's full extents (Δx, Δy, Δz) in metres.
"""

from __future__ import annotations

import numpy as np

from ..domains.vocabulary import PARTS, SIDES
from .errors import GeometryError

__all__ = ["PARTS", "SIDES", "adjacent_space_center", "axis", "centroid", "check_part",
           "check_size", "normal", "opposite", "part_from_normal"]
_NORMAL = {"front": (1, 0, 0), "back": (-1, 0, 0), "left": (0, 1, 0), "right": (0, -1, 0),
           "on": (0, 0, 1), "under": (0, 0, -1), "in": (0, 0, 0)}
_OPPOSITE = {"on": "under", "under": "on", "left": "right", "right": "left",
             "front": "back", "back": "front"}


def check_part(part: str, allow_in: bool = True) -> str:
    ok = PARTS if allow_in else SIDES
    if part not in ok:
        raise GeometryError(f"unknown part {part!r}; expected one of {', '.join(ok)}")
    return part


def check_size(size, name: str = "size") -> np.ndarray:
    s = np.asarray(size, dtype=float)
    if s.shape != (3,):
        raise GeometryError(f"{name} must have 3 components (Δx, Δy, Δz), got {s.shape}")
    if not np.all(np.isfinite(s)):
        raise GeometryError(f"{name} has NaN or infinite components: {s.tolist()}")
    if np.any(s <= 0):
        raise GeometryError(f"{name} must be positive in every axis, got {s.tolist()}")
    return s


def size_key(size, name: str = "size") -> tuple[float, float, float]:
    """:func:`check_size` as a tuple (a cache key), without numpy's reductions for the
    usual case, a float array of three positive finite sizes (the arm's pass asks it some
    5,000 times on a 10-object table)."""
    if type(size) is np.ndarray and size.dtype == np.float64 and size.shape == (3,):
        t = size.tolist()
        if 0.0 < t[0] < _INF and 0.0 < t[1] < _INF and 0.0 < t[2] < _INF:
            return (t[0], t[1], t[2])
    t = check_size(size, name).tolist()
    return (t[0], t[1], t[2])


_INF = float("inf")


def normal(part: str) -> np.ndarray:
    """Outward unit normal of a side in the object frame (zero for ``in``)."""
    return np.array(_NORMAL[check_part(part)], dtype=float)


def axis(part: str) -> int:
    """The frame axis a side is orthogonal to (0 x, 1 y, 2 z)."""
    return int(np.flatnonzero(normal(check_part(part, allow_in=False)))[0])


def opposite(part: str) -> str:
    return _OPPOSITE[check_part(part, allow_in=False)]


_NORMAL_ARRAY = {p: np.array(_NORMAL[p], dtype=float) for p in SIDES}
# the sides' normals in SIDES order (6, 3): times a size already checked (a Box's), every
# side's adjacent_space_center at once; halved, every centroid (the same values)
SIDE_NORMALS = np.array([_NORMAL[p] for p in SIDES], dtype=float)
_SIDE_OF_AXIS = np.array([[next(p for p in SIDES if _NORMAL[p][k] == sign) for sign in (-1, 1)]
                          for k in range(3)], dtype=object)


def part_from_normal(n, tol: float = 1e-6) -> str:
    """The side whose normal is ``n`` (a unit axis vector), or GeometryError."""
    n = np.asarray(n, dtype=float)
    if n.shape == (3,):
        k = int(np.argmax(np.abs(n)))          # the one side it can be (np.allclose is
        p = _SIDE_OF_AXIS[k, int(n[k] > 0)]    # 100 us a call: base2base makes 222)
        if np.all(np.abs(n - _NORMAL_ARRAY[p]) <= tol):
            return p
    raise GeometryError(f"{np.round(n, 6).tolist()} is not the normal of a box side")


def centroid(part: str, size) -> np.ndarray:
    """Centre of a side's face (Table oph): n * Δ / 2; the box centre for ``in``."""
    return normal(part) * check_size(size) / 2.0


def adjacent_space_center(part: str, size) -> np.ndarray:
    """Centre of the space ``s-o-part`` next to a side (Table ops): n * Δ; same size as the
    box and same orientation; for ``in`` the box itself."""
    return normal(part) * check_size(size)
