"""Scene -> perceived facts and static tables -> PDDL problem for the compact U-TAMP domain."""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from functools import lru_cache

from .. import geometry as G
from ..domains import domain_text, fix_picks
from ..domains import vocabulary as V
from ..geometry import GeometryError, Percept, perceive
from ..geometry.grasps import FINGER_LENGTH
from ..geometry.symmetry import (
    HORIZONTAL,
    TOP_GRASPS,
    UPRIGHT,
    is_full,
    one_per_mirror,
    upright_placements,
)
from ..scene.model import Goal, Scene
from ..scene.robots import NO_ARM
from ..search.pddl import Atom, Domain, Problem, parse_domain, parse_problem
from .reach import ArmFacts, arm_facts, mirrored


@dataclass(frozen=True)
class UTampTask:
    domain: str       # PDDL text
    problem: str      # PDDL text
    percept: Percept
    goal_atoms: tuple[str, ...]
    kin: str = "paper"                    # the kinematic test the task was built with
    arm: ArmFacts | None = None           # kin "arm": the arm's facts, their cost, and
    #                                       the objects no pick can take where they stand
    note: str = ""                        # why the test differs from the scene's, if it does
    symmetry: tuple[str, ...] = ()        # the reductions by the boxes' symmetry applied
    #                                       ("mirror grasps", "upright placements",
    #                                       "top grasps")
    lean_problem: str = ""                # the problem without its initial facts, for
    #                                       parsed_task, which adds them as atoms
    lean_init: tuple[str, ...] = ()       # those facts (the arm's aside: ``arm.facts``)

    def parsed(self) -> tuple[Domain, Problem]:
        """The task parsed (kept with it): :func:`parsed_task`."""
        got = self.__dict__.get("_parsed")
        if got is None:
            got = parsed_task(self)
            object.__setattr__(self, "_parsed", got)
        return got


@lru_cache(maxsize=16)
def _domain(text: str) -> Domain:
    """A domain text parsed (a scene's few domain variants, parsed once a process)."""
    return parse_domain(text)


def parsed_task(task: UTampTask) -> tuple[Domain, Problem]:
    """The task's domain and problem as the search reads them: the same as parsing its
    ``problem`` text, with the initial facts (what perception saw, the static facts, the
    arm's facts: tens of thousands on a large table, most of that text) added as atoms
    instead of read back from it (they are utamp's own, in the domain's predicates and the
    problem's objects; tests/test_execution.py compares the two). kitchen:25's problem:
    0.13 s parsed, 0.02 s so."""
    dom = _domain(task.domain)
    if not task.lean_problem:
        return dom, parse_problem(task.problem, dom)
    prob = parse_problem(task.lean_problem, dom)
    atoms = {_atom(s) for s in task.lean_init}
    if task.arm is not None:
        atoms.update(Atom(f[0], tuple(a.lower() for a in f[1:])) for f in task.arm.facts)
    return dom, dataclasses.replace(prob, init=prob.init | atoms)


def _atom(text: str) -> Atom:
    """``(p a b)``, as utamp writes a fact, read as the parser would (lower-cased)."""
    words = text[1:-1].lower().split()
    return Atom(words[0], tuple(words[1:]))


def goal_facts(goal: Goal, percept: Percept, tables: frozenset[str] = frozenset()
               ) -> list[V.Fact]:
    """The facts a scene goal asks for, given what perception sees now ("at start");
    ``tables``: the scene's tables (``A on <table>``: anywhere on it)."""
    s, t = goal.subject, goal.target
    if goal.relation == "on" and t in tables:
        return [V.on_table(s, t)]
    if goal.relation == "hand-empty":
        return [V.hand_empty()]
    if goal.relation in V.PROCESS_GOALS:
        return [V.PROCESS_GOALS[goal.relation](s)]
    if goal.relation == "in":
        return [V.inside(s, t)]
    if goal.relation == "on":     # the labelled parts (the paper's goal) and, whichever
        return [*V.rests_on(s, t), V.resting_on(s, t)]   # parts they are, on t's top
    # "at start": the relation the object has now
    if s in percept.absorbed:
        return [V.inside(s, percept.absorbed[s])]
    under = V.resting(percept.facts, {s}).get(s)
    if under is None:
        raise GeometryError(f"goal '{s} at start': {s} is in no space and rests on no "
                            "support, so there is no relation to keep")
    return [V.resting_on(s, under[0])]


