"""Dynamic tabletop parts: object-sized support boxes generated on a table.

A table is a large support; the U-TAMP actions need supports the size of what they hold
(perception relates an object to the box whose adjacent space holds its centroid). So the
table top is divided into parts: one beneath every object standing on the table (the object's size
and orientation, mirrored below the surface), then as many as fit in the free room, on a
grid, neither overlapping an object's footprint nor another part, and inside the table;
those have the size ``part_size`` (by default the largest object's). Every part's top face
lies in the table's surface. Names are stable: ``{prefix}1..`` for the parts under
objects, in object-name order, then the free ones in grid order from the table's -x, -y
corner.

The paper's Task 2 relies on this: ``table1..3`` at the glasses' initial places.
"""

from __future__ import annotations

import itertools

import numpy as np

from .errors import GeometryError
from .parts import check_size
from .perception import Box
from .pose import Pose

_CORNERS = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)])


def _corners(box: Box) -> np.ndarray:
    """The box's eight corners in the world frame."""
    return box.pose.apply(_CORNERS * box.size / 2.0)


def _footprint(box: Box) -> np.ndarray:
    """Axis-aligned 2D bounds (xmin, ymin, xmax, ymax) of the box's footprint."""
    pts = _corners(box)
    return np.array([pts[:, 0].min(), pts[:, 1].min(), pts[:, 0].max(), pts[:, 1].max()])


def footprint_polygon(box: Box) -> np.ndarray:
    """The box's footprint on the table plane: the convex hull of its corners' (x, y),
    counter-clockwise (a rectangle for the poses perception accepts)."""
    pts = sorted(map(tuple, np.round(_corners(box)[:, :2], 12)))
    hull: list[tuple[float, float]] = []
    for seq in (pts, pts[::-1]):                       # monotone chain: lower, then upper
        start = len(hull)
        for p in seq:
            while len(hull) >= start + 2 and _cross(hull[-2], hull[-1], p) <= 0:
                hull.pop()
            hull.append(p)
        hull.pop()
    return np.array(hull)


def _cross(o, a, b) -> float:
    return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])


def overlap_area(p: np.ndarray, q: np.ndarray) -> float:
    """Area shared by two convex counter-clockwise polygons (clip ``p`` by each edge of
    ``q``, then the shoelace formula)."""
    out = [tuple(v) for v in p]
    for i in range(len(q)):
        a, b = q[i], q[(i + 1) % len(q)]
        src, out = out, []
        for j in range(len(src)):
            cur, prev = src[j], src[j - 1]
            cin, pin = _cross(a, b, cur) >= 0, _cross(a, b, prev) >= 0
            if cin != pin:
                out.append(_intersect(prev, cur, a, b))
            if cin:
                out.append(cur)
        if not out:
            return 0.0
    xs, ys = np.array(out).T
    return float(abs(np.dot(xs, np.roll(ys, -1)) - np.dot(ys, np.roll(xs, -1))) / 2.0)


def _intersect(p1, p2, a, b) -> tuple[float, float]:
    d1 = _cross(a, b, p1)
    d2 = _cross(a, b, p2)
    t = d1 / (d1 - d2)
    return (p1[0] + t * (p2[0] - p1[0]), p1[1] + t * (p2[1] - p1[1]))


