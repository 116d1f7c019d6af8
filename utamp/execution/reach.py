"""The arm's feasibility as static facts of the task (``[task] kin = "arm"``, the default
with an arm): before grounding, every pick and place the planner could choose is asked of
the scene's arm (utamp.arm.reach), and only those it can make become ``arm-pick`` /
``arm-place`` facts, which the domain's pick and place actions require in place of the
paper's Kin test. The grounder then never makes the others.

A pick of ``o1`` resting on ``o2`` (its part ``a`` on ``o2``'s part ``b``) with grasp
(palm, finger 1, finger 2) is feasible when the gripper opens across the finger parts and
the arm reaches both the grasp pose and the pre-grasp pose (utamp.geometry.kinematics,
as execution computes them). Where ``o1`` stands at the start, the pose is its perceived
pose; anywhere else, the pose a placement there gives. A place is asked the same of the
placed pose and its pre-place pose. Supports are taken where they stand now: a pick from
or a place onto an object that was moved since is judged at that object's current pose,
and the closed loop's denials handle what this misses (docs/arm.md measures how often).

Both finger orders of each grasp are asked of the arm (a parallel gripper grips alike
turned half round, but the arm's wrist does not), and the task keeps one per pair: the two
leave the same state (the same parts touch the hand), so ``arm-pick`` of the grasp the
task names holds when the arm can pick in either order, and ``arm-place`` when it can place
in both (the hand keeps the order it picked with, which the state does not tell). Which
order a pick is made in is kept (``ArmFacts.orders``); execution makes it so (no jaw
mirror).
"""

from __future__ import annotations

import dataclasses
import time
from dataclasses import dataclass, field

import numpy as np

from ..domains import vocabulary as V
from ..geometry import Percept, Pose, grasp_pose, object_pose_placed
from ..geometry.kinematics import pre_grasp_offset, pre_place_object_pose
from ..geometry.parts import axis
from ..geometry.symmetry import one_per_mirror
from ..scene.model import Scene
from .tamp import in_space_pose, mirror


@dataclass
class ArmFacts:
    facts: list[V.Fact] = field(default_factory=list)
    # per object: why no pick where it stands is feasible (absent when one is)
    stuck: dict[str, str] = field(default_factory=dict)
    # per (object, support): why no place there is feasible (absent when one is)
    unplaceable: dict[tuple[str, str], str] = field(default_factory=dict)
    seconds: float = 0.0
    asked: int = 0
    computed: int = 0
    # picks where the objects stand left out for a link in a box standing beside them,
    # and the objects that keep such picks, having no other
    beside_blocked: int = 0
    beside_kept: list[str] = field(default_factory=list)
    # places left out for a link in a box standing beside the target at the start
    place_beside_blocked: int = 0
    # per arm-pick fact (the finger order the task names): the grasp to make it with
    orders: dict[V.Fact, tuple[str, str, str]] = field(default_factory=dict)
    reused: bool = False          # the checker's facts for the same input, none asked


def mirrored(grasps) -> list[tuple[str, str, str]]:
    """The grasps and their mirrors (palm, finger 2, finger 1): a parallel gripper turned
    half round its approach axis grips alike, so under the arm test both are grasps of the
    task, each asked of the arm."""
    out = list(dict.fromkeys(grasps))
    out += [m for g in out if (m := mirror(g)) not in out]
    return out


def _width(size: np.ndarray, finger: str) -> float:
    return float(size[_AXIS[finger]])


# the box axis each side is orthogonal to
_AXIS = {p: axis(p) for p in V.SIDES}


