"""Rounds of a scene's task: first a smaller task whose plans are plans of the whole, then,
only when it has none, the whole (as PDDLStream's incremental algorithm grounds a growing
set of values: Garrett et al., ICAPS 2020).

Two restrictions, each a subset of the whole task's actions, so that a plan of the round
is, step for step, a plan of the scene (tests/test_rounds.py checks it with VAL):

- *places*: of a table's free tabletop parts only those nearest its objects
  (``FIRST_PLACES``, or ``PLACES_PER_OBJECT`` for each object);
- *objects*: only the objects the goal names, and those in their way (resting on them,
  beside them, transitively), may be picked; the others stay where they stand, as
  obstacles and supports (``(stays o)``: :func:`movable_objects`,
  utamp.execution.problem.with_fixed).
  A random table of 100 boxes whose goal moves three of them grounds 800,910 actions on
  its first round of places, 5 of them movable: a fraction of that.
"""

from __future__ import annotations

import dataclasses

import numpy as np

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
    movable = frozenset(_closure(kinds, _Relations.of(kinds, task.percept.facts),
                                 task.goal_atoms, held))
    return movable if len(movable) < len(kinds.objects) else None


@dataclasses.dataclass(frozen=True)
class _Kinds:
    """A scene's box names by kind, as the facts spell them (``case``: str for the
    scene's own, str.lower for a parsed task's), and the boxes by index."""
    objects: frozenset[str]
    tables: frozenset[str]
    process: frozenset[str]              # dishwashers and microwaves
    table_of: dict[str, str]             # tabletop part -> its table
    order: tuple[str, ...]               # the boxes by index
    index: dict[str, int]                # and the index of each
    is_object: np.ndarray                # per index
    is_space: np.ndarray

    @staticmethod
    def of(scene: Scene, case) -> _Kinds:
        tags = (V.DISHWASHER_TAG, V.MICROWAVE_TAG)
        objects = frozenset(case(i.name) for i in scene.items if i.kind == "object")
        spaces = frozenset(case(i.name) for i in scene.items if i.kind == "space")
        order = tuple(dict.fromkeys(case(b.name) for b in scene.boxes))
        return _Kinds(objects, frozenset(case(i.name) for i in scene.of_kind("table")),
                      frozenset(case(i.name) for i in scene.items
                                if any(t in i.tags for t in tags)),
                      {case(b.name): case(t) for b in scene.boxes
                       if (t := scene.table_of(b.name)) is not None},
                      order, {n: i for i, n in enumerate(order)},
                      np.array([n in objects for n in order], dtype=bool),
                      np.array([n in spaces for n in order], dtype=bool))


class _Relations:
    """What perception relates, as arrays over the boxes' indices (``kinds.order``): each
    ``oc`` fact between two boxes as (a, b, part), and the support surfaces (``force``).
    Built for each stage of an agenda from its state: looked up by numpy, not by a pass of
    Python over every fact (kitchen:25: 100 stages of some 3,000 facts)."""

    def __init__(self, kinds: _Kinds, a: np.ndarray, b: np.ndarray, p: np.ndarray,
                 force: np.ndarray):
        self.kinds, self.a, self.b, self.p, self.force = kinds, a, b, p, force

    @staticmethod
    def of(kinds: _Kinds, facts) -> _Relations:
        """From fact tuples (``("oc", part, a, b)``, ``("force", o, part)``)."""
        at, part = kinds.index, _PART
        oc = [(at[f[2]], at[f[3]], part[f[1]]) for f in facts if f[0] == _OC
              and f[2] in at and f[3] in at and f[1] in part]
        force = np.zeros((len(kinds.order), len(V.PARTS)), dtype=bool)
        for f in facts:
            if f[0] == _FORCE and f[1] in at and f[2] in part:
                force[at[f[1]], part[f[2]]] = True
        arr = np.array(oc, dtype=np.int64).reshape(-1, 3)
        return _Relations(kinds, arr[:, 0], arr[:, 1], arr[:, 2], force)

    def near(self, r: int) -> np.ndarray:
        """The boxes ``r`` touches or faces, either way."""
        return np.concatenate([self.b[self.a == r], self.a[self.b == r]])

    def support(self, r: int) -> int:
        """The box ``r`` rests on (a support surface of it touches ``r``), or -1."""
        m = (self.b == r) & self.force[self.a, self.p]
        return int(self.a[m][0]) if m.any() else -1

    def supports(self) -> dict[int, int]:
        """Each object -> the box it rests on."""
        m = self.force[self.a, self.p] & self.kinds.is_object[self.b]
        return dict(zip(self.b[m].tolist(), self.a[m].tolist(), strict=True))

    def contents(self, space: int) -> np.ndarray:
        """The objects in ``space``."""
        return self.b[(self.a == space) & (self.p == _PART[V.IN])
                      & self.kinds.is_object[self.b]]

    def space_of(self, o: int) -> int:
        """The space object ``o`` is in, or -1."""
        m = (self.b == o) & (self.p == _PART[V.IN]) & self.kinds.is_space[self.a]
        return int(self.a[m][0]) if m.any() else -1


