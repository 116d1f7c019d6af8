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


@njit(cache=True, inline="always")
def _bit(words, f):
    return (words[f >> 6] >> np.uint64(f & 63)) & np.uint64(1)


@njit(cache=True, inline="always")
def _missing(real, trial, o, add_ptr, add_idx, del_ptr, del_idx):
    """How many of operator ``o``'s add and delete facts ``real`` has and ``trial`` lacks
    (a fact both added and deleted counted once)."""
    m = 0
    for k in range(add_ptr[o], add_ptr[o + 1]):
        f = add_idx[k]
        m += _bit(real, f) & ~_bit(trial, f) & np.uint64(1)
    for k in range(del_ptr[o], del_ptr[o + 1]):
        f = del_idx[k]
        twice = False
        for q in range(add_ptr[o], add_ptr[o + 1]):
            if add_idx[q] == f:
                twice = True
        if not twice:
            m += _bit(real, f) & ~_bit(trial, f) & np.uint64(1)
    return np.int64(m)


# a trial is followed beside the plan's own state for this many kept steps: detours
# (an object put back, a disc moved there and back) rejoin the plan within a few, and a
# step the plan needs never does, where following costs three times the replay alone
WATCH_STEPS = 8


@njit(cache=True)
def eliminate(init_words, plan, pre_ptr, pre_idx, add_ptr, add_idx, del_ptr, del_idx, goal):
    """Which steps of ``plan`` (operator ids, valid from the packed state ``init_words``)
    to keep: greedy action elimination, until no step can be removed.

    A trial (step i dropped, and each later step no longer applicable) is decided as soon
    as its state holds every fact of the plan's own state at the same point: from there on
    every later step applies to it as well (preconditions are positive facts), the
    superset persists, and the goal the plan reaches holds. ``missing`` counts the facts
    the plan's state has and the trial's lacks, kept up to date from the facts each step
    touches, for the first ``WATCH_STEPS`` steps; a detour of two steps among thousands
    is then dropped in a few steps, where the whole rest of the plan was replayed
    (hanoi:10's first stage: 4,316 steps). After those, the trial is replayed to the end
    and the goal decides, as without the watch."""
    n = plan.shape[0]
    keep = np.ones(n, np.bool_)
    state = init_words.copy()        # the state before step i (kept steps applied)
    trial = np.empty_like(init_words)
    real = np.empty_like(init_words)  # the kept plan's own state, step i applied
    dropped = np.empty(n, np.int64)
    changed = True
    while changed:
        changed = False
        state[:] = init_words
        for i in range(n):
            if not keep[i]:
                continue
            o = plan[i]
            trial[:] = state
            real[:] = state
            apply_op(real, o, add_ptr, add_idx, del_ptr, del_idx)
            missing = _missing(real, trial, o, add_ptr, add_idx, del_ptr, del_idx)
            dropped[0] = i
            nd = 1
            watched = 0                  # steps followed with the plan's own state
            for j in range(i + 1, n):
                if missing == 0:
                    break
                if not keep[j]:
                    continue
                o = plan[j]
                watch = watched < WATCH_STEPS
                if watch:
                    watched += 1
                    missing -= _missing(real, trial, o, add_ptr, add_idx, del_ptr, del_idx)
                    apply_op(real, o, add_ptr, add_idx, del_ptr, del_idx)
                if all_set(trial, pre_idx, pre_ptr[o], pre_ptr[o + 1]):
                    apply_op(trial, o, add_ptr, add_idx, del_ptr, del_idx)
                else:
                    dropped[nd] = j
                    nd += 1
                if watch:
                    missing += _missing(real, trial, o, add_ptr, add_idx, del_ptr, del_idx)
                    if watched == WATCH_STEPS and missing > 0:
                        missing = -1             # not followed further: the goal decides
            if missing == 0 or all_set(trial, goal, 0, goal.shape[0]):
                for k in range(nd):
                    keep[dropped[k]] = False
                changed = True
                continue      # step i is gone: the state before the next step is this one
            apply_op(state, plan[i], add_ptr, add_idx, del_ptr, del_idx)
    return keep