def arm_facts(scene: Scene, percept: Percept, grasps, placements,
              only: frozenset[str] | None = None) -> ArmFacts:
    """The task's arm facts for ``scene`` as perceived (``percept``), for the task's
    ``grasps`` (mirrors included by the caller) and ``placements``. They depend on
    geometry alone: the same boxes where they were, perceived alike, with the same grasps
    and placements (another goal on the same table, the same scene planned again) give
    the facts the checker kept (``reused``; the last ``KEPT_RESULTS``). ``only``: the
    picks and places of these objects alone (a round of objects, utamp.execution.rounds;
    the others still stand in the arm's way)."""
    from ..arm.reach import PoseChecker
    t0 = time.perf_counter()
    static = [i.box() for i in scene.items if i.kind in ("table", "support")]
    checker = PoseChecker.shared(scene, static)
    geo, sid = _geometry_ids(checker.ids, scene.boxes)
    sig = (tuple((b.name, b.kind, geo[b.name]) for b in scene.boxes), tuple(grasps),
           tuple(placements), frozenset(percept.facts), tuple(sorted(percept.absorbed.items())),
           frozenset(_rooms(scene)), only)
    kept = checker.results.pop(sig, None)
    if kept is None:
        kept = _arm_facts(scene, percept, grasps, placements, checker, geo, sid, t0, only)
        while len(checker.results) >= KEPT_RESULTS:        # the least recently used
            checker.results.pop(next(iter(checker.results)))
        checker.results[sig] = kept
        return kept
    checker.results[sig] = kept
    return dataclasses.replace(kept, facts=list(kept.facts), stuck=dict(kept.stuck),
                               orders=dict(kept.orders),
                               unplaceable=dict(kept.unplaceable),
                               beside_kept=list(kept.beside_kept),
                               seconds=time.perf_counter() - t0, asked=0, computed=0,
                               reused=True)


# the arm facts a checker keeps, per input (a sweep of goals on one table reuses them)
KEPT_RESULTS = 4


