"""Scene -> perceived facts -> PDDL problem for the compact U-TAMP domain."""

from __future__ import annotations

from dataclasses import dataclass

from ..geometry import PARTS, GeometryError, Percept, perceive
from ..scene.model import Goal, Scene
from . import domain_text, static_facts


@dataclass(frozen=True)
class UTampTask:
    domain: str       # PDDL text
    problem: str      # PDDL text
    percept: Percept
    goal_atoms: tuple[str, ...]


def _goal_atoms(goal: Goal, percept: Percept) -> list[str]:
    s, t = goal.subject, goal.target
    if goal.relation == "hand-empty":
        return ["(oc in hand air)"]
    if goal.relation in ("cooked", "cleaned"):
        return [f"({goal.relation} {s})"]
    if goal.relation == "in":
        return [f"(oc in {t} {s})"]
    if goal.relation == "on":
        return [f"(oc under {s} {t})", f"(oc on {t} {s})"]
    # "at start": the relation the object has now
    if s in percept.absorbed:
        return [f"(oc in {percept.absorbed[s]} {s})"]
    under = [f[3] for f in percept.facts if f[:3] == ("oc", "under", s) and f[3] != "air"]
    if not under:
        raise GeometryError(f"goal '{s} at start': {s} is in no space and rests on no "
                            "support, so there is no relation to keep")
    return [f"(oc under {s} {under[0]})", f"(oc on {under[0]} {s})"]


def utamp_task(scene: Scene, goal_atoms: tuple[str, ...] | None = None,
               known: tuple[str, ...] = ()) -> UTampTask:
    """The scene's task as PDDL (domain and problem text) with what perception saw.

    ``goal_atoms`` replaces the scene's goal (replanning after a disturbance keeps the
    atoms of the first plan, since "at start" then means the first start); ``known``
    atoms join the initial state: what the executor did that no camera sees
    (``(cleaned o)``, ``(cooked o)``)."""
    percept = perceive(scene)
    names = sorted({b.name for b in scene.boxes})
    tags = {i.name: i.tags for i in scene.items}
    # spaces tagged "room" only give the hand room: nothing may be placed in them
    no_force = {f"(force {i.name} in)" for i in scene.items
                if i.kind == "space" and "room" in i.tags}
    init = ["(oc in hand air)", *(f for f in percept.pddl() if f not in no_force)]
    init += [f"({tag} {n})" for n in names for tag in ("dishwasher", "microwave")
             if tag in tags.get(n, ())]
    init += static_facts(scene.task.grasps, scene.task.placements)
    init += [a for a in known if a not in init]
    if goal_atoms is not None:
        goal = list(goal_atoms)
    else:
        goal = []
        for g in scene.task.goal:
            goal += [a for a in _goal_atoms(g, percept) if a not in goal]
    parts = " ".join(PARTS)
    problem = (f"(define (problem {scene.name}) (:domain utamp)\n"
               f"  (:objects {' '.join(names)} - thing)\n"
               f"  ;; constants: {parts} - part; hand air - thing\n"
               "  (:init\n    " + "\n    ".join(init) + ")\n"
               "  (:goal (and " + " ".join(goal) + ")))\n")
    return UTampTask(domain_text(scene.task.mode), problem, percept, tuple(goal))


PAPER_NAMES = {"pick": "Pk", "place": "Pl", "pick-space": "Pk-s", "place-space": "Pl-s"}


def paper_notation(step: str) -> str:
    """``(pick-space bblue4 sblue4 front ...)`` -> ``Pk-s(bblue4,sblue4)`` as in the paper."""
    words = step.strip("()").split()
    name = PAPER_NAMES.get(words[0], words[0])
    return f"{name}({','.join(words[1:3])})"
