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


def _stands_on(o: Box, s: Box) -> bool:
    """Is ``o``'s bottom on ``s``'s top with its centroid over ``s``?"""
    top = s.pose.position[2] + abs(s.pose.rotation[2]) @ s.size / 2.0
    bottom = o.pose.position[2] - abs(o.pose.rotation[2]) @ o.size / 2.0
    return bool(abs(top - bottom) <= 1e-4 and
                s.contains(np.array([*o.pose.position[:2], s.pose.position[2]])))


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
        return " ".join(x for x in (self.subject, self.relation, self.target) if x)


@dataclass(frozen=True)
class Task:
    mode: str                                       # "support" | "container" | "hybrid"
    grasps: tuple[tuple[str, str, str], ...]
    placements: tuple[tuple[str, str], ...]
    goal: tuple[Goal, ...]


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
    # tabletop parts kept by name when the scene changes (those the goal mentions)
    pinned_parts: tuple[Box, ...] = ()

    def of_kind(self, kind: str) -> list[Item]:
        return [i for i in self.items if i.kind == kind]

    @cached_property
    def boxes(self) -> list[Box]:
        """Everything perception sees: objects, supports, spaces and tabletop parts (tables
        themselves are represented by their parts). Computed once per scene."""
        out = [i.box() for i in self.items if i.kind != "table"]
        spaces = [i.box() for i in self.items if i.kind == "space"]
        # objects inside a container space belong to it, not to a tabletop part
        objects = [i.box() for i in self.items if i.kind == "object"
                   and not any(s.contains(i.pose.position) for s in spaces)]
        # an object standing on a support set into the table stands on that support
        supports = [i.box() for i in self.items if i.kind == "support"]
        on_table = [o for o in objects if not any(_stands_on(o, s) for s in supports)]
        tables = self.of_kind("table")
        for t in tables:
            prefix = self.tabletop_prefix if len(tables) == 1 else f"{t.name}-part"
            fixed = [p for p in self.pinned_parts if p.name[len(prefix):].isdigit()
                     and p.name.startswith(prefix)]
            if objects or fixed:
                out.extend(tabletop_parts(t.box(), on_table, prefix=prefix,
                                          free_room=self.free_tabletop_parts, fixed=fixed,
                                          part_size=np.max([o.size for o in objects], axis=0)
                                          if objects else fixed[0].size))
        return out
