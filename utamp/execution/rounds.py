"""Rounds of a scene's task: first a smaller task whose plans are plans of the whole, then,
only when it has none, the whole (as PDDLStream's incremental algorithm grounds a growing
set of values: Garrett et al., ICAPS 2020).

Two restrictions, each a subset of the whole task's actions, so that a plan of the round
is, step for step, a plan of the scene (tests/test_rounds.py checks it with VAL):

- *places*: of a table's free tabletop parts only those nearest its objects
  (``FIRST_PLACES``, or ``PLACES_PER_OBJECT`` for each object);
- *objects*: only the objects the goal names, and those in their way (resting on them,
  beside them, transitively), may be picked; the others stay where they stand, as
  obstacles and supports (``(fixed o)``: :func:`movable_objects`, :func:`with_fixed`).
  A random table of 100 boxes whose goal moves three of them grounds 800,910 actions on
  its first round of places, 5 of them movable: a fraction of that.
"""

from __future__ import annotations

import dataclasses

from ..domains import fix_picks
from ..domains import vocabulary as V
from ..scene.model import Scene

# free tabletop parts kept (per table) in the first round of places: at least
# FIRST_PLACES, or PLACES_PER_OBJECT for each object. On the random tables of
# bench/run_defaults.py the plans with every place used at most one free part
FIRST_PLACES = 4
PLACES_PER_OBJECT = 1


def first_places(scene: Scene) -> Scene | None:
    """The first round of places of a scene with free tabletop parts: the same scene with
    only the free parts nearest its objects (``FIRST_PLACES``, or one per object, per
    table). None when there is no first round (no free parts, or no fewer of them)."""
    if not scene.free_tabletop_parts or scene.free_parts_kept is not None:
        return None
    n = sum(i.kind == "object" for i in scene.items)
    first = dataclasses.replace(scene, free_parts_kept=max(FIRST_PLACES,
                                                           PLACES_PER_OBJECT * n))
    return first if len(first.boxes) < len(scene.boxes) else None


def places(scene: Scene) -> int:
    """The scene's tabletop parts (those where objects stand and the free ones)."""
    return sum(scene.table_of(b.name) is not None for b in scene.boxes)


def movable_objects(scene: Scene, task, held: str | None = None) -> frozenset[str] | None:
    """The objects the first round of objects may pick, or None when that is all of them.

    The goal's own boxes (those its atoms name: objects, the spaces and parts they go to;
    the dishwashers and microwaves of a goal to clean or cook), the object in the hand,
    and, from each of those, every object perception relates it to (one on it, one beside
    it, one in it) but the one it rests on, and the contents of the spaces beside its
    space: what could stand in the way of a pick, a grasp's fingers or a place. A plan
    that must move anything else is found in the next round, with every object."""
    objects = {i.name for i in scene.items if i.kind == "object"}
    tables = {i.name for i in scene.of_kind("table")}
    names = {b.name for b in scene.boxes}
    seeds = {w for a in task.goal_atoms for w in a.strip("()").split()[1:]
             if w in names and w not in tables}
    if any(a.startswith(("(cleaned ", "(cooked ")) for a in task.goal_atoms):
        tags = (V.DISHWASHER_TAG, V.MICROWAVE_TAG)
        seeds |= {i.name for i in scene.items if any(t in i.tags for t in tags)}
    if held:
        seeds.add(held)
    facts = task.percept.facts
    support = {o: s[0] for o, s in V.resting(facts, objects).items()}
    # an object to leave on a table where it does not stand, no part of the table free:
    # one standing on it must make room (the shelf tables of bench/run_defaults.py)
    for a in task.goal_atoms:
        if not V.is_on_table(a):
            continue
        o, t = a.strip("()").split()[1:3]
        if scene.table_of(support.get(o, "")) == t:
            continue
        if not any(scene.table_of(b.name) == t and b.name not in support.values()
                   for b in scene.boxes):
            seeds |= {x for x, s in support.items() if scene.table_of(s) == t}
    near: dict[str, set[str]] = {}
    for f in facts:
        if f[0] == "oc" and f[2] in names and f[3] in names:
            near.setdefault(f[2], set()).add(f[3])
            near.setdefault(f[3], set()).add(f[2])
    # a space's contents, and the spaces beside each (a pick or place in a space puts the
    # palm and fingers into those, which must be empty: pick-space, place-space)
    contents: dict[str, set[str]] = {}
    for o, sp in task.percept.absorbed.items():
        contents.setdefault(sp, set()).add(o)
    keep = set(seeds)
    todo = list(seeds)
    while todo:
        r = todo.pop()
        reach = {x for x in near.get(r, ()) if support.get(r) != x}
        space = task.percept.absorbed.get(r) if r in objects else r   # (None: none)
        if space is not None:
            reach |= contents.get(space, set())
            for beside in near.get(space, ()):
                reach |= contents.get(beside, set())
        for x in reach:
            if x in objects and x not in keep:
                keep.add(x)
                todo.append(x)
    movable = frozenset(keep & objects)
    return movable if len(movable) < len(objects) else None


def with_fixed(task, fixed) -> object:
    """``task`` (a :class:`utamp.execution.problem.UTampTask`) with the objects ``fixed``
    left where they stand: ``(fixed o)`` facts and no pick of them (``fix_picks``)."""
    facts = tuple(str(V.fixed(o)) for o in sorted(fixed))
    head = "  (:init\n    "
    assert head in task.problem
    return dataclasses.replace(
        task, domain=fix_picks(task.domain),
        problem=task.problem.replace(head, head + "".join(f + "\n    " for f in facts), 1),
        lean_init=task.lean_init + facts)