def _closure(kinds: _Kinds, rel: _Relations, goal_atoms, held: str | None,
             most: int | None = None) -> set[str] | None:
    """:func:`movable_objects`'s objects, from what perception relates (``rel``) and the
    goal atoms (PDDL text); None as soon as they are more than ``most``."""
    at, order, is_object = kinds.index, kinds.order, kinds.is_object
    seeds = {at[w] for a in goal_atoms for w in a.strip("()").split()[1:]
             if w in at and w not in kinds.tables}
    if any(a.startswith(_PROCESS) for a in goal_atoms):
        seeds |= {at[n] for n in kinds.process}
    if held:
        seeds.add(at[held])
    # an object to leave on a table where it does not stand, no part of the table free:
    # one standing on it must make room (the shelf tables of bench/run_defaults.py)
    support: dict[str, str] | None = None
    for a in goal_atoms:
        if not V.is_on_table(a):
            continue
        o, t = a.strip("()").split()[1:3]
        if support is None:
            support = {order[x]: order[s] for x, s in rel.supports().items()}
        if kinds.table_of.get(support.get(o, "")) == t:
            continue
        taken = set(support.values())
        if not any(tt == t and p not in taken for p, tt in kinds.table_of.items()):
            seeds |= {at[x] for x, s in support.items() if kinds.table_of.get(s) == t}
    keep = set(seeds)
    todo = list(seeds)
    count = sum(bool(is_object[x]) for x in keep)        # the objects in keep
    while todo:
        r = todo.pop()
        reach = set(rel.near(r).tolist()) - {rel.support(r)}
        # a space's contents, and those of the spaces beside it (a pick or place in a
        # space puts the palm and fingers into those, which must be empty)
        space = rel.space_of(r) if is_object[r] else r
        if space >= 0:
            reach.update(rel.contents(space).tolist())
            for beside in set(rel.near(space).tolist()):
                reach.update(rel.contents(beside).tolist())
        for x in reach:
            if is_object[x] and x not in keep:
                keep.add(x)
                todo.append(x)
                count += 1
        if most is not None and count > most:
            return None
    return {order[x] for x in keep if is_object[x]}


# the predicates read here, as the vocabulary spells them
_OC, _FORCE = V.oc("?", "?", "?").pred, V.force("?", "?").pred
_PART = {p: i for i, p in enumerate(V.PARTS)}
_PROCESS = tuple(f"({make('?').pred} " for make in V.PROCESS_GOALS.values())
# a stage is cut to the moves of at most this share of the objects: beyond, the closure
# and the cut cost more than the smaller evaluations save (non-monotonic:16, whose stages
# need most of its objects: 0.17 s uncut, 0.28 s cut)
STAGE_SHARE = 0.5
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
    memo: list[tuple] = []                               # the last task's prepare()
    seen = [tuple(w.lower() for w in f) for f in (percept.facts if percept else ())
            if f[0] in (_OC, _FORCE)]

    def prepare(task) -> tuple:
        """Per fact of the task: its oc pair and part, its force side, the object it puts
        in the hand (-1 where none); the static relations; per operator the box it moves
        (-1: it moves none, or no box of the scene: always kept)."""
        at, part, n = kinds.index, _PART, len(task.facts)
        fa, fb, fp, fo, fq, fh = (np.full(n, -1, dtype=np.int64) for _ in range(6))
        for i, text in enumerate(task.facts):
            f = text[1:-1].split()
            if f[0] == _OC and len(f) == 4 and f[1] in part:
                if f[2] in at and f[3] in at:
                    fa[i], fb[i], fp[i] = at[f[2]], at[f[3]], part[f[1]]
                elif f[1] == V.IN and f[2] == V.HAND and f[3] in at:
                    fh[i] = at[f[3]]
            elif f[0] == _FORCE and len(f) == 3 and f[1] in at and f[2] in part:
                fo[i], fq[i] = at[f[1]], part[f[2]]
        fluent = set(task.facts)
        static = _Relations.of(kinds, [f for f in seen
                                       if "(" + " ".join(f) + ")" not in fluent])
        moves = np.isin(task.op_schema, [i for i, nm in enumerate(task.schema_names)
                                         if nm in _MOVES])
        box = np.array([at.get(o, -1) for o in task.objects], dtype=np.int64)
        mover = np.where(moves, box[task.op_args[:, 0]], -1)
        return task, fa, fb, fp, fo, fq, fh, static, mover

    def ops(task, state: np.ndarray, atoms: list[str]) -> np.ndarray | None:
        if not memo or memo[0][0] is not task:
            memo[:] = [prepare(task)]
        _, fa, fb, fp, fo, fq, fh, static, mover = memo[0]
        s = np.asarray(state, dtype=np.int64)
        m = fa[s] >= 0
        force = static.force.copy()
        f = fo[s] >= 0
        force[fo[s][f], fq[s][f]] = True
        rel = _Relations(kinds, np.concatenate([fa[s][m], static.a]),
                         np.concatenate([fb[s][m], static.b]),
                         np.concatenate([fp[s][m], static.p]), force)
        h = fh[s][fh[s] >= 0]
        held = kinds.order[int(h[0])] if len(h) else None
        keep = _closure(kinds, rel, atoms, held, int(STAGE_SHARE * len(kinds.objects)))
        if keep is None:
            return None
        moving = np.zeros(len(kinds.order) + 1, dtype=bool)   # (index -1: False)
        moving[[kinds.index[o] for o in keep]] = True
        return np.flatnonzero((mover < 0) | moving[mover]).astype(np.int64)

    return ops
