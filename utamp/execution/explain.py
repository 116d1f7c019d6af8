"""Goals that cannot hold, said before any search, in the scene's words (exit 11).

A search through a whole state space is a slow way to learn that ``b1 on b2`` and ``b2 on
b1`` cannot both hold. ``goal_conflict`` looks at the goal items and what perception saw,
and names the first contradiction it finds:

- one object asked to be in two places (``b1 on b2`` and ``b1 in s1``, or ``at start``
  where its start is elsewhere);
- objects stacked in a cycle (``a on b``, ``b on c``, ``c on a``);
- two objects on one box's top (it has one top part) or in one space (a space holds one);
- an object on a box whose top is smaller than its footprint (a box rests only on one at
  least as large: ``can-support``), said with both sizes;
- an object into a space that is hand room only.

Each is a fact of the abstraction, not a guess: the planner could not meet such a goal.
"""

from __future__ import annotations

import re

import numpy as np

from ..domains import vocabulary as V
from ..geometry import Percept
from ..scene.model import Scene


def goal_conflict(scene: Scene, percept: Percept) -> str:
    """The first reason the scene's goal cannot hold, or ""."""
    items = {i.name: i for i in scene.items}
    facts = percept.facts
    where: dict[str, tuple[str, str, str]] = {}      # object -> (relation, target, item)
    start = V.resting(facts, {i.name for i in scene.items if i.kind == "object"})
    for g in scene.task.goal:
        if g.relation not in ("on", "in", "start"):
            continue
        if g.relation == "start":
            target = percept.absorbed.get(g.subject) or (start.get(g.subject, ("",))[0])
            rel = "in" if g.subject in percept.absorbed else "on"
        else:
            target, rel = g.target, g.relation
        had = where.get(g.subject)
        if had is not None and (had[0], had[1]) != (rel, target):
            now = ("on the table" if re.fullmatch(rf"{scene.tabletop_prefix}\d+", target)
                   else f"{rel} {target}")
            return (f"the goal puts {g.subject} in two places: '{had[2]}' and "
                    f"'{g.text()}'" + (f" (it starts {now})" if g.relation == "start" else ""))
        where.setdefault(g.subject, (rel, target, g.text()))
    # a cycle of "on"
    on = {s: t for s, (rel, t, _) in where.items() if rel == "on"}
    for first in on:
        chain, at = [first], on[first]
        while at in on and at not in chain:
            chain.append(at)
            at = on[at]
        if at == first:
            return ("the goal stacks " + " on ".join(chain + [first]) + ": a cycle, which no "
                    "arrangement of boxes can hold")
    # two on one top, two in one space
    by_target: dict[tuple[str, str], list[str]] = {}
    for s, (rel, t, _) in where.items():
        by_target.setdefault((rel, t), []).append(s)
    for (rel, t), subjects in by_target.items():
        if len(subjects) > 1 and t in items:
            what = "holds one" if rel == "in" else "has room for one (its top is one part)"
            return (f"the goal puts {' and '.join(subjects)} {rel} {t}, which {what}")
    # too small to hold it
    fits = V.fits_on(facts)
    for s, (rel, t, text) in where.items():
        if rel != "on" or t not in items or (t, s) in fits:
            continue
        return (f"'{text}': {t}'s top ({_area(items[t])}) is smaller than {s}'s "
                f"footprint ({_area(items[s])}); a box rests only on one at least as "
                "large")
    for rel, t, text in where.values():
        if rel == "in" and t in items and V.ROOM_TAG in items[t].tags:
            return (f"'{text}': {t} is hand room (tags = [\"room\"]): nothing may be put "
                    "in it")
    return ""


def _area(item) -> str:
    """The box's extents across the table, as it stands."""
    d = np.abs(item.pose.rotation) @ item.size
    return f"{d[0] * 100:.1f} x {d[1] * 100:.1f} cm"


__all__ = ["goal_conflict"]