def on_table_facts(scene: Scene, percept: Percept) -> list[V.Fact]:
    """``(on-table o t)`` for every object perception sees resting on a part of table t:
    how the end of an execution meets a goal ``o on <table>``."""
    objects = {i.name for i in scene.items if i.kind == "object"}
    return [V.on_table(o, t) for o, (where, _, _) in V.resting(percept.facts, objects).items()
            if (t := scene.table_of(where)) is not None]


def held_facts(obj: str, grasp: tuple[str, str, str]) -> list[V.Fact]:
    """The state of an object in the hand, as Pick leaves it: the hand holds it, its grasp
    sides touch the hand, its other sides face air, and it has no force or base side (it
    takes any orientation until placed)."""
    return [V.holding(obj), *(V.oc(p, obj, V.HAND) for p in grasp),
            *(V.oc(p, obj, V.AIR) for p in V.SIDES if p not in grasp)]


def static_facts(grasps=None, placements=None, kin: str = "paper") -> list[str]:
    """Static facts as PDDL atoms: the task's grasps and placements (default: all legal),
    opposite sides, equal sides, base2base and the free sides of each grasp; for the
    "base-or-top" kin test, its table."""
    grasps = list(G.legal_grasps() if grasps is None else grasps)
    placements = list(G.legal_placements() if placements is None else placements)
    free = G.free_parts_of_grasp()
    out = [V.isgrasp(*g) for g in grasps]
    out += [V.allowed_placement(a, b) for a, b in placements]
    out += [V.isopposite(a, b) for a, b in G.isopposite()]
    out += [V.isequal(p, p) for p in V.PARTS]
    out += [V.base2base(*x) for x in G.base2base()]
    out += [V.grasp_free(*g, tuple(free[g])) for g in grasps]
    if kin == "base-or-top":
        out += [V.kin_palm(b, t, p) for b in V.SIDES for t in V.SIDES
                for p in dict.fromkeys((b, t))]
    return [str(f) for f in out]


def utamp_task(scene: Scene, goal_atoms: tuple[str, ...] | None = None,
               known: tuple[str, ...] = (),
               held: tuple[str, tuple[str, str, str]] | None = None,
               denied: tuple[V.Fact, ...] = (), percept: Percept | None = None,
               arm_pass: bool = True, movable: frozenset[str] | None = None) -> UTampTask:
    """The scene's task as PDDL (domain and problem text) with what perception saw.

    ``goal_atoms`` replaces the scene's goal (replanning after a disturbance keeps the
    atoms of the first plan, since "at start" then means the first start); ``known``
    atoms join the initial state: what the executor did that no camera sees
    (``(cleaned o)``, ``(cooked o)``). ``held`` (object, grasp sides): the hand holds that
    object, which perception then leaves out (:func:`held_facts`). ``denied``: what the
    arm was found unable to do (``vocabulary.denied``), kept out of the plan. ``percept``:
    the scene perceived already (without a held object); ``arm_pass=False`` skips the
    arm's feasibility pass (a task refused before planning: the paper's Kin stands in).
    ``movable``: only these objects may be picked, the others ``(stays o)`` (a round of
    objects, utamp.execution.rounds), and the arm's pass asks about these alone."""
    if percept is None or held:
        percept = perceive(scene, exclude=(held[0],) if held else ())
    names = sorted({b.name for b in scene.boxes})
    tags = {i.name: i.tags for i in scene.items}
    # spaces tagged "room" only give the hand room: (room s) keeps Place-space out of them
    hand = held_facts(*held) if held else [V.hand_empty()]
    init = [*map(str, hand), *percept.pddl()]
    init += [str(fact(n)) for n in names for tag, fact in V.TAG_FACTS.items()
             if tag in tags.get(n, ())]
    kin, note, arm = scene.task.kin, "", None
    grasps, placements, reduced = _reduced(scene, percept, kin, held is not None)
    if kin == "arm" and not arm_pass:
        kin, note = "paper", "refused before the arm's feasibility pass: the paper's Kin"
    if kin == "arm":
        from ..arm import available
        missing = available() if scene.robot.model != NO_ARM else "the scene has no arm"
        if missing:
            kin, note = "paper", f"the arm test needs the arm ({missing}): the paper's Kin"
        else:
            # both finger orders asked of the arm, one per pair in the task (the arm's
            # facts say which it can make: utamp.execution.reach)
            arm = arm_facts(scene, percept, tuple(mirrored(grasps)), placements, movable)
            grasps = tuple(one_per_mirror(grasps))
    init += static_facts(grasps, placements, kin)
    arm_at = len(init)                   # the arm's facts: init[arm_at:arm_end]
    if arm is not None:
        init += [str(f) for f in arm.facts]
    arm_end = len(init)
    init += [a for a in known if a not in init]
    init += [str(f) for f in denied]
    tables = frozenset(i.name for i in scene.of_kind("table"))
    if goal_atoms is not None:
        goal = list(goal_atoms)
    else:
        goal = []
        for g in scene.task.goal:
            goal += [a for a in map(str, goal_facts(g, percept, tables)) if a not in goal]
    settle = any(map(V.is_on_table, goal))
    if settle:                           # where on each table an object may be left
        init += [str(V.part_of(b.name, t)) for b in scene.boxes
                 if (t := scene.table_of(b.name)) is not None]
        names = sorted(set(names) | tables)
    parts = " ".join(V.PARTS)

    def text(init: list[str]) -> str:
        return (f"(define (problem {scene.name}) (:domain utamp)\n"
                f"  (:objects {' '.join(names)} - thing)\n"
                f"  ;; constants: {parts} - part; {V.HAND} {V.AIR} - thing\n"
                "  (:init\n    " + "\n    ".join(init) + ")\n"
                "  (:goal (and " + " ".join(goal) + ")))\n")
    task = UTampTask(domain_text(scene.task.mode, bool(denied), kin, settle), text(init),
                     percept, tuple(goal), kin, arm, note, reduced, text([]),
                     tuple(init[:arm_at] + init[arm_end:]))
    if movable is None:
        return task
    return with_fixed(task, {i.name for i in scene.items if i.kind == "object"} - movable)


