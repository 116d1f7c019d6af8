"""A goal agenda: the goal reached in stages, each stage a search from where the last one
ended, on the one grounded task (Koehler & Hoffmann, "On reasonable and forced goal
orderings and their use in an agenda-driven planning algorithm", JAIR 12, 2000).

Greedy search on a tower goal (``c1 on c2``, ``c2 on c0``) often puts c1 on c2 first,
since that meets a goal item, then has to take it off again to move c2: plans of 6-8
steps where 4 do. Asked for the lower item first and then for both, each stage's search
meets its items in that order. A stage that fails (a dead end the earlier stage walked
into, or the time) gives the caller None, who then searches for the whole goal at once:
the agenda shortens plans, it never loses one.
"""

from __future__ import annotations

import dataclasses
import time
from collections.abc import Callable

import numpy as np

from .task import GroundTask, select_ops

# which operators a stage may use: (task, the stage's initial state as fact ids, the goal
# atoms the stage adds) -> ascending operator ids, or None for all of them
StageOps = Callable[[GroundTask, np.ndarray, list[str]], "np.ndarray | None"]


def _apply(task: GroundTask, state: set[int], op: int) -> None:
    state.difference_update(task.del_idx[task.del_ptr[op]:task.del_ptr[op + 1]].tolist())
    state.update(task.add_idx[task.add_ptr[op]:task.add_ptr[op + 1]].tolist())


def staged(task: GroundTask, stages: list[list[str]], search, time_limit: float | None,
           stage_ops: StageOps | None = None) -> tuple[list[int], dict] | None:
    """The operators of a plan for ``task`` reaching the goal atoms of ``stages`` (each
    stage's atoms added to the ones before; the last should hold the whole goal), each
    stage searched from the state the one before ended in, and the searches' summed
    statistics. ``search(task, time_limit)`` is one search (a ``SearchOutcome``: status,
    plan as operator ids, stats). None when an atom is not one of the task's facts or a
    stage finds no plan. ``stage_ops``: the operators each stage searches over first (a
    scene's: those that move the objects the stage's items involve,
    utamp.execution.rounds.stage_ops); a stage that finds no plan with them is searched
    again with every operator."""
    index = {f: i for i, f in enumerate(task.facts)}
    if any(a not in index for s in stages for a in s):
        return None
    t0 = time.perf_counter()
    state = set(task.init.tolist())
    goal: list[int] = []
    plan: list[int] = []
    stats: dict = {}

    def run(over: GroundTask, init: np.ndarray, goal: list[int]):
        """One stage's search on ``over`` (the task, or some of its operators), its
        statistics added; None when no time is left."""
        left = None if time_limit is None else time_limit - (time.perf_counter() - t0)
        if left is not None and left <= 0:
            return None
        res = search(dataclasses.replace(over, init=init, goal=np.array(goal, dtype=np.int32),
                                         stats={}), left)
        _add(stats, res.stats)
        return res

    for atoms in stages:
        new = [a for a in dict.fromkeys(atoms) if index[a] not in goal]
        goal += [index[a] for a in atoms if index[a] not in goal]
        init = np.array(sorted(state), dtype=np.int32)
        some = stage_ops(task, init, new) if stage_ops is not None else None
        res = None
        if some is not None and len(some) < task.n_ops:
            stats["stages_on_fewer_ops"] = stats.get("stages_on_fewer_ops", 0) + 1
            res = run(select_ops(task, some), init, goal)
            if res is None:
                return None
            if res.status == "solved":
                res = dataclasses.replace(res, plan=[int(some[o]) for o in res.plan])
            else:
                stats["stages_again"] = stats.get("stages_again", 0) + 1
                res = None
        if res is None:
            res = run(task, init, goal)
        if res is None or res.status != "solved":
            return None
        ops = list(res.plan)
        for op in ops:
            _apply(task, state, op)
        plan += ops
    stats["agenda_stages"] = len(stages)
    stats["evals_per_s"] = (stats.get("evaluated", 0) / stats["search_s"]
                            if stats.get("search_s") else 0.0)
    return plan, stats


def _add(stats: dict, more: dict) -> None:
    """A stage search's statistics added to the agenda's (counts and times summed)."""
    for k, v in more.items():
        if isinstance(v, (int, float)) and k in ("expanded", "evaluated", "generated",
                                                "search_s", "setup_s", "jit_s",
                                                "lookaheads", "lookahead_ops"):
            stats[k] = stats.get(k, 0) + v
        elif k != "evals_per_s":
            stats.setdefault(k, v)
