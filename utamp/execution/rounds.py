"""Rounds of a scene's task: first a smaller task whose plans are plans of the whole, then,
only when it has none, the whole (as PDDLStream's incremental algorithm grounds a growing
set of values: Garrett et al., ICAPS 2020).

Two restrictions, each a subset of the whole task's actions, so that a plan of the round
is, step for step, a plan of the scene (tests/test_rounds.py checks it with VAL):

- *places*: of a table's free tabletop parts only those nearest its objects
  (``FIRST_PLACES``, or ``PLACES_PER_OBJECT`` for each object);
- *objects*: only the objects the goal names, and those in their way (resting on them,
  beside them, transitively), may be picked; the others stay where they stand, as
  obstacles and supports (``(stays o)``: :func:`movable_objects`, :func:`with_fixed`).
  A random table of 100 boxes whose goal moves three of them grounds 800,910 actions on
  its first round of places, 5 of them movable: a fraction of that.
"""

from __future__ import annotations

import dataclasses

import numpy as np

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
    kinds = _Kinds.of(scene, str)
    movable = frozenset(_closure(kinds, task.percept.facts, task.percept.absorbed,
                                 task.goal_atoms, held))
    return movable if len(movable) < len(kinds.objects) else None


@dataclasses.dataclass(frozen=True)
class _Kinds:
    """A scene's box names by kind, as the facts spell them (``case``: str for the
    scene's own, str.lower for a parsed task's)."""
    objects: frozenset[str]
    names: frozenset[str]
    tables: frozenset[str]
    spaces: frozenset[str]
    process: frozenset[str]              # dishwashers and microwaves
    table_of: dict[str, str]             # tabletop part -> its table

    @staticmethod
    def of(scene: Scene, case) -> _Kinds:
        tags = (V.DISHWASHER_TAG, V.MICROWAVE_TAG)
        return _Kinds(frozenset(case(i.name) for i in scene.items if i.kind == "object"),
                      frozenset(case(b.name) for b in scene.boxes),
                      frozenset(case(i.name) for i in scene.of_kind("table")),
                      frozenset(case(i.name) for i in scene.items if i.kind == "space"),
                      frozenset(case(i.name) for i in scene.items
                                if any(t in i.tags for t in tags)),
                      {case(b.name): case(t) for b in scene.boxes
                       if (t := scene.table_of(b.name)) is not None})


def _closure(kinds: _Kinds, facts, absorbed: dict[str, str], goal_atoms, held: str | None
             ) -> set[str]:
    """:func:`movable_objects`'s objects, from ``facts`` (tuples: ``("oc", part, a, b)``),
    ``absorbed`` (object -> its space) and the goal atoms (PDDL text)."""
    objects, names = kinds.objects, kinds.names
    seeds = {w for a in goal_atoms for w in a.strip("()").split()[1:]
             if w in names and w not in kinds.tables}
    if any(a.startswith(_PROCESS) for a in goal_atoms):
        seeds |= kinds.process
    if held:
        seeds.add(held)
    support = {o: s[0] for o, s in V.resting(facts, objects).items()}
    # an object to leave on a table where it does not stand, no part of the table free:
    # one standing on it must make room (the shelf tables of bench/run_defaults.py)
    for a in goal_atoms:
        if not V.is_on_table(a):
            continue
        o, t = a.strip("()").split()[1:3]
        if kinds.table_of.get(support.get(o, "")) == t:
            continue
        taken = set(support.values())
        if not any(tt == t and p not in taken for p, tt in kinds.table_of.items()):
            seeds |= {x for x, s in support.items() if kinds.table_of.get(s) == t}
    near: dict[str, set[str]] = {}
    for f in facts:
        if f[0] == _OC and f[2] in names and f[3] in names:
            near.setdefault(f[2], set()).add(f[3])
            near.setdefault(f[3], set()).add(f[2])
    # a space's contents, and the spaces beside each (a pick or place in a space puts the
    # palm and fingers into those, which must be empty: pick-space, place-space)
    contents: dict[str, set[str]] = {}
    for o, sp in absorbed.items():
        contents.setdefault(sp, set()).add(o)
    keep = set(seeds)
    todo = list(seeds)
    while todo:
        r = todo.pop()
        reach = {x for x in near.get(r, ()) if support.get(r) != x}
        space = absorbed.get(r) if r in objects else r   # (None: none)
        if space is not None:
            reach |= contents.get(space, set())
            for beside in near.get(space, ()):
                reach |= contents.get(beside, set())
        for x in reach:
            if x in objects and x not in keep:
                keep.add(x)
                todo.append(x)
    return keep & objects


