"""``solve_scene``: a scene in; the paper's method's plan, its TAMP actions and trajectories
out (perception, the PDDL task, the search, then ``solution.plan_solution``)."""

from __future__ import annotations

import sys
import time

from ..domains import vocabulary as V
from ..errors import PDDLError
from ..geometry import Pose, perceive
from ..scene.model import Scene
from ..search import solve
from ..search.solve import IMPROVE_SHARE, PLAIN_MAX_H, PLAIN_S
from .agenda import goal_stages
from .explain import conflicting_items, goal_conflict, projected_conflict, unreachable_goal
from .problem import utamp_task, with_fixed
from .rounds import first_places, movable_objects, places, stage_ops
from .solution import Solution, plan_solution


class GeneratedTaskError(RuntimeError):
    """The PDDL utamp wrote from a scene does not parse: a bug of utamp's (the CLI's exit
    35), never the user's input error."""


# The scene pipeline plans on STRIPS by default although "fdr" searches far less (FD's
# counts; docs/benchmarks.md): measured with 20 pushed runs each (bench/run_sim.py), the
# plans "fdr" finds for dinner-for-two pick a cabbage next to the turnips' cells, and a push
# that leaves a turnip sticking into the cell beside it, which perception (spaces relate by
# centroid) still reads as free, puts a finger into it: 2 of 20 runs reached the goal; the
# "strips" plans reached it on 20 of 20. See docs/sim.md, "Disturbances".
SCENE_ENCODING = "strips"
# operators a lookahead may apply per relaxed-plan operator (its repairs included), when
# the scene's [task] lookahead is on (the default): docs/search.md, "Lookahead"
SCENE_LOOKAHEAD = 2
# at most this long for the proof on fewer objects (explain.projected_conflict)
PROOF_S = 1.0


def search_options(scene: Scene, goal_atoms: tuple[str, ...],
                   encoding: str = SCENE_ENCODING, percept=None) -> dict:
    """How a scene's task is searched (:func:`utamp.search.solve`'s keywords): the
    encoding, the goal agenda of ``[task] agenda``, and with ``[task] lookahead`` (the
    default) the operators that clobber the goal's last (utamp.search.order), the plain
    search for ``PLAIN_S`` (unless the initial h_FF is ``PLAIN_MAX_H`` or more), then the
    lookahead states and, under the default agenda, one stage per object; the plan found
    made shorter in a neighbourhood of up to ``IMPROVE_SHARE`` states a depth for each
    state the search evaluated; each stage searched first over the moves of the objects
    its items involve (``rounds.stage_ops``, the STRIPS encoding; ``percept``: the scene
    as perceived, whose static relations it reads)."""
    on = scene.task.lookahead
    return dict(encoding=encoding, agenda=goal_stages(goal_atoms, scene.task.agenda),
                lookahead=SCENE_LOOKAHEAD if on else 0, plain_first=PLAIN_S if on else 0.0,
                plain_max_h=PLAIN_MAX_H if on else None, clobbers_last=on,
                improve=IMPROVE_SHARE if on else 0.0,
                stage_ops=stage_ops(scene, percept) if on and encoding == "strips" else None,
                items=goal_stages(goal_atoms, "items") if (
                    on and scene.task.agenda == "towers") else None)