def _arm_facts(scene: Scene, percept: Percept, grasps, placements, checker,
               geo: dict[str, int], sid: dict[str, int], t0: float,
               only: frozenset[str] | None = None) -> ArmFacts:
    """:func:`arm_facts` computed (``geo``, ``sid``: :func:`_geometry_ids` of the scene's
    boxes)."""
    from ..arm.reach import Ask, pose_keys
    boxes = {b.name: b for b in scene.boxes}
    asked0, computed0 = checker.asked, checker.computed
    # spaces that only give the hand room (tagged "room": the domain's (room s) keeps
    # Place-space out of them; an object standing in one at the start is a pick above)
    rooms = _rooms(scene)
    # the finger order the task names for each grasp: the first of its pair in ``grasps``
    reps = set(one_per_mirror(grasps))
    named = {g: g if g in reps else mirror(g) for g in grasps}
    opens = checker.opens()
    out = ArmFacts()
    facts = percept.facts
    force = V.force_sides(facts)
    fits = V.fits_on(facts)
    objects = [n for n, b in boxes.items() if b.kind == "object"]
    # where each object stands now: (support, its part, the support's part)
    start = {o1: s for o1, s in V.resting(facts, set(objects)).items() if s[0] in boxes}
    for o1, s in percept.absorbed.items():
        if o1 in objects:
            start[o1] = (s, V.IN, V.IN)

    # every pose asked of the arm in one batch (utamp.arm.reach.check_many), then the
    # facts from the answers: first what to ask, each judgement a pair (its pre-pose, its
    # pose) of asks or, where the gripper is too narrow, the reason
    asks: list[Ask] = []

    def ask(label: str, pose: Pose, pre: Pose, g, size: np.ndarray, twin=None):
        """The asks of one judgement of a box of ``size``: the pre-pose, then the pose
        seeded from it; ``twin``: the mirrored grasp's judgement at the same place (its
        answers seed these, turned half round)."""
        w = _width(size, g[1])
        if w > opens + 1e-9:
            return (f"is {_cm(w)} across its finger parts; the gripper opens to "
                    f"{_cm(opens)}")
        pair = twin if isinstance(twin, tuple) else None
        asks.append(Ask(pre, "pre-" + label, ((pair[0], True),) if pair else ()))
        asks.append(Ask(pose, label, ((len(asks) - 1, False),)
                        + (((pair[1], True),) if pair else ()), len(asks) - 1))
        return (len(asks) - 2, len(asks) - 1)

    # judgements by geometry alone (the boxes' rounded poses and sizes, the parts, the
    # grasp), kept with the checker: a replan, or the same scene again, recomputes only
    # the pairs that moved
    # (each box's rounded position, rotation and size, and its size alone, as small
    # numbers the checker keeps, geo and sid: keys hashed some 20,000 times a table)
    gk = checker.ids.setdefault(("grasps", tuple(grasps)), len(checker.ids))
    memo = checker.memo
    todo: dict = {}                  # memo key -> the judgements' asks, until answered
    steps: list = []                 # what the facts are made from, in order
    for o1 in (objects if only is None else [o for o in objects if o in only]):
        b1 = boxes[o1]
        here = start.get(o1)
        # the hand's pose and pre-grasp pose in the object's frame per grasp (as
        # utamp.geometry.kinematics composes them: a pose is the object's pose times these)
        hold = {g: (grasp_pose(*g, b1.size), pre_grasp_offset(g, b1.size)) for g in grasps}
        # picks where it stands, at its perceived pose
        if here is not None:
            o2, a, b = here
            picks = []
            for g in grasps:
                if here[1] != V.IN and a in g:
                    continue                     # a grasp part on the contact face
                key = ("grasp", geo[o1], g)
                hand, pre = b1.pose @ hold[g][0], b1.pose @ hold[g][1]
                if key not in memo and key not in todo:
                    twin = todo.get(("grasp", geo[o1], mirror(g)))
                    todo[key] = ask("grasp", hand, pre, g, b1.size, twin)
                picks.append((g, key, hand, pre))
            steps.append(("pick", o1, here, picks))
        # places (and picks from there) anywhere it could be put
        for o2, parts in sorted(force.items()):       # one order: IK seeds follow it
            if o2 == o1 or o2 not in boxes or (o2, o1) not in fits and V.IN not in parts:
                continue
            if o2 in rooms:                  # Place-space never puts anything there
                continue
            b2 = boxes[o2]
            # into a space the placement is in/in whatever the task lists (Place-space
            # asks no allowed-placement)
            for a, b in ([V.IN_SPACE] if V.IN in parts else placements):
                if b not in parts:
                    continue
                key = ("place", sid[o1], geo[o2], a, b, gk)
                steps.append(("place", o1, here, (o2, a, b), key))
                if key in memo or key in todo:
                    continue
                target = _placed(b1, b2, a, b)
                # the object at the pre-place pose (into a space: the pre-grasp's hand)
                lifted = None if b == V.IN else pre_place_object_pose(
                    b2.pose, (a, b), b1.size, b2.size)
                per: dict = {}
                for g in grasps:
                    if b != V.IN and a in g:
                        continue
                    hand = target @ hold[g][0]
                    pre = target @ hold[g][1] if lifted is None else lifted @ hold[g][0]
                    twin = per.get(mirror(g), (None, None))
                    place = ask("place", hand, pre, g, b1.size, twin[0])
                    again = place
                    if isinstance(place, tuple):
                        # picked again from there: the pose the place left it at (the
                        # place's own ask), from its pre-grasp pose, asked only when the
                        # place is made
                        mate = twin[1] if isinstance(twin[1], tuple) else None
                        asks.append(Ask(target @ hold[g][1], "pre-grasp",
                                        ((place[1], False),) + (((mate[0], True),)
                                                                if mate else ()), place[1]))
                        again = (len(asks) - 1, place[1])
                    per[g] = (place, again)
                todo[key] = per
    # the boxes standing at the start in the arm's world first: the static check of each
    # pose new to the checker reads their contacts in the same query (checks below)
    checker.beside([boxes[o] for o in objects])
    keys = pose_keys([a.hand for a in asks])
    answers = checker.check_many(asks, keys)

    def verdict(h) -> str:
        if isinstance(h, str):
            return h
        pre, pose = answers[h[0]], answers[h[1]]
        if pre is not None and not pre.ok:
            return pre.reason
        if pre is None or pose is None:
            return "not asked"                   # what it needs was not reached
        return pose.reason

    for key, h in todo.items():
        if key[0] == "grasp":
            memo[key] = verdict(h)
        else:
            res = {}
            for g, (place, again) in h.items():
                why = verdict(place)
                # a place made: its pose and pre-pose with the arm's answers, for the
                # check against the boxes beside it
                made = None if why else tuple(
                    (asks[i].hand, answers[i].q, keys[i])
                    for i in (place[1], place[0]))
                res[g] = (why, "" if why else verdict(again), made)
            memo[key] = res

    # a pick where the object stands on a support, against the boxes standing beside it
    # then: a link in one of them is the state's (the loop's denial) for a pick made
    # later, but the start is known now. An object whose every such pick is blocked so
    # keeps them (the neighbour may be moved first; the loop's denial decides). Objects in
    # spaces are left to the hand-room rule (the spaces at the palm and fingers empty)
    placed: set[tuple[str, str]] = set()
    outcomes: dict = {}              # place judgement key -> _outcomes
    # place judgement key -> per grasp whose place or pre-place enters a box, _entered
    entered: dict = {}
    placed_why: dict[tuple[str, str], str] = {}
    # per support: the boxes near enough to be met placing onto it, those left out of
    # the check (it, what stands on it), its table or itself
    near_of: dict[str, tuple[set[str], frozenset[str], str]] = {}
    objects_xy = np.array([boxes[o].pose.position[:2] for o in objects]).reshape(-1, 2)
    objects_r = np.array([0.5 * float(np.linalg.norm(boxes[o].size)) for o in objects])
    reach_r = float(objects_r.max(initial=0.0))
    # (object, its table or support) -> the places left out: (support, their facts)
    blocked_places: dict[tuple[str, str], list] = {}
    free_places: set[tuple[str, str]] = set()
    above: dict[str, set[str]] = {}                    # support -> what rests on it now
    for o, (s, _, _) in start.items():
        above.setdefault(s, set()).add(o)
    for step in steps:
        if step[0] == "pick":
            _, o1, (o2, a, b), picks = step
            reasons: list[str] = []
            free, blocked = [], []
            for g, key, hand, pre in picks:
                why = memo[key]
                if why:
                    reasons.append(why)
                    continue
                hit = ""
                # (in a space, the hand room the grasp asks for is empty by then)
                for label, pose in (() if a == V.IN else (("pre-grasp", pre),
                                                          ("grasp", hand))):
                    ans = checker.answer(pose)
                    if ans is not None and ans.ok:
                        hit = checker.hits_beside(pose, ans.q, {o1})
                        if hit:
                            hit = f"{label} {hit}"
                            break
                (blocked if hit else free).append(g)
                if hit:
                    reasons.append(hit)
            out.beside_blocked += len(blocked)
            if not free and blocked:
                out.beside_kept.append(o1)
            for g in free or blocked:
                n = named[g]
                fact = V.arm_pick(o1, o2, a, b, n[0], n[1])
                out.facts.append(fact)
                out.orders.setdefault(fact, g)
            if not (free or blocked):        # (its first step: no pick of it made before)
                out.stuck[o1] = _first_reason(reasons)
            continue
        _, o1, here, (o2, a, b), key = step
        judged = memo[key]
        if o2 not in near_of:
            near_of[o2] = (_near(boxes[o2], reach_r, objects, objects_xy, objects_r),
                           frozenset({o2} | above.get(o2, set())),
                           scene.table_of(o2) or o2)
        near, skip, where = near_of[o2]
        near = near - skip - {o1}
        group = (o1, where)
        outs = outcomes.get(key)
        if outs is None:
            outs = outcomes[key] = _outcomes(judged)
        for g, why, again in outs:
            if why:
                placed_why.setdefault((o1, o2), why)
                continue
            placed.add((o1, o2))
            n = named[g]
            made = [V.arm_place(o1, o2, a, b, n[0], n[1])]
            if here != (o2, a, b) and not again:
                fact = V.arm_pick(o1, o2, a, b, n[0], n[1])
                made.append(fact)
                out.orders.setdefault(fact, g)
            # against the boxes standing beside the target at the start (the support and
            # what stands on it aside: it is clear by then; the object itself is not
            # there), in both finger orders
            hit = ""
            if near:
                ents = entered.get(key)
                if ents is None:
                    ents = entered[key] = {h: e for h, (_, _, made) in judged.items()
                                           if made and (e := _entered(checker, made))}
                for h in ((g, mirror(g)) if ents else ()):
                    if h in ents and (hit := _beside_hit(ents[h], skip, o1)):
                        break
            if hit:
                out.place_beside_blocked += 1
                blocked_places.setdefault(group, []).append((o2, made))
                placed_why.setdefault((o1, o2), hit)
                continue
            free_places.add(group)
            out.facts.extend(made)
    # a place is left out for a box beside it only where the object has another place on
    # that table (or support) that is clear: else it keeps them (the box may be gone by
    # then; the loop's denial decides)
    for group, kept in blocked_places.items():
        if group not in free_places:
            for o2, made in kept:
                out.facts.extend(made)
                placed.add((group[0], o2))
    checker.beside_off()
    out.unplaceable = {k: v for k, v in placed_why.items() if k not in placed}
    out.facts = list(dict.fromkeys(out.facts))
    out.seconds = time.perf_counter() - t0
    out.asked = checker.asked - asked0
    out.computed = checker.computed - computed0
    return out


