"""The U-TAMP vocabulary: every predicate, constant and action of ``utamp.pddl`` as a value.

Perception, problem writing, execution, the simulator and the scene's goal reading build
their facts here, so a predicate's name and argument order are written in two places only:
this module and the ``.pddl`` file (``tests/test_vocabulary.py`` holds the two together).
Each action's parameters are named by their *role* (the object moved, the support, the
grasp and placement parts), so code reads a plan step by role, never by position.

This module imports nothing of utamp at load time: :mod:`utamp.geometry` (perception) sits
below :mod:`utamp.domains` and uses it.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cache

# ---------------------------------------------------------------------------- constants

SIDES: tuple[str, ...] = ("on", "under", "left", "right", "front", "back")
PARTS: tuple[str, ...] = (*SIDES, "in")      # the domain's constants of type part
IN = "in"                                    # the part of a space that holds an object
ON, UNDER = "on", "under"                    # the sides of resting contact
HAND, AIR = "hand", "air"                    # constants of type thing
RESERVED = (HAND, AIR)                       # names no scene box may take


class Fact(tuple):
    """A ground atom of the U-TAMP domain as the flat tuple ``(pred, *args)``, so it compares
    and hashes as the tuples perception has always produced; ``str()`` gives its PDDL."""

    __slots__ = ()

    def __new__(cls, pred: str, *args: str) -> Fact:
        return super().__new__(cls, (pred, *args))

    def __getnewargs__(self) -> tuple[str, ...]:
        return tuple(self)

    @property
    def pred(self) -> str:
        return self[0]

    @property
    def args(self) -> tuple[str, ...]:
        return tuple(self[1:])

    def __str__(self) -> str:
        return "(" + " ".join(self) + ")"

    def __repr__(self) -> str:
        return f"Fact{tuple.__repr__(self)}"

    @classmethod
    def parse(cls, text: str) -> Fact:
        """``"(oc on b1 air)"`` -> ``Fact("oc", "on", "b1", "air")``."""
        words = text.strip().strip("()").split()
        if not words:
            raise ValueError(f"not an atom: {text!r}")
        return cls(*words)


# ---------------------------------------------------------------------------- predicates
# one builder per predicate of utamp.pddl, arguments in the domain's order

def oc(part: str, o1: str, o2: str) -> Fact:
    """Part ``part`` of ``o1`` interacts with ``o2`` (``air``: with nothing)."""
    return Fact("oc", part, o1, o2)


def base(obj: str, part: str) -> Fact:
    """``part`` is the side of ``obj`` nearest the robot's base (the Kin test)."""
    return Fact("base", obj, part)


def force(obj: str, part: str) -> Fact:
    """``part`` is a support surface of ``obj`` (it faces up)."""
    return Fact("force", obj, part)


def isgrasp(palm: str, finger1: str, finger2: str) -> Fact:
    return Fact("isgrasp", palm, finger1, finger2)


def isopposite(a: str, b: str) -> Fact:
    return Fact("isopposite", a, b)


def isequal(a: str, b: str) -> Fact:
    return Fact("isequal", a, b)


def base2base(o2_base: str, o2_o1: str, o1_o2: str, o1_base: str) -> Fact:
    """Placing ``o1``'s part ``o1_o2`` on ``o2``'s ``o2_o1`` turns ``o1``'s base side into
    ``o1_base`` when ``o2``'s is ``o2_base``."""
    return Fact("base2base", o2_base, o2_o1, o1_o2, o1_base)


def allowed_placement(o1_part: str, o2_part: str) -> Fact:
    return Fact("allowed-placement", o1_part, o2_part)


def grasp_free(palm: str, finger1: str, finger2: str, free: tuple[str, str, str]) -> Fact:
    """The three sides the grasp (palm, finger1, finger2) leaves free."""
    return Fact("grasp-free", palm, finger1, finger2, *free)


def dishwasher(space: str) -> Fact:
    return Fact("dishwasher", space)


def microwave(space: str) -> Fact:
    return Fact("microwave", space)


def can_support(o2: str, o1: str) -> Fact:
    """``o2``'s top face is at least as large as ``o1``'s footprint, side by side (static,
    from geometry): Place puts ``o1`` on ``o2`` only then (a disc on a larger disc)."""
    return Fact("can-support", o2, o1)


def room(space: str) -> Fact:
    """The space gives the hand room and holds nothing: no Place-space into it (an object
    pushed into it may still be picked from it)."""
    return Fact("room", space)


def askew(obj: str) -> Fact:
    """``obj`` stands off its support's centre, partly over another region (perceived by
    footprint after a push): it blocks that support, and no process runs on it until it is
    picked and placed again."""
    return Fact("askew", obj)


