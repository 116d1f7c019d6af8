"""The scene model: what a scene file describes, as small frozen dataclasses.

Tables are large supports that get dynamic tabletop parts; objects move; supports (plates,
appliances) hold objects and never move; spaces are container regions. The task says which
actions (mode), grasps and placements are allowed and what the goal is.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import cached_property

import numpy as np

from ..geometry import Box, Pose, tabletop_parts
from ..geometry.tabletop import footprint_polygon, overlap_area
from .robots import arm_names


def _stands_on(o: Box, s: Box) -> bool:
    """Is ``o``'s bottom on ``s``'s top with its centroid over ``s``?"""
    top = s.pose.position[2] + abs(s.pose.rotation[2]) @ s.size / 2.0
    bottom = o.pose.position[2] - abs(o.pose.rotation[2]) @ o.size / 2.0
    return bool(abs(top - bottom) <= 1e-4 and
                s.contains(np.array([*o.pose.position[:2], s.pose.position[2]])))


LEAN_AREA = 1e-6   # m²: a footprint overlap below this (1 mm × 1 mm) is touching


def _leaning(on_table: list[Box], objects: list[Box], regions: list[Box]) -> dict[str, str]:
    """Which objects standing on the table lean on a region (see ``Scene.leaning``)."""
    taken = {r.name for r in regions for o in objects if _stands_on(o, r)}
    out: dict[str, str] = {}
    for o in sorted(on_table, key=lambda b: b.name):
        if any(_stands_on(o, r) for r in regions):
            continue                   # its centroid is over a pinned part: it stands there
        bottom = o.pose.position[2] - abs(o.pose.rotation[2]) @ o.size / 2.0
        fp = footprint_polygon(o)
        best, area = None, LEAN_AREA
        for r in regions:
            top = r.pose.position[2] + abs(r.pose.rotation[2]) @ r.size / 2.0
            if r.name in taken or abs(top - bottom) > 1e-4:
                continue
            a = overlap_area(fp, footprint_polygon(r))
            if a > area:
                best, area = r.name, a
        if best is not None:
            out[o.name] = best
            taken.add(best)
    return out


@dataclass(frozen=True)
class Item:
    name: str
    size: np.ndarray
    pose: Pose
    kind: str                      # "table" | "object" | "support" | "space"
    tags: tuple[str, ...] = ()     # e.g. ("dishwasher",), ("blue", "block")

    def box(self) -> Box:
        return Box(self.name, self.size, self.pose, "support" if self.kind == "table"
                   else self.kind)


@dataclass(frozen=True)
class Goal:
    """One goal item: ``(relation, subject, object)``; object is "" for unary ones."""

    relation: str                  # "in" | "on" | "cooked" | "cleaned" | "hand-empty" | "start"
    subject: str = ""
    target: str = ""

    def text(self) -> str:
        """The item as the scene file writes it."""
        if self.relation == "start":
            return f"{self.subject} at start"
        if self.relation == "hand-empty":
            return "hand empty"
        if self.relation in ("on", "in"):
            return f"{self.subject} {self.relation} {self.target}"
        return f"{self.relation} {self.subject}"


@dataclass(frozen=True)
class Task:
    mode: str                                       # "support" | "container" | "hybrid"
    grasps: tuple[tuple[str, str, str], ...]
    placements: tuple[tuple[str, str], ...]
    goal: tuple[Goal, ...]
    kin: str = "paper"          # the kinematic test: "paper" | "base-or-top" | "arm" (the
    #                             default with an arm: what it can do, docs/arm.md)
    symmetry: bool = True       # plan the default grasps and placements up to the boxes'
    #                             symmetry (utamp.geometry.symmetry; docs/scenes.md)
    agenda: str = "towers"      # the goal in stages: "towers" | "items" | "none"
    #                             (utamp.execution.agenda; docs/search.md)
    lookahead: bool = True      # the search's lookahead states, the plan then shortened
    #                             (utamp.search.lazy_search; docs/search.md)


ARM_MODELS = arm_names()        # the files of utamp/scene/robots/, then "none"


@dataclass(frozen=True)
class Robot:
    """The arm under the hand (utamp.arm, docs/arm.md): ``model`` one of ``ARM_MODELS``
    ("panda", the default) or "none" (the floating hand alone); ``rail``: the base slides
    along the world's y between these bounds, level with the hand, instead of standing
    still."""

    model: str = "panda"
    rail: tuple[float, float] | None = None


@dataclass(frozen=True)
class Scene:
    name: str
    path: str
    robot_base: np.ndarray
    items: tuple[Item, ...]
    task: Task
    description: str = ""
    up: np.ndarray = field(default_factory=lambda: np.array([0.0, 0.0, 1.0]))
    tabletop_prefix: str = "table"
    free_tabletop_parts: bool = False
    # the gap between free tabletop parts and around objects (room for the fingers: Place
    # does not check the hand's room at the target, so free parts must leave it)
    tabletop_margin: float = 0.0
    # tabletop parts kept by name when the scene changes (those the goal mentions)
    pinned_parts: tuple[Box, ...] = ()
    robot: Robot = field(default_factory=Robot)
    # of the free tabletop parts, only this many per table, those nearest the objects'
    # centroid (None: all): the first round of places (utamp.execution.solve)
    free_parts_kept: int | None = None
    # the base's yaw as another scene had it (a scene made from it with fewer objects:
    # utamp.execution.explain.projected_conflict), None: from this scene's objects
    yaw_kept: float | None = None

    @cached_property
    def base_yaw(self) -> float:
        """Which way the robot's base faces (radians about z): towards the centre of the
        objects (of every box if there are none); on a rail, straight across it."""
        if self.yaw_kept is not None:
            return self.yaw_kept
        pts = [i.pose.position for i in self.items if i.kind == "object"] or \
            [i.pose.position for i in self.items]
        if not pts:
            return 0.0
        d = np.mean(pts, axis=0)[:2] - self.robot_base[:2]
        if self.robot.rail is not None:
            d[1] = 0.0
        return float(np.arctan2(d[1], d[0])) if np.hypot(*d) > 1e-9 else 0.0

    def of_kind(self, kind: str) -> list[Item]:
        return [i for i in self.items if i.kind == kind]

    @cached_property
    def boxes(self) -> list[Box]:
        """Everything perception sees: objects, supports, spaces and tabletop parts (tables
        themselves are represented by their parts). Computed once per scene."""
        return self._layout[0]

    @cached_property
    def leaning(self) -> dict[str, str]:
        """Objects perceived by footprint (object -> support): standing on a table with
        their centroid over no support, but partly over a support set into the table or a
        pinned part that nothing else stands on (a push leaves them so). They rest on that
        support, the one they overlap most, and get no tabletop part of their own, so no
        place can run into them (docs/sim.md, "Disturbances")."""
        return self._layout[1]

    def part_prefix(self, table: str) -> str:
        """How the tabletop parts of ``table`` are named: the prefix, then 1, 2, ..."""
        one = len(self.of_kind("table")) == 1
        return self.tabletop_prefix if one else f"{table}-part"

    def table_of(self, part: str) -> str | None:
        """The table a tabletop part ``part`` lies on (None: not a tabletop part)."""
        for prefix, name in self._part_prefixes:
            if part.startswith(prefix) and part[len(prefix):].isdigit():
                return name
        return None

    @cached_property
    def _part_prefixes(self) -> list[tuple[str, str]]:
        """(prefix of its parts' names, table name) per table, in the scene's order."""
        return [(self.part_prefix(t.name), t.name) for t in self.of_kind("table")]

    @cached_property
    def _layout(self) -> tuple[list[Box], dict[str, str]]:
        out = [i.box() for i in self.items if i.kind != "table"]
        spaces = [i.box() for i in self.items if i.kind == "space"]
        # objects inside a container space belong to it, not to a tabletop part
        objects = [i.box() for i in self.items if i.kind == "object"
                   and not any(s.contains(i.pose.position) for s in spaces)]
        # an object standing on a support set into the table stands on that support
        supports = [i.box() for i in self.items if i.kind == "support"]
        on_table = [o for o in objects if not any(_stands_on(o, s) for s in supports)]
        tables = self.of_kind("table")
        # a free part must take any object, those in container spaces too (one may be put
        # on the table)
        every = [i.box() for i in self.items if i.kind == "object"]
        leaning: dict[str, str] = {}
        for t in tables:
            prefix = self.part_prefix(t.name)
            fixed = [p for p in self.pinned_parts if p.name[len(prefix):].isdigit()
                     and p.name.startswith(prefix)]
            leaning.update(_leaning(on_table, objects, supports + fixed))
            if objects or fixed or (self.free_tabletop_parts and every):
                near = (np.mean([o.pose.position for o in every], axis=0) if every
                        else None)
                out.extend(tabletop_parts(t.box(), [o for o in on_table
                                                    if o.name not in leaning],
                                          prefix=prefix,
                                          free_room=self.free_tabletop_parts, fixed=fixed,
                                          margin=self.tabletop_margin,
                                          keep_free=self.free_parts_kept, near=near,
                                          avoid=spaces,
                                          part_size=np.max([o.size for o in every], axis=0)
                                          if every else fixed[0].size))
        return out, leaning