def _rooms(scene: Scene) -> set[str]:
    """The scene's spaces tagged "room" (hand room only: nothing is placed there)."""
    return {i.name for i in scene.items if V.ROOM_TAG in i.tags}


def _geometry_ids(ids: dict, boxes: list) -> tuple[dict[str, int], dict[str, int]]:
    """Per box, the number ``ids`` gives its geometry (position, rotation and size to
    1e-6, as :func:`utamp.arm.reach.box_key`), and the one it gives its size alone; new
    geometries get the next numbers."""
    P = np.round(np.array([b.pose.position for b in boxes]).reshape(-1, 3), 6).tolist()
    R = np.round(np.array([b.pose.rotation for b in boxes]).reshape(-1, 9), 6).tolist()
    S = np.round(np.array([b.size for b in boxes]).reshape(-1, 3), 6).tolist()
    geo, sid = {}, {}
    for b, p, r, s in zip(boxes, P, R, S, strict=True):
        geo[b.name] = ids.setdefault((tuple(p), tuple(r), tuple(s)), len(ids))
        sid[b.name] = ids.setdefault(("size", tuple(s)), len(ids))
    return geo, sid


def _outcomes(judged: dict) -> list[tuple[tuple[str, str, str], str, str]]:
    """Per grasp of a place's judgements: why the place is not the arm's (or ""), and why
    picking it again from there is not. The hand keeps the finger order it picked with,
    and the task's state does not tell the two apart (the same parts touch the hand): a
    place is the arm's only if it can make it in both orders. The same for every object of
    that size put there: made once per judgement."""
    return [(g, why or judged.get(mirror(g), ("",))[0], again)
            for g, (why, again, _made) in judged.items()]