def cleaned(obj: str) -> Fact:
    return Fact("cleaned", obj)


def cooked(obj: str) -> Fact:
    return Fact("cooked", obj)


def denied(obj: str, where: str, palm: str) -> Fact:
    """The arm cannot take ``obj`` from ``where`` nor put it there with the palm on side
    ``palm``: learned when it fails to (utamp.run.loop), a static fact from then on."""
    return Fact("denied", obj, where, palm)


def kin_palm(base_side: str, top: str, palm: str) -> Fact:
    """The stricter kinematic test a task may choose (``[task] kin = "base-or-top"``): a
    grasp's palm on the side nearest the robot's base or on top (docs/kinematics.md)."""
    return Fact("kin-palm", base_side, top, palm)


def on_table(obj: str, table: str) -> Fact:
    """Goal ``obj on table``: obj rests on one of the table's parts, left there for good
    (the settle action)."""
    return Fact("on-table", obj, table)


def part_of(part: str, table: str) -> Fact:
    """The tabletop part ``part`` lies on the table ``table`` (static)."""
    return Fact("part-of", part, table)


def settled(obj: str) -> Fact:
    """``obj`` was left on a table for good (settle): no Pick after."""
    return Fact("settled", obj)


NOT_SETTLED = f"(not {settled('?o1')})"       # Pick's line in a task with on-table goals
# utamp.pddl declares these for the settle action; domain_text keeps them only with it
SETTLE_DECLARATIONS = ("(part-of ?p ?t - thing)", "(on-table ?o ?t - thing)",
                       "(settled ?o - thing)")


def stays(obj: str) -> Fact:
    """``obj`` stays where it stands in this round of objects: no Pick takes it (the first
    round plans with the objects the goal involves: utamp.execution.rounds)."""
    return Fact("stays", obj)


NOT_STAYS = f"(not {stays('?o1')})"           # each pick's line in a round of objects
STAYS_DECLARATION = "(stays ?o - thing)"


def is_on_table(atom: str) -> bool:
    """Is the goal atom ``atom`` (PDDL text) an ``on-table`` one?"""
    return atom.startswith("(on-table ")


def arm_pick(obj: str, where: str, part: str, where_part: str, palm: str, finger: str
             ) -> Fact:
    """The scene's arm can grasp ``obj`` resting on ``where`` (its ``part`` on
    ``where_part``; ``in in`` for a space) with the palm on ``palm`` and the first finger
    on ``finger``: the grasp pose and its pre-grasp pose are reached and no link enters a
    static body (``[task] kin = "arm"``, utamp.execution.reach)."""
    # (tuple's own constructor: the arm pass makes some 10,000 of these on a table)
    return tuple.__new__(Fact, ("arm-pick", obj, where, part, where_part, palm, finger))


def arm_place(obj: str, where: str, part: str, where_part: str, palm: str, finger: str
              ) -> Fact:
    """The same for putting ``obj`` down there, held so, through its pre-place pose."""
    return tuple.__new__(Fact, ("arm-place", obj, where, part, where_part, palm, finger))


KIN_TESTS = ("paper", "base-or-top", "arm")
# the goal agendas a scene task may ask for (utamp.execution.agenda)
AGENDAS = ("towers", "items", "none")
# the domain's Kin lines and the stricter tests', swapped in by domain_text
KIN_DECLARATION = "(kin-palm ?b ?t ?p - part)"
ARM_DECLARATIONS = ("(arm-pick ?o ?s - thing ?p ?q ?h ?f - part)",
                    "(arm-place ?o ?s - thing ?p ?q ?h ?f - part)")
# each action's arm test, in place of its Kin line (pick-space and place-space: in in)
ARM_TESTS = {"pick": str(arm_pick("?o1", "?o2", "?o1-o2", "?o2-o1", "?o1-h-p", "?o1-h-f1")),
             "place": str(arm_place("?o1", "?o2", "?o1-o2", "?o2-o1", "?o1-h-p",
                                    "?o1-h-f1")),
             "pick-space": str(arm_pick("?o1", "?o2", IN, IN, "?o1-h-p", "?o1-h-f1")),
             "place-space": str(arm_place("?o1", "?o2", IN, IN, "?o1-h-p", "?o1-h-f1"))}


# the domain's lines for denials, added only when a problem has some (domain_text)
DENIED_DECLARATION = "(denied ?o ?s - thing ?p - part)"
DENIED_PRECONDITION = "(not (denied ?o1 ?o2 ?o1-h-p))"