def solve_scene(scene: Scene, *, time_limit: float | None = None, samples: int = 50,
                progress: bool = False, goal_atoms: tuple[str, ...] | None = None,
                hand: Pose | None = None, retreat: Pose | None = None,
                known: tuple[str, ...] = (), encoding: str = SCENE_ENCODING,
                held: tuple[str, tuple[str, str, str]] | None = None,
                denied: tuple = ()) -> Solution:
    """Perceive, plan, and turn the plan into TAMP actions and trajectories (``samples``
    per motion). ``goal_atoms``, ``hand``, ``retreat`` and ``known`` continue from an
    executed state: the goal of the first plan, the hand where it is, the pre-pose to back
    off through, the facts perception cannot see (``utamp_task``), and ``held``: the
    object in the hand and its grasp sides; ``denied``: what the arm was found unable to
    do (``utamp.domains.vocabulary.denied`` facts). ``encoding`` is the
    planner's (:func:`utamp.search.solve`); see ``SCENE_ENCODING`` for the default.
    ``time_limit`` counts from the call: perception and the search share it.

    A scene with free tabletop parts is planned in two rounds of places (as PDDLStream's
    incremental algorithm grounds a growing set of values: Garrett et al., ICAPS 2020):
    first with only the free parts nearest the objects (``rounds.FIRST_PLACES``, or one
    per object), which a plan mostly needs a few of; only when that finds no plan (in half
    the limit), with all of them, so that "no plan" still means none with every place. The
    arm's pass and the grounding grow with the places. Within each, the objects the goal
    involves are planned first, the others fixed where they stand (utamp.execution.rounds;
    docs/search.md, "Places and objects in rounds").

    This is the "utamp" method of the run layer's registry (:mod:`utamp.run.methods`),
    where the other methods (the agnostic baseline) are chosen."""
    t0 = time.perf_counter()
    how = dict(samples=samples, progress=progress, goal_atoms=goal_atoms, hand=hand,
               retreat=retreat, known=known, encoding=encoding, held=held, denied=denied)
    first = first_places(scene)
    if first is None:
        return _solve_once(scene, time_limit=time_limit, **how)
    kept, total = places(first), places(scene)
    # the first round may take half the limit; without a limit, its search is the smaller
    out = _solve_once(first, time_limit=None if time_limit is None else time_limit / 2,
                      **how)
    if out.stats.get("refused") == "goal":
        return out                # the goal cannot hold, whatever the places
    if out.solved:
        # the plan's parts are the full scene's, by name and pose: the user's scene it is
        out.scene = scene
        out.stats["table_places"] = f"{kept} of {total}"
        return out
    spent = time.perf_counter() - t0
    if progress:
        print(f"utamp: no plan with {kept} of the {total} tabletop places (those nearest "
              f"the objects; {out.status} in {spent:.2f} s): planning with all of them",
              file=sys.stderr, flush=True)
    if time_limit is not None and time_limit - spent <= 0:
        return out
    again = _solve_once(scene, time_limit=None if time_limit is None else time_limit - spent,
                        **how)
    again.stats.update(table_places=f"{total} of {total}", first_round_s=spent)
    return again


