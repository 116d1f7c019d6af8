"""Plans made shorter after the search: plan neighbourhood graph search.

Greedy action elimination (:mod:`utamp.search.shorten`) keeps a subsequence of the plan;
it cannot trade two steps for one other. Plan neighbourhood graph search (Nakhost &
Müller, "Action elimination and plan neighborhood graph search: two algorithms for plan
improvement", ICAPS 2010) can: every state within ``depth`` steps of a state of the plan
is registered (a breadth-first search from all of the plan's states at once), and a
breadth-first search from the initial state over those states and the steps between
them finds the shortest plan among them, which is never longer than the plan (the plan
is one of its paths). On the paper's green-blocks, its 34 steps become 30 at depth 2; on
kitchen:3, 91 become 73 at depth 3 (docs/search.md, "Plan improvement").

The neighbourhood grows as the branching factor to the depth, so :func:`improve` widens
it one step at a time while it stays within a budget of states (and of their bytes),
eliminating steps after each depth, and stops at the first depth foreseen not to fit.
"""

from __future__ import annotations

import time

import numpy as np

from . import heuristic as H
from .compiled import njit
from .lazy_search import EMPTY, _apply, _find_or_insert, _successor
from .shorten import shorten
from .task import GroundTask

OVERFLOW = -1
NOT_FOUND = -2

# the neighbourhood's budget: at most this many states, and at most this many bytes of
# them (a state of kitchen:25 is 5.5 kB), and DEPTHS at most
NEIGHBOURHOOD_STATES = 100_000
NEIGHBOURHOOD_BYTES = 64 << 20
DEPTHS = 4
# room for this many steps between the neighbourhood's states per state (kept for the
# second breadth-first search, which would otherwise generate them again)
EDGES_PER_STATE = 8