PREDICATES: dict[str, int] = {"oc": 3, "base": 2, "force": 2, "isgrasp": 3, "isopposite": 2,
                              "isequal": 2, "base2base": 4, "allowed-placement": 2,
                              "grasp-free": 6, "can-support": 2, "dishwasher": 1,
                              "microwave": 1,
                              "room": 1, "askew": 1, "cleaned": 1, "cooked": 1,
                              "denied": 3, "kin-palm": 3, "arm-pick": 6, "arm-place": 6,
                              "part-of": 2, "on-table": 2, "settled": 1, "resting-on": 2,
                              "stays": 1}

# ---------------------------------------------------------------------------- compounds


def hand_empty() -> Fact:
    return oc(IN, HAND, AIR)


def holding(obj: str) -> Fact:
    return oc(IN, HAND, obj)


def rests_on(obj: str, support: str) -> tuple[Fact, Fact]:
    """``obj`` stands on ``support``: its under side meets it, the support's on side meets
    ``obj`` (the pair a Place makes true)."""
    return oc("under", obj, support), oc("on", support, obj)


def resting_on(obj: str, support: str) -> Fact:
    """Goal ``obj on support``: obj rests on support's upward face, whichever of its own
    parts touches it (Place makes it true, Pick false; perception reads it from the
    boxes' poses), not only the labelled parts ``rests_on`` names."""
    return Fact("resting-on", obj, support)


def resting_facts(facts, objects) -> list[Fact]:
    """``resting-on`` for every one of ``objects`` that rests on a support surface, read
    from the perceived ``oc`` and ``force`` facts among ``facts``."""
    return [resting_on(o, s) for o, (s, _, _) in resting(facts, set(objects)).items()]


def inside(obj: str, space: str) -> Fact:
    """``obj`` is absorbed by the space ``space`` (what a Place-space makes true)."""
    return oc(IN, space, obj)


def relations(facts, part: str) -> dict[str, str]:
    """The ``oc`` facts of side ``part`` among ``facts``, as o1 -> o2."""
    return {f[2]: f[3] for f in facts if f[0] == "oc" and f[1] == part}


def supports_of(facts, obj: str) -> list[str]:
    """What ``obj`` stands on, read from the ``oc under`` facts among ``facts``."""
    return sorted(f[3] for f in facts if f[:3] == ("oc", "under", obj) and f[3] != AIR)


def force_sides(facts) -> dict[str, set[str]]:
    """Each thing's support surfaces, read from the ``force`` facts among ``facts``."""
    out: dict[str, set[str]] = {}
    for f in facts:
        if f[0] == "force":
            out.setdefault(f[1], set()).add(f[2])
    return out


def fits_on(facts) -> set[tuple[str, str]]:
    """(support, object) pairs of the ``can-support`` facts among ``facts``."""
    return {(f[1], f[2]) for f in facts if f[0] == "can-support"}


def resting(facts, objects) -> dict[str, tuple[str, str, str]]:
    """Where each of ``objects`` rests, from the ``oc`` pairs among ``facts``: object ->
    (support, the object's part on it, the support's part under it), the support's part
    being one of its support surfaces (``force``: a box on top of ``o1`` touches it too)."""
    touch = {(f[2], f[3]): f[1] for f in facts if f[0] == "oc"}
    force = force_sides(facts)
    return {o1: (o2, part, touch[(o2, o1)]) for (o1, o2), part in touch.items()
            if o1 in objects and o2 not in (AIR, HAND) and (o2, o1) in touch
            and touch[(o2, o1)] in force.get(o2, ())}


def arm_allows(facts, obj: str, where: str | None = None, place: bool = False) -> bool:
    """Is there an ``arm-pick`` (``arm-place``) fact of ``obj`` (at ``where``)?"""
    pred = "arm-place" if place else "arm-pick"
    return any(f[0] == pred and f[1] == obj and (where is None or f[2] == where)
               for f in facts)


# scene tags that become static facts of the tagged item
DISHWASHER_TAG, MICROWAVE_TAG = "dishwasher", "microwave"
# a space tagged "room" gives the hand room but holds nothing (``room``)
ROOM_TAG = "room"
TAG_FACTS = {DISHWASHER_TAG: dishwasher, MICROWAVE_TAG: microwave, ROOM_TAG: room}
# scene goals ``cleaned A`` / ``cooked A`` and the facts they ask for
PROCESS_GOALS = {"cleaned": cleaned, "cooked": cooked}

# ---------------------------------------------------------------------------- actions

# TAMP primitives (paper, III-F) and the simulator check each one calls for
PRIMITIVE_CHECKS: dict[str, str] = {"moveF": "motion", "moveH": "motion", "grasp": "grasp",
                                    "release": "placement", "process": "process"}


