"""The simulator's world: solid boxes as arrays and as 2D footprints in a pymunk space.

2.5D: a box is its footprint (the convex hull of its corners seen from above, a pymunk
``Poly``) and its height interval. Two boxes collide when their footprints overlap deeper
than ``TOLERANCE`` and their height intervals overlap by more than ``TOLERANCE`` too, so
touching (a block standing on another, fingers on a face) is not a collision. For a box
standing upright, which every box at rest is and the hand in its 24 grasp orientations is
too, the prism "footprint × height interval" is the box itself and the test is exact; for a
box tilted mid-motion (the hand turning while it travels high) the prism contains the box,
so the test errs on the side of reporting.

Queries are made for a whole motion at once: the axis-aligned bounds of every moving part
at every sample against those of every solid, in numpy (the broad phase); only the pairs
whose bounds overlap on all three axes get the exact footprint test (separating axes on
the two convex footprints, ``penetration``). The footprints also live in a pymunk space,
which answers the support queries (is a centre of mass over a footprint?).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pymunk

from ..geometry import Box, Pose
from ..geometry.motion import TOLERANCE

_UNIT = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)],
                 dtype=float)


def box_corners(positions: np.ndarray, rotations: np.ndarray, sizes: np.ndarray
                ) -> np.ndarray:
    """Corners (..., 8, 3) of boxes with centres (..., 3), rotations (..., 3, 3) and
    sizes (..., 3), all in metres."""
    local = _UNIT * (np.asarray(sizes)[..., None, :] / 2.0)
    return positions[..., None, :] + local @ np.swapaxes(rotations, -1, -2)


def footprint(corners: np.ndarray) -> list[tuple[float, float]]:
    """The convex hull, counter-clockwise, of the corners (n, 3) seen from above: what
    pymunk's ``unsafe_set_vertices`` needs (it does not take the hull itself)."""
    pts = sorted({(round(float(x), 12), round(float(y), 12)) for x, y in corners[:, :2]})
    if len(pts) < 3:
        return pts

    def cross(o, a, b):
        return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])

    lower: list = []
    for p in pts:
        while len(lower) >= 2 and cross(lower[-2], lower[-1], p) <= 0:
            lower.pop()
        lower.append(p)
    upper: list = []
    for p in reversed(pts):
        while len(upper) >= 2 and cross(upper[-2], upper[-1], p) <= 0:
            upper.pop()
        upper.append(p)
    return lower[:-1] + upper[:-1]


def penetration(a: np.ndarray, b: np.ndarray) -> float:
    """How deep convex polygons ``a`` (n, 2) and ``b`` (m, 2) overlap: the smallest
    overlap of their projections on the edge normals of both (separating axes); <= 0 when
    they are apart. pymunk's own query reports depth 0 for two coincident polygons (an
    object released exactly where another stands), so depth is measured here."""
    best = np.inf
    for poly in (a, b):
        e = np.roll(poly, -1, axis=0) - poly
        n = np.stack([e[:, 1], -e[:, 0]], axis=1)
        n /= np.linalg.norm(n, axis=1, keepdims=True)
        pa, pb = a @ n.T, b @ n.T
        best = min(best, float(np.min(np.minimum(pa.max(axis=0) - pb.min(axis=0),
                                                 pb.max(axis=0) - pa.min(axis=0)))))
    return best


@dataclass(frozen=True)
class Hit:
    sample: int        # index of the sample in the queried motion
    part: int          # index of the moving part
    other: str         # the solid it enters
    depth: float       # metres in: the footprints' penetration or the heights' overlap


