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

When the goal is not even relaxed-reachable (no plan however delete effects are ignored),
``unreachable_goal`` says which goal item, and why in scene terms: the object can never be
picked up, or never put there, and the first condition of the action that never holds for
it (no space on a side for the hand, a side never free, the arm's or the paper's
kinematic test, the task's grasps or placements), found by joining the action's
preconditions, with the object fixed, over the relaxed-reachable atoms.
"""

from __future__ import annotations

from ..domains import vocabulary as V
from ..geometry import Percept
from ..geometry.perception import footprints
from ..scene.model import Goal, Scene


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
            now = "on the table" if scene.table_of(target) else f"{rel} {target}"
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
        if len(subjects) > 1 and t in items and items[t].kind != "table":
            what = "holds one" if rel == "in" else "has room for one (its top is one part)"
            return (f"the goal puts {' and '.join(subjects)} {rel} {t}, which {what}")
    # too small to hold it
    fits = V.fits_on(facts)
    for s, (rel, t, text) in where.items():
        if rel != "on" or t not in items or items[t].kind == "table" or (t, s) in fits:
            continue
        foot, top = footprints(items[s].box(), items[t].box(), scene.up)
        return (f"'{text}': {t}'s top ({_cm2(top)}) is smaller than {s}'s footprint "
                f"({_cm2(foot)}); a box rests only on one at least as large, side by side "
                "(put on a box, a box is turned to its axes)")
    for rel, t, text in where.values():
        if rel == "in" and t in items and V.ROOM_TAG in items[t].tags:
            return (f"'{text}': {t} is hand room (tags = [\"room\"]): nothing may be put "
                    "in it")
    return ""


def _cm2(d) -> str:
    return f"{d[0] * 100:.1f} x {d[1] * 100:.1f} cm"


# ------------------------------------------------------------ relaxed-unreachable goals

# the actions that take an object into the hand, and out of it onto or into something
_TAKE = ("pick", "pick-space")
_PUT = {"on": ("place",), "in": ("place-space",)}
_PROCESS = dict(zip(V.PROCESS_GOALS, ("clean", "cook"), strict=True))


def _name(builder, arity: int) -> str:
    """A predicate's name, from its vocabulary builder (never spelled here)."""
    return builder(*["x"] * arity)[0]


_OC, _ISOPPOSITE, _ISGRASP = _name(V.oc, 3), _name(V.isopposite, 2), _name(V.isgrasp, 3)
_ARM = (_name(V.arm_pick, 6), _name(V.arm_place, 6))
_KIN = (_name(V.base, 2), _name(V.base2base, 4), _name(V.kin_palm, 3))
_ALLOWED, _FITS = _name(V.allowed_placement, 2), _name(V.can_support, 2)
_FORCE, _ROOM, _DENIED = _name(V.force, 2), _name(V.room, 1), _name(V.denied, 3)
_APPLIANCES = (_name(V.dishwasher, 1), _name(V.microwave, 1))
_MAX_BINDINGS = 200_000


def unreachable_goal(scene: Scene, task) -> str:
    """Why the scene's goal is not relaxed-reachable, in its words ("" if it is)."""
    from ..search.ground import ground_actions
    from .problem import goal_facts
    domain, problem = task.parsed()
    reach = set(ground_actions(domain, problem).names) | {str(a) for a in problem.init}
    by_pred: dict[str, list[tuple[str, ...]]] = {}
    for atom in reach:
        words = atom.strip("()").split()
        by_pred.setdefault(words[0], []).append(tuple(words[1:]))
    fluent = {a.pred for act in domain.actions for a in (*act.add, *act.delete)}
    tables = frozenset(i.name for i in scene.of_kind("table"))
    for goal in scene.task.goal:
        missing = [str(f) for f in goal_facts(goal, task.percept, tables)
                   if str(f) not in reach]
        if missing:
            here = task.percept.absorbed.get(goal.subject) or V.resting(
                task.percept.facts, {goal.subject}).get(goal.subject, (None,))[0]
            said = None if here is None else (
                "where it stands on the table" if scene.table_of(here) else f"from {here}")
            return f"'{goal.text()}': " + _why(goal, domain, by_pred, fluent, reach, tables,
                                                here, said)
    return ""


def _why(goal: Goal, domain, by_pred, fluent, reach, tables, here: str | None,
         said: str | None) -> str:
    """``here``: where the goal's object stands now (a pick is judged from there), ``said``
    in the scene's words."""
    o = goal.subject
    if goal.relation in _PROCESS:
        act = domain.action(_PROCESS[goal.relation])
        return f"{o} never gets {goal.relation}: " + _blocker([act], {"?o": o}, by_pred,
                                                                fluent)
    if str(V.holding(o)) not in reach:
        acts = [a for a in (domain.action(n) for n in _TAKE) if a is not None]
        fixed = {"?o1": o} if here is None else {"?o1": o, "?o2": here}
        return (f"{o} can never be picked up" + (f" {said}" if said else "") + ": "
                + _blocker(acts, fixed, by_pred, fluent))
    target = goal.target
    if goal.relation == "start":
        return f"{o} can never be put back where it starts"
    if goal.target in tables:
        return f"{o} can be picked up but never put down anywhere on {target}"
    acts = [a for a in (domain.action(n) for n in _PUT[goal.relation]) if a is not None]
    return (f"{o} can be picked up but never put {goal.relation} {target}: "
            + _blocker(acts, {"?o1": o, "?o2": target}, by_pred, fluent))


def _blocker(actions, fixed: dict[str, str], by_pred, fluent) -> str:
    """Of ``actions`` with ``fixed`` parameters, the first precondition no binding over
    the reachable atoms satisfies, said in scene terms (the action that gets furthest)."""
    best: tuple[int, str] = (-1, "no action of the task can do it")
    for act in actions:
        binds = [dict(fixed)]
        pre = [lit for lit in act.pre if not lit.negated] + \
              [lit for lit in act.pre if lit.negated and lit.atom.pred not in fluent]
        for k, lit in enumerate(pre):
            if lit.atom.pred == "=":
                continue
            kept = _extend(binds, lit, by_pred)
            if not kept:
                if k > best[0]:
                    best = (k, _say(lit, binds[0]))
                break
            binds = kept[:_MAX_BINDINGS]
        else:
            return "every condition can hold, but not all at once"
    return best[1]


def _extend(binds: list[dict], lit, by_pred) -> list[dict]:
    args = lit.atom.args
    rows = by_pred.get(lit.atom.pred, [])
    out = []
    for b in binds:
        want = [b.get(a, a) for a in args]
        if lit.negated:                       # static: closed world
            if tuple(want) not in rows:
                out.append(b)
            continue
        for row in rows:
            if all(w.startswith("?") or w == r for w, r in zip(want, row, strict=True)):
                nb = dict(b)
                nb.update({w: r for w, r in zip(want, row, strict=True) if w.startswith("?")})
                out.append(nb)
    return out


def _and(words: list[str]) -> str:
    return words[0] if len(words) == 1 else ", ".join(words[:-1]) + " and " + words[-1]


def _say(lit, b: dict) -> str:
    """A precondition that never holds, with what is bound, as a sentence."""
    a = [b.get(x, x) for x in lit.atom.args]
    free = [x.startswith("?") for x in a]
    p = lit.atom.pred
    if p == _OC and len(a) == 3:
        part, box, other = a
        if part == V.IN and box == V.AIR and "?o2" in b:   # a hand-room side with no space
            sides = [b[f"?o1-h-{h}"] for h in ("p", "f1", "f2")
                     if b.get(f"?o2-h-{h}") == V.AIR and f"?o1-h-{h}" in b]
            return (f"{b['?o2']} has no space beside it on the {_and(sides)} side"
                    f"{'s' if len(sides) > 1 else ''} (the palm's and fingers' for the grasp "
                    f"({', '.join(b[f'?o1-h-{h}'] for h in ('p', 'f1', 'f2'))})): taking from "
                    "or putting into a space needs the spaces beside it on those sides, "
                    "empty (hand room, docs/scenes.md)")
        if free[0] or free[1]:
            return "no grasp of the task finds its sides free"
        if other == V.AIR:
            return (f"{box} is never empty" if part == V.IN
                    else f"{box}'s {part} side is never free")
        if free[2]:
            return (f"no space lies on {box}'s {part} side, where the hand needs room "
                    "(container spaces need a neighbouring space on the palm's and on "
                    "each finger's side)")
        return f"{other} never touches {box}'s {part} side"
    if p in _ARM:
        verb = "pick it" if p == _ARM[0] else "put it there"
        return (f"the arm can {verb} with no grasp the task allows (kin = \"arm\": "
                "docs/arm.md)")
    if p == _ISOPPOSITE and lit.negated:
        return ("the paper's kinematic test (kin = \"paper\") allows no grasp: each "
                "puts the palm on the side facing away from the robot")
    if p in _KIN:
        return "the kinematic test allows no grasp there"
    if p == _ISGRASP:
        return "no grasp of the task ([task] grasps) fits"
    if p == _ALLOWED:
        return "no placement of the task ([task] placements) fits how it would rest"
    if p == _FITS:
        return f"{a[0]}'s top is smaller than {a[1]}'s footprint"
    if p == _FORCE:
        return f"{a[0]} holds nothing on that side"
    if p == _ROOM and lit.negated:
        return f"{a[0]} is hand room: nothing may be put in it"
    if p == _DENIED and lit.negated:
        return "the arm was found unable to do it (a denial)"
    if p in _APPLIANCES:
        return f"there is no {p} (tags = [\"{p}\"] on a support)"
    return f"{lit} never holds"


def conflicting_items(scene: Scene, task, searched_s: float, budget_s: float = 10.0
                      ) -> list[Goal] | None:
    """When the search ran out of states without a plan: a set of goal items that cannot
    hold together, found by leaving the items out one at a time and searching again (each
    left out for good when the rest still has no plan), so every item of the answer is
    needed for the conflict. Only when the first search was quick (a tenth of
    ``budget_s``): None when it was not, or when a search ran out of its time."""
    from ..search import solve
    from .problem import goal_facts
    if searched_s > budget_s / 10:
        return None
    tables = frozenset(i.name for i in scene.of_kind("table"))
    items = [g for g in scene.task.goal if g.relation != "hand-empty"]
    atoms = {id(g): [str(f) for f in goal_facts(g, task.percept, tables)] for g in items}
    rest = [a for a in task.goal_atoms if not any(a in v for v in atoms.values())]
    head = task.problem[:task.problem.rindex("  (:goal")]
    keep = list(items)
    for g in items:
        trial = [x for x in keep if x is not g]
        if not trial:
            break
        goal = [a for x in trial for a in atoms[id(x)]] + rest
        res = solve(task.domain, head + "  (:goal (and " + " ".join(goal) + ")))\n",
                    time_limit=budget_s / len(items))
        if res.status == "unsolvable":
            keep = trial
        elif res.status != "solved":
            return None
    return keep or None


# ------------------------------------------------------- goals proved on fewer objects

def support_closure(start: set[str], objects: set[str], fits: set[tuple[str, str]],
                    under: dict[str, str]) -> set[str]:
    """``start`` and every object one of them could ever rest on (``can-support``, or
    under it at the start), and so on: the objects a goal over ``start`` cannot do
    without. Every other object can only stand in the way: on a place, on top of one of
    these (making it not clear), in the hand's room."""
    keep = set(start)
    grow = True
    while grow:
        grow = False
        for x in sorted(objects - keep):
            if any((x, k) in fits or under.get(k) == x for k in keep):
                keep.add(x)
                grow = True
    return keep


# at most this long for the search of one smaller task of projected_conflict. On 400
# random default tables (tests/scene_gen.random_default_scene, seeds 0-399) every proof
# that fired took under 0.05 s a smaller task, solvable ones under 0.06 s; Hanoi's
# projections, all solvable, double a disc (0.06, 0.12, then over 0.5 s at 9 discs)
PROJECTION_S = 0.15


def projected_conflict(scene: Scene, task, budget_s: float = 1.0) -> str:
    """A goal item proved to have no plan on the objects it cannot do without
    (:func:`support_closure`), the other objects left out, or "".

    Leaving an object out that none of those could rest on only removes what could be in
    the way: its place stays (the tabletop parts are kept by name), so every plan of the
    whole scene, its steps moving the left-out objects dropped, is a plan of the smaller
    one. No plan there (its few states searched through) is no plan here; a table of ten
    boxes where three large ones must swap places with no room to do so
    (tests/scene_gen.random_default_scene(40)) is proved so in a few hundred states
    instead of 76,520. Support mode only; the smaller tasks come smallest first, each
    searched for at most ``PROJECTION_S`` of ``budget_s``; the first that times out ends
    the attempt, and so does one that has a plan after half that time (the next, larger,
    would most likely not end in time either)."""
    import dataclasses
    import time

    from ..search import solve
    from .problem import utamp_task
    if scene.task.mode != "support" or task.percept is None:
        return ""
    t0 = time.perf_counter()
    facts = task.percept.facts
    objects = {i.name for i in scene.items if i.kind == "object"}
    fits = V.fits_on(facts)
    under = {o: s[0] for o, s in V.resting(facts, objects).items() if s[0] in objects}
    items = [g for g in scene.task.goal if g.relation in ("on", "in", "start")]

    def needs(g: Goal) -> set[str]:
        return {x for x in (g.subject, g.target) if x in objects}

    tried: set[frozenset[str]] = set()
    parts = tuple(b for b in scene.boxes if scene.table_of(b.name) is not None)
    for keep in sorted((support_closure(needs(g), objects, fits, under) for g in items),
                       key=len):
        if len(keep) >= len(objects) or frozenset(keep) in tried:
            continue
        tried.add(frozenset(keep))
        left = budget_s - (time.perf_counter() - t0)
        if left <= 0.05:
            break
        goal = tuple(g for g in items if needs(g) <= keep)
        small = dataclasses.replace(
            scene, items=tuple(i for i in scene.items if i.kind != "object" or i.name in keep),
            pinned_parts=parts, yaw_kept=scene.base_yaw,
            task=dataclasses.replace(scene.task, goal=goal))
        sub = utamp_task(small)
        ts = time.perf_counter()
        res = solve(sub.domain, sub.problem, encoding="strips",
                    time_limit=min(left, PROJECTION_S))
        if res.status == "timeout":
            # the smaller tasks come first: one whose space is not exhausted in its time
            # leaves the larger ones less chance (Hanoi of 9-10 discs spent the whole
            # budget, a second, on projections it could not finish)
            break
        if res.status != "unsolvable":
            if time.perf_counter() - ts > PROJECTION_S / 2:
                break              # a larger one would take longer still (Hanoi: 2x a disc)
            continue
        names = sorted(keep)
        boxes = ", ".join(names[:-1]) + f" and {names[-1]}" if len(names) > 1 else names[0]
        what = (f"'{goal[0].text()}' has no plan even alone" if len(goal) == 1 else
                " and ".join(f"'{g.text()}'" for g in goal) + " cannot hold together")
        n = res.stats.get("expanded", 0)
        return (f"{what}: not with {boxes} alone (the boxes it needs and those they could "
                f"rest on; every state of theirs searched, {n:,} expanded), and the other "
                "boxes could only be in the way")
    return ""


__all__ = ["conflicting_items", "goal_conflict", "projected_conflict", "support_closure",
           "unreachable_goal"]