@dataclass(frozen=True)
class ActionRoles:
    """What each parameter of an action is for, by parameter name."""

    name: str
    paper: str                               # the paper's notation: Pk, Pl, Pk-s, Pl-s
    obj: str                                 # the object moved or processed
    support: str                             # where it is taken from, put, or processed
    grasp: tuple[str, str, str] | None       # palm, finger 1, finger 2 parts
    placement: tuple[str, str] | None        # o1's part on o2, o2's part under o1;
    #                                          None: the object goes in a space (in, in)
    primitives: tuple[str, ...]              # the TAMP primitives the step becomes
    picks: bool = False                      # the hand takes the object
    places: bool = False                     # the hand lets go of it


_GRASP = ("?o1-h-p", "?o1-h-f1", "?o1-h-f2")
ACTIONS: dict[str, ActionRoles] = {
    "pick": ActionRoles("pick", "Pk", "?o1", "?o2", _GRASP, ("?o1-o2", "?o2-o1"),
                        ("moveF", "grasp"), picks=True),
    "place": ActionRoles("place", "Pl", "?o1", "?o2", _GRASP, ("?o1-o2", "?o2-o1"),
                         ("moveH", "release"), places=True),
    "pick-space": ActionRoles("pick-space", "Pk-s", "?o1", "?o2", _GRASP, None,
                              ("moveF", "grasp"), picks=True),
    "place-space": ActionRoles("place-space", "Pl-s", "?o1", "?o2", _GRASP, None,
                               ("moveH", "release"), places=True),
    "clean": ActionRoles("clean", "clean", "?o", "?s", None, None, ("process",)),
    "cook": ActionRoles("cook", "cook", "?o", "?s", None, None, ("process",)),
    # a goal "o on <table>" met where o stands: no motion
    "settle": ActionRoles("settle", "Stay", "?o1", "?t", None, None, ()),
}
IN_SPACE = (IN, IN)   # the placement parts of an object in a space (paper: in/in)


# the predicates perception produces; the executor keeps track of the others itself
PERCEIVED = ("oc", "base", "force")


@cache
def _actions() -> dict:
    """The actions of utamp.pddl, parsed once (their parameters and effects)."""
    from importlib import resources

    from ..search.pddl import parse_domain
    text = resources.files("utamp.domains").joinpath("utamp.pddl").read_text()
    return {a.name: a for a in parse_domain(text).actions}


@cache
def _parameters() -> dict[str, tuple[str, ...]]:
    """Each action's parameter names (the roles name them)."""
    return {name: tuple(a.params) for name, a in _actions().items()}


def parameters(name: str) -> tuple[str, ...]:
    """The parameter names of the U-TAMP action ``name``, in the domain's order."""
    if name not in _parameters():
        raise ValueError(f"{name!r} is not an action of the U-TAMP domain")
    return _parameters()[name]


def effects(name: str, args: tuple[str, ...] | list[str]) -> tuple[list[Fact], list[Fact]]:
    """The ground (adds, deletes) of the step ``(name args...)``, as utamp.pddl defines
    them; the simulator applies a process's effects from here."""
    act = _actions().get(name)
    if act is None:
        raise ValueError(f"{name!r} is not an action of the U-TAMP domain")
    value = dict(zip(act.params, args, strict=True))

    def ground(atom) -> Fact:
        return Fact(atom.pred, *(value.get(x, x) for x in atom.args))

    return [ground(a) for a in act.add], [ground(a) for a in act.delete]


@dataclass(frozen=True)
class StepRoles:
    """A ground step of the U-TAMP domain read by role."""

    roles: ActionRoles
    obj: str
    support: str
    grasp: tuple[str, str, str] | None
    placement: tuple[str, str] | None


def read_step(name: str, args: tuple[str, ...] | list[str]) -> StepRoles:
    """The roles' objects in a ground step ``(name args...)`` of the U-TAMP domain."""
    roles = ACTIONS.get(name)
    params = _parameters().get(name)
    if roles is None or params is None:
        raise ValueError(f"{name!r} is not an action of the U-TAMP domain")
    if len(args) != len(params):
        raise ValueError(f"({name} {' '.join(args)}): {name} takes {len(params)} arguments")
    value = dict(zip(params, args, strict=True))

    def get(ps):
        return None if ps is None else tuple(value[p] for p in ps)

    placement = get(roles.placement) if roles.placement else (
        IN_SPACE if roles.picks or roles.places else None)
    return StepRoles(roles, value[roles.obj], value[roles.support], get(roles.grasp),
                     placement)


def paper_notation(name: str, args: tuple[str, ...] | list[str]) -> str:
    """``pick-space bblue4 sblue4 ...`` -> ``Pk-s(bblue4,sblue4)``, as the paper writes it."""
    roles = ACTIONS.get(name)
    if roles is None:
        return f"{name}({','.join(args[:2])})"
    r = read_step(name, args)
    return f"{roles.paper}({r.obj},{r.support})"
