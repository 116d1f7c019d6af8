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

import numpy as np

from .task import GroundTask


def _apply(task: GroundTask, state: set[int], op: int) -> None:
    state.difference_update(task.del_idx[task.del_ptr[op]:task.del_ptr[op + 1]].tolist())
    state.update(task.add_idx[task.add_ptr[op]:task.add_ptr[op + 1]].tolist())


def staged(task: GroundTask, stages: list[list[str]], search, time_limit: float | None
           ) -> tuple[list[int], dict] | None:
    """The operators of a plan for ``task`` reaching the goal atoms of ``stages`` (each
    stage's atoms added to the ones before; the last should hold the whole goal), each
    stage searched from the state the one before ended in, and the searches' summed
    statistics. ``search(task, time_limit)`` is one search (a ``SearchOutcome``: status,
    plan as operator ids, stats). None when an atom is not one of the task's facts or a
    stage finds no plan."""
    index = {f: i for i, f in enumerate(task.facts)}
    if any(a not in index for s in stages for a in s):
        return None
    t0 = time.perf_counter()
    state = set(task.init.tolist())
    goal: list[int] = []
    plan: list[int] = []
    stats: dict = {}
    for atoms in stages:
        goal += [index[a] for a in atoms if index[a] not in goal]
        sub = dataclasses.replace(task, init=np.array(sorted(state), dtype=np.int32),
                                  goal=np.array(goal, dtype=np.int32), stats={})
        left = None if time_limit is None else time_limit - (time.perf_counter() - t0)
        if left is not None and left <= 0:
            return None
        res = search(sub, left)
        if res.status != "solved":
            return None
        ops = list(res.plan)
        for k, v in res.stats.items():
            if isinstance(v, (int, float)) and k in ("expanded", "evaluated", "generated",
                                                    "search_s", "setup_s", "jit_s",
                                                    "lookaheads", "lookahead_ops"):
                stats[k] = stats.get(k, 0) + v
            elif k != "evals_per_s":
                stats.setdefault(k, v)
        for op in ops:
            _apply(task, state, op)
        plan += ops
    stats["agenda_stages"] = len(stages)
    stats["evals_per_s"] = (stats.get("evaluated", 0) / stats["search_s"]
                            if stats.get("search_s") else 0.0)
    return plan, stats