def _solve_once(scene: Scene, *, time_limit: float | None, samples: int, progress: bool,
                goal_atoms: tuple[str, ...] | None, hand: Pose | None,
                retreat: Pose | None, known: tuple[str, ...], encoding: str,
                held: tuple[str, tuple[str, str, str]] | None, denied: tuple) -> Solution:
    """:func:`solve_scene` on the scene's places as they are."""
    t0 = time.perf_counter()
    fresh = goal_atoms is None and held is None
    percept = perceive(scene) if fresh else None
    conflict = goal_conflict(scene, percept) if fresh else ""   # before the arm's pass
    how = (goal_atoms, known, held, tuple(denied))
    # the first round of objects (utamp.execution.rounds): with an arm, its pass asks
    # about the movable objects alone; the whole task is built only if that round fails
    armed = scene.task.kin == "arm" and not conflict
    task = utamp_task(scene, *how, percept=percept, arm_pass=not (conflict or armed))
    movable = movable_objects(scene, task, held[0] if held else None)
    first = None
    if movable is not None:
        first = (utamp_task(scene, *how, percept=task.percept, movable=movable) if armed
                 else with_fixed(task, _objects(scene) - movable))
    elif armed:
        task = utamp_task(scene, *how, percept=task.percept)
    t1 = time.perf_counter()
    refused = conflict or (_out_of_reach(scene, first or task) if fresh else "")
    if refused:       # (the goal's objects are movable: the arm says the same of both)
        out = plan_solution(scene, first or task, None, status="unsolvable")
        out.stats.update(reason=refused, perceive_s=t1 - t0, plan_length=0,
                         refused="goal" if conflict else "arm", **_arm_stats(first or task))
        return out
    if time_limit is not None and t1 - t0 >= time_limit:   # the limit covers perception
        out = plan_solution(scene, task, None, status="timeout")
        out.stats.update(reason="the time limit was reached while perceiving",
                         perceive_s=t1 - t0, plan_length=0)
        return out
    left = None if time_limit is None else time_limit - (t1 - t0)
    if first is not None:
        # the objects the goal involves first, in half the time
        t_r = time.perf_counter()
        res = _search(scene, first, None if left is None else left / 2, progress, fresh,
                      encoding)
        spent = time.perf_counter() - t_r
        n = len(_objects(scene))
        if res.solved or res.stats.get("proved") == "proof":   # the proof is the scene's
            res.stats["objects_round"] = f"{len(movable)} of {n}"
            task = first
        else:
            if progress:
                print(f"utamp: no plan moving {len(movable)} of the {n} objects (those the "
                      f"goal involves; {res.status} in {spent:.2f} s): planning with all "
                      "of them", file=sys.stderr, flush=True)
            if armed:
                task = utamp_task(scene, *how, percept=task.percept)
            spent = time.perf_counter() - t_r
            res = _search(scene, task, None if left is None else left - spent, progress,
                          fresh, encoding)
            res.stats.update(objects_round=f"{n} of {n}", first_objects_s=spent)
    else:
        res = _search(scene, task, left, progress, fresh, encoding)
    t2 = time.perf_counter()
    if res.status == "unsolvable" and res.stats.get("expanded") == 0 and goal_atoms is None:
        why = unreachable_goal(scene, task)       # relaxed-unreachable: say which, and why
        if why:
            res.stats["reason"] = why
    elif res.status in ("unsolvable", "timeout") and "expanded" in res.stats and \
            not res.stats.get("proved"):
        # the space was searched through: which items, said on fewer objects if they
        # show it (milliseconds), else by leaving items out (searches of the whole space)
        exhausted = res.status == "unsolvable" and goal_atoms is None
        why = projected_conflict(scene, task, PROOF_S) if exhausted else ""
        if why:
            res.stats["reason"] = ("every state reachable from the start was searched "
                                   f"({res.stats['expanded']:,} expanded): {why}")
        else:
            together = (conflicting_items(scene, task, res.stats.get("search_s", 0.0))
                        if exhausted else None)
            res.stats["reason"] = _search_ended(res, time_limit, together)
    if res.status == "unsolvable" and not scene.free_tabletop_parts and any(
            map(V.is_on_table, task.goal_atoms)):
        res.stats["reason"] = (res.stats.get("reason", "no plan") + "; a goal puts an "
                               "object on a table, whose only places are where objects "
                               "stood at the start: [scene] free_tabletop_parts = true "
                               "gives it free room")
    elif res.status == "unsolvable" and not scene.free_tabletop_parts and res.stats.get(
            "expanded") and (stacked := _stacked(scene, task)):
        res.stats["reason"] = (res.stats.get("reason", "no plan") + f"; {stacked} stands "
                               "on another box at the start, and the table's only places "
                               "are where objects stood then: [scene] free_tabletop_parts "
                               "= true gives it free room")
    out = plan_solution(scene, task, res.steps if res.solved else None, hand=hand,
                        retreat=retreat, samples=samples, status=res.status, held=held)
    out.stats.update(res.stats, perceive_s=t1 - t0, execution_s=time.perf_counter() - t2,
                     plan_length=len(res.plan), **_arm_stats(task))
    if task.note:
        out.stats["kin_note"] = task.note
    return out


def _search(scene: Scene, task, left: float | None, progress: bool, fresh: bool,
            encoding: str):
    """The search of a scene's task (``search_options``) in ``left`` seconds, with the
    proof on fewer objects when the plain search has not ended; the parse counted in it."""
    # when the plain search has not ended: the goal's items on fewer objects, which
    # proves most impossible tables in milliseconds where their spaces take seconds
    proof = (None if not fresh else lambda: projected_conflict(
        scene, task, PROOF_S if left is None else min(PROOF_S, left / 4)))
    try:
        tp = time.perf_counter()
        dom, prob = task.parsed()        # (the arm's facts as atoms: parsed_task)
        parse_s = time.perf_counter() - tp
        res = solve(dom, prob, time_limit=None if left is None else max(left - parse_s, 0.0),
                    progress=progress, proof=proof,
                    **search_options(scene, task.goal_atoms, encoding, task.percept))
    except PDDLError as exc:      # the task is utamp's text: its error is utamp's bug
        raise GeneratedTaskError(f"the task utamp built for scene {scene.name!r} does not "
                                 f"parse: {exc.message}") from None
    # the parse made before the search is the search's, as when it reads the text
    res.stats["parse_s"] = res.stats.get("parse_s", 0.0) + parse_s
    res.stats["total_s"] = res.stats.get("total_s", 0.0) + parse_s
    return res