class World:
    """Solid boxes (objects, supports, tables, container walls) that can be queried for
    collisions and support; a held object is taken out (``active``) until released."""

    def __init__(self, solids: list[tuple[Box, str]], spaces: list[Box] = ()):
        """``solids``: each box with its kind ("object", "support", "table", "wall");
        ``spaces``: container regions, whose floors hold what stands inside them."""
        self.spaces = list(spaces)
        self._space_c = np.array([b.pose.position for b in spaces]).reshape(-1, 3)
        self._space_r = np.array([b.pose.rotation for b in spaces]).reshape(-1, 3, 3)
        self._space_h = np.array([b.size / 2.0 for b in spaces]).reshape(-1, 3)
        self._space_floor = self._space_c[:, 2] - self._space_h[:, 2]
        self.kind = [k for _, k in solids]
        solids = [b for b, _ in solids]
        self.names = [b.name for b in solids]
        self.index = {n: i for i, n in enumerate(self.names)}
        self.size = np.array([b.size for b in solids], dtype=float).reshape(-1, 3)
        self.poses: dict[str, Pose] = {b.name: b.pose for b in solids}
        n = len(solids)
        self.lo = np.zeros((n, 3))
        self.hi = np.zeros((n, 3))
        self.active = np.ones(n, dtype=bool)
        self.space = pymunk.Space()
        self.shapes: list[pymunk.Poly] = []
        self.polygons: list[np.ndarray] = []
        for i, b in enumerate(solids):
            c = self._corners(i, b.pose)
            self.polygons.append(np.array(footprint(c)))
            shape = pymunk.Poly(self.space.static_body, footprint(c))
            self.space.add(shape)
            self.shapes.append(shape)
            self.lo[i], self.hi[i] = c.min(axis=0), c.max(axis=0)

    def _corners(self, i: int, pose: Pose) -> np.ndarray:
        return box_corners(pose.position, pose.rotation, self.size[i])

    def move(self, name: str, pose: Pose) -> None:
        i = self.index[name]
        self.poses[name] = pose
        c = self._corners(i, pose)
        self.lo[i], self.hi[i] = c.min(axis=0), c.max(axis=0)
        self.polygons[i] = np.array(footprint(c))
        self.shapes[i].unsafe_set_vertices(footprint(c))
        self.space.reindex_shape(self.shapes[i])

    def set_active(self, name: str, active: bool) -> None:
        self.active[self.index[name]] = active

    def top(self, name: str) -> float:
        return float(self.hi[self.index[name], 2])

    # -- collisions ---------------------------------------------------------------------

    def _footprint_hits(self, corners: np.ndarray, candidates: np.ndarray
                        ) -> list[tuple[int, float]]:
        """(solid, depth) for the candidates whose footprint the footprint of ``corners``
        (8, 3) enters deeper than TOLERANCE, deepest first."""
        probe = np.array(footprint(corners))
        out = []
        for j in candidates.tolist():
            depth = penetration(probe, self.polygons[j])
            if depth > TOLERANCE:
                out.append((j, depth))
        return sorted(out, key=lambda x: -x[1])

    def first_hit(self, positions: np.ndarray, rotations: np.ndarray, sizes: np.ndarray
                  ) -> Hit | None:
        """The first sample at which a moving part enters a solid: parts have centres
        ``positions`` (samples, parts, 3), ``rotations`` (samples, parts, 3, 3) and
        ``sizes`` (parts, 3). Inactive solids (the held object) are left out."""
        if not len(self.names):
            return None
        ext = np.abs(rotations) @ (sizes[None, :, :, None] / 2.0)     # (K, P, 3, 1)
        lo, hi = positions - ext[..., 0], positions + ext[..., 0]     # (K, P, 3)
        near = np.ones(lo.shape[:2] + (len(self.names),), dtype=bool)
        for ax in range(3):   # per axis keeps the temporaries small
            near &= lo[:, :, None, ax] < self.hi[:, ax] - TOLERANCE
            near &= self.lo[:, ax] < hi[:, :, None, ax] - TOLERANCE
        near &= self.active
        for k, p in zip(*np.nonzero(near.any(axis=2)), strict=True):
            c = box_corners(positions[k, p], rotations[k, p], sizes[p])
            found = self._footprint_hits(c, np.flatnonzero(near[k, p]))
            if found:
                j, depth = found[0]
                # said as the shallower of the footprints' penetration and the heights'
                # overlap: a finger 15 mm into a table top is "15 mm", not the 30 cm it
                # would take to leave the table's footprint sideways
                rise = min(hi[k, p, 2], self.hi[j, 2]) - max(lo[k, p, 2], self.lo[j, 2])
                return Hit(int(k), int(p), self.names[j], float(min(depth, rise)))
        return None

    def overlaps(self, pose: Pose, size, skip: set[str] = frozenset()) -> list[str]:
        """Every solid that a box of ``size`` at ``pose`` enters (deepest first)."""
        c = box_corners(pose.position, pose.rotation, np.asarray(size, float))
        lo, hi = c.min(axis=0), c.max(axis=0)
        near = np.all((lo < self.hi - TOLERANCE) & (self.lo < hi - TOLERANCE), axis=1)
        near &= self.active
        for n in skip:
            if n in self.index:
                near[self.index[n]] = False
        if not near.any():
            return []
        return [self.names[j] for j, _ in self._footprint_hits(c, np.flatnonzero(near))]

    # -- support ------------------------------------------------------------------------

    def supports_under(self, name: str) -> list[str]:
        """What holds ``name`` up: active solids whose top is at its bottom with its
        centre of mass over their footprint, and spaces whose floor is at its bottom with
        the centre inside (a shelf board is not modelled as a box)."""
        i = self.index[name]
        bottom = self.lo[i, 2]
        com = self.poses[name].position
        out = []
        level = np.flatnonzero(self.active & (np.abs(self.hi[:, 2] - bottom) <= TOLERANCE))
        for j in level:
            if j != i and self.shapes[j].point_query(tuple(com[:2])).distance <= 1e-9:
                out.append(self.names[j])
        return out + [self.spaces[j].name for j in self.spaces_holding(com, bottom)]

    def spaces_holding(self, point: np.ndarray, bottom: float) -> np.ndarray:
        """Indices of the spaces whose footprint holds ``point`` and whose floor is at
        height ``bottom``."""
        if not len(self.spaces):
            return np.zeros(0, dtype=int)
        d = point - self._space_c
        d[:, 2] = 0.0
        local = np.abs(np.einsum("sji,sj->si", self._space_r, d))
        ok = np.all(local[:, :2] <= self._space_h[:, :2] + 1e-9, axis=1)
        ok &= np.abs(self._space_floor - bottom) <= TOLERANCE
        return np.flatnonzero(ok)

    def resting_on(self, name: str) -> list[str]:
        """Active objects whose bottom is at the top of ``name`` and whose bounds overlap
        its bounds from above: those that may lose their support when it moves."""
        i = self.index[name]
        out = []
        for j in np.flatnonzero(self.active & (np.abs(self.lo[:, 2] - self.hi[i, 2])
                                               <= TOLERANCE)):
            if j != i and self.kind[j] == "object" and np.all(
                    (self.lo[j, :2] < self.hi[i, :2]) & (self.lo[i, :2] < self.hi[j, :2])):
                out.append(self.names[j])
        return out
