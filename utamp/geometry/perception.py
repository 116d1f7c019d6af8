"""Perception: boxes at sensed poses -> the object-centric facts of section III-E.

- ``(oc p o1 o2)`` iff the centroid of o2 lies in the space ``s-o1-p`` next to side p of o1
  (a box of o1's size, o1's orientation, centred n(p)·Δ1 away); ``(oc p o1 air)`` iff no
  centroid does. Several centroids in one space: the nearest to the side's face counts.
- Objects whose centroid lies in a container space are *absorbed* by it: ``(oc in s o)`` and
  no side facts of their own (that is how Place-space leaves them); ``(oc in s air)`` for an
  empty space. Spaces relate only to spaces through their sides (their adjacency).
- ``(base o p)``: the side whose centroid is nearest the robot base's centre.
- ``(force o p)``: the side whose world normal points up (parallel to the reference support
  normal, same direction). Spaces get ``(force s in)``.
- A scene's ``leaning`` objects (pushed partly over a support, ``Scene.leaning``) are
  related by footprint instead: ``(oc under o s)``, ``(oc on s o)`` and ``(askew o)``.
- ``(resting-on o s)``: object o rests on s's upward face (its ``force`` side), whichever of
  o's sides touches it: what a goal ``o on s`` asks, read from the poses, not the labels.

Objects may be rotated about z by any angle and tilted by multiples of π/2. A box tilted any
other way has no side facing up: that is an explicit GeometryError naming the box, never a
silently wrong fact (``tilt_tolerance_deg`` sets how far from upright counts as upright).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ..domains.vocabulary import (
    AIR,
    IN,
    ON,
    RESERVED,
    UNDER,
    Fact,
    askew,
    base,
    can_support,
    force,
    oc,
    relations,
    resting_facts,
    rests_on,
)
from .errors import GeometryError
from .parts import SIDE_NORMALS, SIDES, check_size, normal
from .pose import Pose, check_vector

KINDS = ("object", "support", "space")


@dataclass(frozen=True)
class Box:
    """A named bounding box at a pose. ``kind``: "object" (movable), "support" (a table part,
    a plate, an appliance: holds objects, never moves) or "space" (a container region)."""

    name: str
    size: np.ndarray
    pose: Pose
    kind: str = "object"

    def __post_init__(self):
        if not self.name or not isinstance(self.name, str):
            raise GeometryError(f"a box needs a non-empty name, got {self.name!r}")
        object.__setattr__(self, "size", check_size(self.size, f"size of {self.name}"))
        if self.kind not in KINDS:
            raise GeometryError(f"{self.name}: kind must be one of {', '.join(KINDS)}, "
                                f"got {self.kind!r}")

    def contains(self, point, eps: float = 1e-9) -> bool:
        """Is ``point`` inside this box (``eps`` < 0: strictly inside)?"""
        local = self.pose.rotation.T @ (np.asarray(point, dtype=float) - self.pose.position)
        return bool(np.all(np.abs(local) <= self.size / 2.0 + eps))


@dataclass
class Percept:
    facts: set[Fact] = field(default_factory=set)
    absorbed: dict[str, str] = field(default_factory=dict)  # object -> its space

    def pddl(self) -> list[str]:
        return sorted(str(f) for f in self.facts)


def _occupants(boxes: list[Box]) -> list[list[str]]:
    """For each box and each of its sides (SIDES order): the other box whose centroid lies
    in the adjacent space nearest the side's face (by name on a tie), or "air". All
    boxes at once, a block of them at a time (one call a box cost 0.14 ms in numpy's
    overhead, 9 ms of green-blocks' 63)."""
    n = len(boxes)
    if n == 0:
        return []
    P = np.array([b.pose.position for b in boxes], dtype=float).reshape(n, 3)
    R = np.array([b.pose.rotation for b in boxes], dtype=float).reshape(n, 3, 3)
    S = np.array([b.size for b in boxes], dtype=float).reshape(n, 3)
    names = [b.name for b in boxes]
    out: list[list[str]] = []
    reach2 = (1.5 * np.linalg.norm(S, axis=1) + 1e-6) ** 2
    for lo in range(0, n, _BLOCK):
        hi = min(n, lo + _BLOCK)
        k = hi - lo
        # broad phase: an adjacent space lies within 1.5 box sizes of the box's centre, so
        # only the boxes that near one of this block's are looked at
        d = P[None, :, :] - P[lo:hi, None, :]
        near = np.sum(d * d, axis=2) <= reach2[lo:hi, None]
        near[np.arange(k), np.arange(lo, hi)] = False                   # not itself
        cols = np.flatnonzero(near.any(axis=0))
        if not len(cols):
            out.extend([AIR] * len(SIDES) for _ in range(k))
            continue
        local = np.einsum("knj,kjl->knl", d[:, cols], R[lo:hi])
        offset = (SIDE_NORMALS[None] * S[lo:hi, None, :])[:, :, None, :]
        rel = local[:, None, :, :] - offset
        inside = np.all(np.abs(rel) <= S[lo:hi, None, None, :] / 2.0 + 1e-9, axis=3)
        inside &= near[:, None, cols]
        # the nearest to the side's face: on a tall box standing on a thin one on a third,
        # the thin one (the space's centre would pick the third, lower but nearer it)
        face = local[:, None, :, :] - offset / 2.0
        dist = np.where(inside, np.sqrt(np.sum(face * face, axis=3)), np.inf)  # (k, 6, m)
        best = np.argmin(dist, axis=2)
        low = np.take_along_axis(dist, best[:, :, None], axis=2)[:, :, 0]
        # a tie: within TIE_M of the nearest (the same distance computed two ways differs
        # in its last bits), settled by name
        tied = dist <= low[:, :, None] + TIE_M
        ties = np.sum(tied, axis=2) > 1
        for i in range(k):
            row = []
            for side in range(len(SIDES)):
                if not np.isfinite(low[i, side]):
                    row.append(AIR)
                elif ties[i, side]:
                    row.append(min(names[cols[j]] for j in
                                   np.flatnonzero(tied[i, side]).tolist()))
                else:
                    row.append(names[cols[best[i, side]]])
            out.append(row)
    return out


_BLOCK = 16   # boxes one pass of _occupants takes (with the boxes near them)
TIE_M = 1e-9  # occupants this much farther than the nearest tie with it (by name)


def _flat_dims(box: Box, up: np.ndarray) -> np.ndarray:
    """The box's two extents across ``up`` (its top face and footprint), sorted: what
    ``can-support`` compares, side by side (a box turned about ``up`` fits as well)."""
    k = int(np.argmax(np.abs(box.pose.rotation.T @ up)))
    return np.sort(np.delete(box.size, k))


def footprints(o: Box, s: Box, up: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """What ``can-support s o`` compares: ``o``'s footprint and ``s``'s top, side by side.
    On a box standing upright Place puts ``o`` upright in that box's frame (the (under,
    on) placement turns it to the support's axes), so both are taken along the box's x and
    y: a 6 x 4 cm box does not fit on a 4 x 6 cm one, whose top it would overhang by 2 cm.
    On a support (a tabletop part, a plate) and on a box not upright, the two extents
    across ``up`` sorted (turned to fit)."""
    if _aligned(s, up):
        return o.size[:2], s.size[:2]
    return _flat_dims(o, up), _flat_dims(s, up)


def _aligned(s: Box, up: np.ndarray) -> bool:
    """Does Place turn a box put on ``s`` to ``s``'s axes (``s`` an object standing
    upright), so that ``footprints`` compares x with x and y with y?"""
    return s.kind == "object" and abs(float(s.pose.rotation[:, 2] @ up)) > 0.999


def _support_sizes(facts: set, things: list[Box], up: np.ndarray) -> None:
    """``(can-support s o)`` for every object o and box s (not o) whose top face is at least
    as large as o's footprint (``footprints``). One comparison over all pairs at once."""
    if not things:
        return
    dims = np.array([_flat_dims(b, up) for b in things])             # (n, 2)
    own = np.array([b.size[:2] for b in things])                     # (n, 2)
    obj = np.array([b.kind == "object" for b in things])
    upright = np.array([_aligned(b, up) for b in things])
    sorted_fit = np.all(dims[None, :, :] >= dims[obj][:, None, :] - 1e-9, axis=2)
    aligned_fit = np.all(own[None, :, :] >= own[obj][:, None, :] - 1e-9, axis=2)
    fits = np.where(upright[None, :], aligned_fit, sorted_fit)           # (objects, n)
    names = [b.name for b in things]
    objects = [n for n, o in zip(names, obj, strict=True) if o]
    facts.update(can_support(names[j], objects[i]) for i, j in zip(*np.nonzero(fits), strict=True)
                 if names[j] != objects[i])


def _mutual_rest(facts: set) -> None:
    """Resting contact is mutual: when one box's adjacent space holds the other's centroid
    but not the reverse (a yawed or shifted box on a smaller or larger one: a push leaves
    them so), the free side is completed, ``(oc on s o)`` with ``(oc under o s)``, so the
    object can be picked and the support is not taken for free. A side already related to
    a third box is left as it is."""
    on, under = relations(facts, ON), relations(facts, UNDER)
    for s, o in on.items():
        if o != AIR and under.get(o) == AIR:
            facts.discard(oc(UNDER, o, AIR))
            facts.add(oc(UNDER, o, s))
            under[o] = s
    for o, s in under.items():
        if s != AIR and on.get(s) == AIR:
            facts.discard(oc(ON, s, AIR))
            facts.add(oc(ON, s, o))
            on[s] = o


def up_side_of(box: Box, up: np.ndarray, tol_deg: float) -> str:
    cos_tol = np.cos(np.radians(tol_deg))
    for p in SIDES:
        if float((box.pose.rotation @ normal(p)) @ up) >= cos_tol:
            return p
    zs = box.pose.rotation.T @ up
    raise GeometryError(
        f"{box.name} is tilted: no side faces up within {tol_deg}° (up in its frame: "
        f"{np.round(zs, 3).tolist()}); only rotations about z and tilts by multiples of "
        "π/2 can be perceived")


def base_side_of(box: Box, robot_base: np.ndarray,
                 rail: tuple[float, float] | None = None) -> str:
    """The side of ``box`` nearest the robot's base; with a ``rail`` (the base slides
    along y between its bounds) nearest the place on the rail level with the box."""
    if rail is not None:
        robot_base = np.array(robot_base, float)
        robot_base[1] = float(np.clip(box.pose.position[1], *rail))
    cents = SIDE_NORMALS * box.size / 2.0            # every side's centroid
    d = [(float(np.linalg.norm(box.pose.apply(cents[i]) - robot_base)), i)
         for i in range(len(SIDES))]
    return SIDES[min(d)[1]]


def perceive(scene, robot_base=None, up=(0.0, 0.0, 1.0),
             tilt_tolerance_deg: float = 1.0, exclude: tuple[str, ...] = ()) -> Percept:
    """The facts the scene's boxes make true (see the module docstring).

    ``scene`` is a list of :class:`Box` (then ``robot_base`` is required), or any object
    with ``boxes`` and ``robot_base`` attributes (and optionally ``up``), such as a scene.
    ``exclude`` names boxes perception does not see (the object in the hand).
    """
    rail = None
    if hasattr(scene, "boxes"):
        boxes = list(scene.boxes)
        if robot_base is None:
            robot_base = scene.robot_base
            rail = getattr(getattr(scene, "robot", None), "rail", None)
        up = getattr(scene, "up", up)
    else:
        boxes = list(scene)
    every = [b for b in boxes if b.kind != "space"]      # sizes: the held object's too
    boxes = [b for b in boxes if b.name not in exclude]
    if robot_base is None:
        raise GeometryError("perceive needs the robot base's position")
    robot_base = check_vector(robot_base, "robot base")
    up = check_vector(up, "up")
    if np.linalg.norm(up) == 0:
        raise GeometryError("up must not be the zero vector")
    up = up / np.linalg.norm(up)
    names = [b.name for b in boxes]
    if len(set(names)) != len(names):
        dup = sorted({n for n in names if names.count(n) > 1})
        raise GeometryError(f"duplicate box names: {', '.join(dup)}")
    if any(r in names for r in RESERVED):
        raise GeometryError(f"{' and '.join(repr(r) for r in RESERVED)} are reserved names")
    spaces = [b for b in boxes if b.kind == "space"]
    things = [b for b in boxes if b.kind != "space"]
    out = Percept()
    objects = [b for b in boxes if b.kind == "object"]
    object_centers = np.array([b.pose.position for b in objects]).reshape(-1, 3)
    for s in spaces:
        # Box.contains of every object at once (a shelf of 250 spaces beside 48 objects:
        # 12,000 calls)
        local = np.abs((object_centers - s.pose.position) @ s.pose.rotation)
        hit = np.all(local <= s.size / 2.0 + 1e-9, axis=1)
        inside = [objects[i] for i in np.flatnonzero(hit).tolist()]
        if len(inside) > 1:
            raise GeometryError(f"space {s.name} holds several objects: "
                                f"{', '.join(sorted(b.name for b in inside))}")
        if inside:
            out.absorbed[inside[0].name] = s.name
        out.facts.add(oc(IN, s.name, inside[0].name if inside else AIR))
        out.facts.add(force(s.name, IN))
        out.facts.add(base(s.name, base_side_of(s, robot_base, rail)))
    for s, sides in zip(spaces, _occupants(spaces), strict=True):
        for p, o in zip(SIDES, sides, strict=True):
            out.facts.add(oc(p, s.name, o))
    visible = [b for b in things if b.name not in out.absorbed]
    for b, sides in zip(visible, _occupants(visible), strict=True):
        out.facts.add(force(b.name, up_side_of(b, up, tilt_tolerance_deg)))
        out.facts.add(base(b.name, base_side_of(b, robot_base, rail)))
        for p, o in zip(SIDES, sides, strict=True):
            out.facts.add(oc(p, b.name, o))
    _mutual_rest(out.facts)
    _support_sizes(out.facts, every, up)
    for obj, sup in getattr(scene, "leaning", {}).items():
        if obj in exclude:
            continue
        # related by footprint, not centroid (Scene.leaning): it rests on ``sup``, askew
        out.facts.discard(oc(UNDER, obj, relations(out.facts, UNDER).get(obj, AIR)))
        out.facts.discard(oc(ON, sup, relations(out.facts, ON).get(sup, AIR)))
        out.facts |= {*rests_on(obj, sup), askew(obj)}
    out.facts.update(resting_facts(out.facts, [b.name for b in visible
                                               if b.kind == "object"]))
    return out