def tabletop_parts(table: Box, objects: list[Box], part_size=None, prefix: str = "table",
                   margin: float = 0.0, free_room: bool = True, tol: float = 1e-6,
                   fixed: tuple[Box, ...] | list[Box] = (), keep_free: int | None = None,
                   near: np.ndarray | None = None, avoid: tuple[Box, ...] | list[Box] = ()
                   ) -> list[Box]:
    """Support boxes for ``table`` (axis-aligned; yaw of the table not supported).

    ``avoid``: boxes the free-room parts keep clear of, as of objects (the container
    spaces standing on the table: a box put down under a space would be perceived in it).
    ``keep_free``: of the free-room parts, only this many, those whose centres lie nearest
    ``near`` (x, y; default the table's centre), named as in the full set (a first round
    of places: utamp.execution.solve).

    ``fixed`` parts are kept as they are, with their names (a goal that names ``table3``
    must still mean the same place after the scene changed): an object standing with its
    centroid over a fixed part gets no part of its own, new parts avoid the fixed ones and
    take the lowest free numbers."""
    if not np.allclose(table.pose.rotation, np.eye(3), atol=1e-9):
        raise GeometryError(f"{table.name}: tabletop parts need an axis-aligned table")
    top = table.pose.position[2] + table.size[2] / 2.0
    tx0, ty0 = table.pose.position[:2] - table.size[:2] / 2.0
    tx1, ty1 = table.pose.position[:2] + table.size[:2] / 2.0
    standing = []
    for o in objects:
        lo = _corners(o)[:, 2].min()
        fp = _footprint(o)
        inside = fp[0] >= tx0 - tol and fp[1] >= ty0 - tol and fp[2] <= tx1 + tol and \
            fp[3] <= ty1 + tol
        if abs(lo - top) <= 1e-4 and inside:
            standing.append(o)
    if part_size is None:
        if not objects:
            raise GeometryError("part_size is needed when there are no objects")
        part_size = np.max([o.size for o in objects], axis=0)
    ps = check_size(part_size, "part_size")
    parts: list[Box] = list(fixed)
    used = {p.name for p in parts}
    names = (f"{prefix}{k}" for k in itertools.count(1) if f"{prefix}{k}" not in used)

    taken = [_footprint(o) for o in objects]
    for o in sorted(standing, key=lambda b: b.name):
        if any(f.contains(np.array([*o.pose.position[:2], f.pose.position[2]]))
               for f in fixed):
            continue
        # the object's own footprint, height and yaw: it rests on the part face to face, and
        # each centroid lies at the centre of the other's adjacent space
        up_axis = int(np.argmax(np.abs(o.pose.rotation.T @ np.array([0.0, 0.0, 1.0]))))
        height = o.size[up_axis]
        center = np.array([o.pose.position[0], o.pose.position[1], top - height / 2.0])
        parts.append(Box(next(names), o.size.copy(),
                         Pose(center, o.pose.rotation), "support"))
    if free_room:
        n_fixed = len(parts)
        taken += [_footprint(p) for p in parts]
        taken += [_footprint(b) for b in avoid
                  if _corners(b)[:, 2].min() < top + float(np.max(ps)) - tol]
        nx = int(np.floor((tx1 - tx0 + margin) / (ps[0] + margin) + 1e-9))
        ny = int(np.floor((ty1 - ty0 + margin) / (ps[1] + margin) + 1e-9))
        # what is taken, as rows (xmin, ymin, xmax, ymax), the accepted cells appended: each
        # cell tested against all of them at once (overlapping closer than ``margin``; a
        # table of 100 boxes has ~1,700 cells and ~1,000 footprints: 1.2 s one by one)
        rows = np.empty((len(taken) + nx * ny, 4))
        rows[:len(taken)] = np.array(taken).reshape(-1, 4)
        k = len(taken)
        m = margin - 1e-9
        for i in range(nx):
            for j in range(ny):
                cx = tx0 + ps[0] / 2.0 + i * (ps[0] + margin)
                cy = ty0 + ps[1] / 2.0 + j * (ps[1] + margin)
                fp = np.array([cx - ps[0] / 2, cy - ps[1] / 2, cx + ps[0] / 2, cy + ps[1] / 2])
                t = rows[:k]
                if np.any((fp[0] < t[:, 2] + m) & (t[:, 0] < fp[2] + m) &
                          (fp[1] < t[:, 3] + m) & (t[:, 1] < fp[3] + m)):
                    continue
                b = Box(next(names), ps.copy(),
                        Pose(np.array([cx, cy, top - ps[2] / 2.0]), np.eye(3)), "support")
                parts.append(b)
                rows[k] = fp
                k += 1
        n_free = len(parts) - n_fixed
        if keep_free is not None and n_free > keep_free:
            at = table.pose.position[:2] if near is None else np.asarray(near)[:2]
            free = parts[n_fixed:]
            d = [float(np.hypot(*(b.pose.position[:2] - at))) for b in free]
            kept = set(sorted(range(len(free)), key=lambda k: (d[k], k))[:max(0, keep_free)])
            parts = parts[:n_fixed] + [b for k, b in enumerate(free) if k in kept]
    return parts