# the predicates read here, as the vocabulary spells them
_OC, _FORCE = V.oc("?", "?", "?").pred, V.force("?", "?").pred
_PROCESS = tuple(f"({make('?').pred} " for make in V.PROCESS_GOALS.values())
# the schemas that move their first argument
_MOVES = ("pick", "place", "pick-space", "place-space")


def stage_ops(scene: Scene, percept=None):
    """For a goal agenda's stages on the scene's STRIPS task (utamp.search.agenda.staged):
    the operators that move the objects the stage's new items involve, as
    :func:`movable_objects` finds them in the stage's initial state, and every operator
    that moves nothing; None when those are all. The ground task has no static facts
    (which spaces are beside which): ``percept``'s, the scene as perceived, stand in.
    kitchen:25 (100 stages, 77,775 operators): each stage then searches over the moves of
    a few objects."""
    kinds = _Kinds.of(scene, str.lower)
    memo: dict[int, tuple] = {}
    seen = [tuple(w.lower() for w in f) for f in (percept.facts if percept else ())
            if f[0] in (_OC, _FORCE)]

    def ops(task, state: np.ndarray, atoms: list[str]) -> np.ndarray | None:
        got = memo.get(id(task))
        if got is None or got[0] is not task:
            parsed = [tuple(f[1:-1].split()) if f.startswith((f"({_OC} ", f"({_FORCE} "))
                      else None
                      for f in task.facts]
            index = {o: i for i, o in enumerate(task.objects)}
            moves = np.isin(task.op_schema, [i for i, n in enumerate(task.schema_names)
                                             if n in _MOVES])
            mover = np.where(moves, task.op_args[:, 0], -1)
            fluent = set(task.facts)
            static = [f for f in seen if "(" + " ".join(f) + ")" not in fluent]
            memo.clear()
            got = memo[id(task)] = (task, parsed, index, mover, static)
        _, parsed, index, mover, static = got
        facts = static + [f for i in state.tolist() if (f := parsed[i]) is not None]
        absorbed = {f[3]: f[2] for f in facts
                    if f[1] == V.IN and f[2] in kinds.spaces and f[3] in kinds.objects}
        held = next((f[3] for f in facts if f[1] == V.IN and f[2] == V.HAND
                     and f[3] in kinds.objects), None)
        keep = _closure(kinds, facts, absorbed, atoms, held)
        if len(keep) >= len(kinds.objects):
            return None
        ids = [index[o] for o in keep if o in index]
        return np.flatnonzero((mover < 0) | np.isin(mover, ids)).astype(np.int64)

    return ops


def with_fixed(task, fixed) -> object:
    """``task`` (a :class:`utamp.execution.problem.UTampTask`) with the objects ``fixed``
    left where they stand: ``(stays o)`` facts and no pick of them (``fix_picks``)."""
    facts = tuple(str(V.stays(o)) for o in sorted(fixed))
    head = "  (:init\n    "
    assert head in task.problem
    return dataclasses.replace(
        task, domain=fix_picks(task.domain),
        problem=task.problem.replace(head, head + "".join(f + "\n    " for f in facts), 1),
        lean_init=task.lean_init + facts)
