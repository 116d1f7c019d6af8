"""Plans made shorter after the search: greedy action elimination.

A search with lookahead (``lazy_search``, YAHSP's lookahead states) reaches the goal in far
fewer evaluations but walks detours: an object picked up and put back, a box moved twice.
Greedy action elimination (Fink & Yang, 1992; as used by Nakhost & Müller, "Action
elimination and plan neighborhood graph search", ICAPS 2009) removes them: for each step
in turn, drop it and every later step that is then no longer applicable; keep the
shorter plan if it still reaches the goal. The result is a valid plan of the same task,
never longer, in which no single step can be removed this way.
"""

from __future__ import annotations

import numpy as np

from .compiled import njit
from .task import GroundTask


def shorten(task: GroundTask, plan: list[int]) -> list[int]:
    """``plan`` (operator ids of ``task``, valid from its initial state) without the steps
    greedy action elimination removes."""
    if not plan:
        return plan
    from .heuristic import pack_state
    keep = eliminate(pack_state(task.init, task.n_facts), np.asarray(plan, dtype=np.int32),
                     *(np.ascontiguousarray(a, dtype=np.int32) for a in (
                         task.pre_ptr, task.pre_idx, task.add_ptr, task.add_idx,
                         task.del_ptr, task.del_idx, task.goal)))
    return [o for o, k in zip(plan, keep.tolist(), strict=True) if k]


@njit(cache=True, inline="always")
def all_set(words, idx, lo, hi):
    """Are the facts ``idx[lo:hi]`` all set in the packed state ``words``?"""
    for k in range(lo, hi):
        f = idx[k]
        if not (words[f >> 6] >> np.uint64(f & 63)) & np.uint64(1):
            return False
    return True


@njit(cache=True, inline="always")
def apply_op(words, o, add_ptr, add_idx, del_ptr, del_idx):
    """Operator ``o``'s deletes, then its adds, on the packed state ``words``."""
    for k in range(del_ptr[o], del_ptr[o + 1]):
        f = del_idx[k]
        words[f >> 6] &= ~(np.uint64(1) << np.uint64(f & 63))
    for k in range(add_ptr[o], add_ptr[o + 1]):
        f = add_idx[k]
        words[f >> 6] |= np.uint64(1) << np.uint64(f & 63)


@njit(cache=True)
def eliminate(init_words, plan, pre_ptr, pre_idx, add_ptr, add_idx, del_ptr, del_idx, goal):
    """Which steps of ``plan`` (operator ids, valid from the packed state ``init_words``)
    to keep: greedy action elimination, until no step can be removed."""
    n = plan.shape[0]
    keep = np.ones(n, np.bool_)
    state = init_words.copy()        # the state before step i (kept steps applied)
    trial = np.empty_like(init_words)
    drop = np.zeros(n, np.bool_)
    changed = True
    while changed:
        changed = False
        state[:] = init_words
        for i in range(n):
            if not keep[i]:
                continue
            trial[:] = state
            drop[:] = False
            drop[i] = True
            for j in range(i + 1, n):
                if not keep[j]:
                    continue
                o = plan[j]
                if all_set(trial, pre_idx, pre_ptr[o], pre_ptr[o + 1]):
                    apply_op(trial, o, add_ptr, add_idx, del_ptr, del_idx)
                else:
                    drop[j] = True
            if all_set(trial, goal, 0, goal.shape[0]):
                keep[drop] = False
                changed = True
                continue      # step i is gone: the state before the next step is this one
            apply_op(state, plan[i], add_ptr, add_idx, del_ptr, del_idx)
    return keep