def _entered(checker, made) -> list[tuple[str, dict]]:
    """For a place made with the poses ``made`` ((pose, q, key) of the place, then of the
    pre-place): each pose's label and the boxes standing beside at the start that the arm
    enters there (poses that enter none left out)."""
    out = []
    for label, (pose, q, k) in zip(("place", "pre-place"), made, strict=True):
        got = checker.beside_all(pose, q, k)
        if got:
            out.append((label, got))
    return out


def _beside_hit(entered: list[tuple[str, dict]], skip: frozenset[str], o1: str) -> str:
    """Why a place whose poses enter the boxes ``entered`` (:func:`_entered`) puts the arm
    into one (but those of ``skip`` and the object ``o1`` itself), or "": the first pose
    that does, its deepest box."""
    for label, got in entered:
        boxes = [v for n, v in got.items() if n not in skip and n != o1]
        if boxes:
            return f"{label} {max(boxes)[1]}"
    return ""


def _placed(b1, b2, a: str, b: str) -> Pose:
    """Where a place of ``b1`` onto (or into) ``b2``, its part ``a`` on ``b2``'s ``b``,
    puts it."""
    if b == V.IN:
        return in_space_pose(b2.pose, b2.size, b1.size)
    return object_pose_placed(b2.pose, (a, b), b1.size, b2.size)


# a box standing farther than this (metres, from the placed box's footprint to its own,
# across the table) is not asked of a place beside it: the Panda's hand is some 20 cm
# across the fingers, and with the wrist it reaches some 20 cm back from a side grasp
BESIDE_R = 0.25


def _near(support, r1: float, names: list[str], xy: np.ndarray, radii: np.ndarray
          ) -> set[str]:
    """The boxes of ``names`` (centres ``xy`` across the table, footprints bounded by
    circles of ``radii``) standing within ``BESIDE_R`` of a box of radius ``r1`` put onto
    or into ``support`` (above its centre), the support itself left out."""
    d = np.hypot(*(xy - support.pose.position[:2]).T) - r1 - radii
    return {n for n, close in zip(names, d < BESIDE_R, strict=True)
            if close and n != support.name}


def _cm(m: float) -> str:
    return f"{m * 100:.1f} cm"


def _first_reason(reasons: list[str]) -> str:
    """Of the reasons no grasp works, the one to show: the first grasp's."""
    if not reasons:
        return "no grasp the task allows leaves its finger and palm parts free"
    return reasons[0]


__all__ = ["ArmFacts", "arm_facts", "mirrored"]