@njit(cache=True)
def neighbourhood_plan(init_words, plan, depth, T, S, states, table, dist, parent, pop,
                       queue, first, edge_to, edge_op, out, info):
    """The shortest plan within ``depth`` steps of the states of ``plan`` (operator ids,
    valid from the packed state ``init_words`` to a goal state): its operators in ``out``
    (as long as ``plan``), their number returned, or OVERFLOW when the neighbourhood has
    more states than ``states`` holds or more steps between them than ``edge_to``.
    ``table`` (-1 filled, a power of two at least twice the capacity), ``dist``,
    ``parent``, ``pop``, ``queue`` and ``first`` are work arrays of the states' capacity,
    ``edge_to`` and ``edge_op`` of the steps'; ``info[0]``: the states registered."""
    cap = states.shape[0]
    ecap = edge_to.shape[0]
    cand = init_words.copy()
    n = 0
    tail = 0
    # every state within ``depth`` steps of the plan, breadth first from all its states;
    # the steps out of each state searched from kept (its successors in successor order)
    for k in range(plan.shape[0] + 1):
        if k > 0:
            _apply(cand, plan[k - 1], T)
        if n >= cap:
            return np.int64(OVERFLOW)
        s, new = _find_or_insert(states, n, table, cand)
        if new:
            n += 1
            dist[s] = 0
            queue[tail] = s
            tail += 1
    stamp = np.int64(0)
    for o in range(S.stamp.shape[0]):
        stamp = max(stamp, np.int64(S.stamp[o]))
    stamp += 1
    head = 0
    ne = 0
    while head < tail:
        s = queue[head]
        head += 1
        first[s] = ne
        if dist[s] >= depth:
            continue
        napp = H.applicable_ops(states[s], T, S, stamp)
        stamp += 1
        if ne + napp > ecap:
            info[0] = n
            return np.int64(OVERFLOW)
        for i in range(napp):
            _successor(states[s], S.app[i], cand, T)
            if n >= cap:
                info[0] = n
                return np.int64(OVERFLOW)
            t, new = _find_or_insert(states, n, table, cand)
            if new:
                n += 1
                dist[t] = dist[s] + 1
                queue[tail] = t
                tail += 1
            edge_to[ne] = t
            edge_op[ne] = S.app[i]
            ne += 1
    info[0] = n
    # the shortest path from the initial state (registered first) over those steps; the
    # states were numbered in the order expanded, so state s's steps end where s + 1's begin
    for s in range(n):
        parent[s] = EMPTY
    parent[0] = 0
    queue[0] = 0
    head, tail = 0, 1
    goal = np.int64(EMPTY)
    while head < tail:
        s = queue[head]
        head += 1
        if H.is_goal_state(states[s], T):
            goal = s
            break
        end = first[s + 1] if s + 1 < n else ne
        for e in range(first[s], end):
            t = edge_to[e]
            if parent[t] == EMPTY:
                parent[t] = s
                pop[t] = edge_op[e]
                queue[tail] = t
                tail += 1
    if goal == EMPTY:                 # (the plan's own path is there: not reached)
        return np.int64(NOT_FOUND)
    m = 0
    s = goal
    while s != 0:
        out[m] = pop[s]
        m += 1
        s = parent[s]
    for k in range(m // 2):
        out[k], out[m - 1 - k] = out[m - 1 - k], out[k]
    return np.int64(m)


def improve(task: GroundTask, plan: list[int], max_states: int = NEIGHBOURHOOD_STATES,
            branching: float = 0.0, max_bytes: int = NEIGHBOURHOOD_BYTES,
            depths: int = DEPTHS) -> tuple[list[int], dict]:
    """``plan`` (operator ids, valid from ``task``'s initial state to its goal) made
    shorter: action elimination, then the neighbourhood search at depth 1, 2, ...
    (``depths`` at most), each on the plan the last left and followed by elimination. A
    depth is searched only when its states, foreseen from the growth of the depths before
    (depth 1: the plan's states times ``branching``, if given), fit ``max_states`` and
    ``max_bytes``; it is cut off should it outgrow them. The budget is in states, not
    seconds, so that the plan is the same however loaded the machine. A shorter plan of
    k steps lies within depth k - 1 of the initial state: at depth ``len(plan) - 1`` the
    plan is a shortest one and no deeper search is made. Returns the plan and what was
    done (``improve_depth``: the last depth searched through)."""
    t0 = time.perf_counter()
    stats: dict = dict(improve_from=len(plan), improve_depth=0, improve_depth_s=[],
                       improve_lengths=[], improve_states=[])
    plan = shorten(task, plan)
    nw = H.state_words(task.n_facts)
    per_state = 8 * nw + 4 * 5 + 4 * 2 * EDGES_PER_STATE + 2 * 4    # as _work_arrays makes
    cap = int(max(1, min(max_states, max_bytes // per_state)))
    if len(plan) < 2 or (branching > 0 and len(plan) * branching > cap):
        stats["improve_s"] = time.perf_counter() - t0
        return plan, stats
    T = H.make_kernel_task(task)
    S, _ = H.make_scratch(task)
    init = H.pack_state(task.init, task.n_facts)
    info = np.zeros(1, dtype=np.int64)
    states, table, *work = _work_arrays(cap, nw)
    sizes = stats["improve_states"]
    for depth in range(1, depths + 1):
        if depth >= len(plan):
            break         # depth len - 1 holds every shorter plan: the plan is optimal
        if len(sizes) > 1 and sizes[-1] * sizes[-1] / max(sizes[-2], 1) > cap:
            break         # the next depth foreseen beyond the budget
        td = time.perf_counter()
        table.fill(EMPTY)
        out = np.empty(len(plan), dtype=np.int32)
        m = neighbourhood_plan(init, np.asarray(plan, dtype=np.int32), depth, T, S,
                               states, table, *work, out, info)
        stats["improve_depth_s"].append(round(time.perf_counter() - td, 4))
        sizes.append(int(info[0]))
        if m < 0:
            break
        stats["improve_depth"] = depth
        if m < len(plan):
            plan = shorten(task, out[:m].tolist())
        stats["improve_lengths"].append(len(plan))
    stats["improve_s"] = time.perf_counter() - t0
    return plan, stats


def _work_arrays(cap: int, nw: int) -> tuple[np.ndarray, ...]:
    """The neighbourhood's states, hash table (a power of two, at least twice ``cap``),
    per-state arrays, for ``cap`` states of ``nw`` words, and ``EDGES_PER_STATE`` times
    as many steps."""
    size = 1 << int(np.ceil(np.log2(2 * cap)))
    return (np.empty((cap, nw), dtype=np.uint64), np.empty(size, dtype=np.int32),
            *(np.empty(cap, dtype=np.int32) for _ in range(5)),
            *(np.empty(EDGES_PER_STATE * cap, dtype=np.int32) for _ in range(2)))


__all__ = ["improve", "neighbourhood_plan"]