def with_fixed(task: UTampTask, fixed) -> UTampTask:
    """``task`` with the objects ``fixed`` left where they stand: ``(stays o)`` facts and
    no pick of them (``fix_picks``; a round of objects, utamp.execution.rounds)."""
    facts = tuple(str(V.stays(o)) for o in sorted(fixed))
    head = "  (:init\n    "
    assert head in task.problem
    return dataclasses.replace(
        task, domain=fix_picks(task.domain),
        problem=task.problem.replace(head, head + "".join(f + "\n    " for f in facts), 1),
        lean_init=task.lean_init + facts)


def _reduced(scene: Scene, percept: Percept, kin: str, holding: bool
             ) -> tuple[tuple, tuple, tuple[str, ...]]:
    """The task's grasps and placements, reduced by the boxes' symmetry where the
    reductions keep every plan (utamp.geometry.symmetry, whose conditions these are), and
    the names of the reductions made."""
    grasps, placements = scene.task.grasps, scene.task.placements
    if not (scene.task.symmetry and is_full(grasps, placements)):
        return grasps, placements, ()
    reduced = []
    if kin != "arm":                # the arm test asks both finger orders of the arm
        grasps = tuple(one_per_mirror(grasps))
        reduced.append("mirror grasps")
    if scene.task.mode == "support" and not holding and _all_upright(scene, percept):
        placements = tuple(upright_placements(placements))
        reduced.append("upright placements")
        bases = [f[2] for f in percept.facts if f[0] == V.base("?", "?").pred]
        heights = [i.size[2] for i in scene.items if i.kind == "object"]
        if kin != "arm" and all(b in HORIZONTAL for b in bases) and all(
                h >= FINGER_LENGTH - 1e-9 for h in heights):
            grasps = TOP_GRASPS
            reduced.append("top grasps")
    return grasps, placements, tuple(reduced)


def _all_upright(scene: Scene, percept: Percept) -> bool:
    """Does every object stand on its ``under`` side or lie in a space (the condition of
    the upright reduction, utamp.geometry.symmetry)?"""
    objects = {i.name for i in scene.items if i.kind == "object"}
    rests = V.resting(percept.facts, objects)
    return all(o in percept.absorbed or (o in rests and rests[o][1] == UPRIGHT)
               for o in objects)


def paper_notation(step: str) -> str:
    """``(pick-space bblue4 sblue4 front ...)`` -> ``Pk-s(bblue4,sblue4)`` as in the paper."""
    words = step.strip("()").split()
    return V.paper_notation(words[0], words[1:])