def _objects(scene: Scene) -> set[str]:
    return {i.name for i in scene.items if i.kind == "object"}


def _stacked(scene, task) -> str:
    """The objects resting on other objects at the start (they have no place of their own
    on the table), named, or ""."""
    objects = {b.name for b in scene.boxes if b.kind == "object"}
    on = sorted(o for o, s in V.resting(task.percept.facts, objects).items() if s[0] in objects)
    return ", ".join(on[:3]) + (" and others" if len(on) > 3 else "")


def _search_ended(res, time_limit: float | None, together=None) -> str:
    """Why a search ended without a plan, in a sentence: which limit, how far it got;
    ``together``: goal items found unable to hold at once."""
    st = res.stats
    if res.status == "timeout":
        limit = f" ({time_limit:g} s)" if time_limit is not None else ""
        return (f"the time limit{limit} ended the search after {st['expanded']:,} states "
                f"expanded; the closest one still lacked about {st.get('best_h', '?')} "
                "actions (h_FF); a longer --time-limit may find a plan, or none exists")
    if st.get("expanded", 0) == 0:
        return st.get("reason", "no plan")
    searched = f"every state reachable from the start was searched ({st['expanded']:,} expanded)"
    if together and len(together) == 1:
        return f"{searched}: '{together[0].text()}' has no plan even alone"
    if together:
        names = [f"'{g.text()}'" for g in together]
        return (f"{searched}: {', '.join(names[:-1])} and {names[-1]} cannot hold together "
                "(any one of them left out, the rest can)")
    return (f"{searched} and none holds the whole goal: its items cannot all hold at once "
            "from here (each may alone)")


_WHAT_TO_CHANGE = ('move robot_base nearer, give the [robot] a rail, or choose '
                   'model = "none" (the floating hand)')


_WIDER = ('no grasp the task allows fits the gripper: allow more [task] grasps, make it '
          'smaller, or choose model = "none" (the floating hand)')


def _out_of_reach(scene: Scene, task) -> str:
    """Under the arm test, a goal the arm cannot begin or end, said before any search: an
    object to move that no grasp takes where it stands, or a target it cannot be put on
    or in. Empty when there is none."""
    arm = task.arm
    if arm is None:
        return ""
    init = set(task.percept.pddl())          # goal atoms of on/in are perceived facts
    for g in scene.task.goal:
        if g.relation not in ("on", "in"):
            continue
        mine = [a for a in task.goal_atoms if f" {g.subject} " in f" {a.strip('()')} "]
        if mine and all(a in init for a in mine):
            continue                                   # already holds: nothing to do
        if g.subject in arm.stuck:
            why = arm.stuck[g.subject]
            return f"the arm cannot pick {g.subject} where it stands: {why} ({_change(why)})"
        if (g.subject, g.target) in arm.unplaceable and not V.arm_allows(
                arm.facts, g.subject, g.target, place=True):
            why = arm.unplaceable[(g.subject, g.target)]
            return (f"the arm cannot put {g.subject} {g.relation} {g.target}: {why} "
                    f"({_change(why)})")
    return ""


_INTO = ('raise robot_base, allow [task] grasps from above ("on"), make the object '
         'taller, or choose model = "none" (the floating hand)')
_SHORT = ('move robot_base, allow more [task] grasps, or choose model = "none" (the '
          'floating hand)')


def _change(why: str) -> str:
    """What to change in the scene, by the reason the arm gave."""
    if "across its finger parts" in why:
        return _WIDER
    if "beyond the arm's reach" in why:
        return _WHAT_TO_CHANGE
    if " into " in why:                          # a link in the table or a support
        return _INTO
    return _SHORT                                # reached, but not turned so


def _arm_stats(task) -> dict:
    """The task's kinematic test, the reductions by symmetry, and the arm facts' cost."""
    if task.arm is None:
        return {"kin": task.kin, "symmetry": list(task.symmetry)}
    a = task.arm
    return {"kin": task.kin, "symmetry": list(task.symmetry), "arm_facts": len(a.facts),
            "arm_facts_s": a.seconds,
            "arm_poses_asked": a.asked, "arm_poses_computed": a.computed}
