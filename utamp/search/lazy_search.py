"""Lazy greedy best-first search with preferred operators, as Fast Downward runs it.

``lazy_greedy([h], preferred=[h])`` with one shared heuristic: open-list entries are
(parent state, operator) pairs keyed by the parent's h; a successor is built and evaluated
only when popped. Two lists alternate, the regular one and one holding only entries made by
preferred operators; the list with the lower priority counter is popped (ties: regular) and
its counter incremented; every new best h (not the initial state's) lowers the preferred
list's counter by the boost (1000). Within a list, ties on h are first in, first out. No
reopening; successors in operator order (or ``GroundTask.succ_rank``); the goal test happens
when a state is expanded; h = inf is a dead end.

The search runs inside one numba kernel over preallocated arrays. It returns to Python when
an array is full (Python grows it and checks the memory limit), when its step budget is
spent (time limit, progress output), or when the search is over. Nothing per state is a
Python object.

Memory: an open-list entry is 8 bytes (state, operator) in a block of ``BLOCK`` entries;
each (list, key) bucket is a first-in first-out chain of blocks drawn from one pool that
both lists share, and a block emptied by popping goes back to the pool. A registered state
is its packed words, its parent (4 bytes) and its slot in a hash table kept at most 3/4
full; the operator that made a state is found again for the states of the plan alone.
"""

from __future__ import annotations

import sys
import time
from dataclasses import dataclass, field

import numpy as np

from . import heuristic as H
from .compiled import njit
from .shorten import all_set, apply_op, shorten
from .task import GroundTask

# kernel status codes
(RUNNING, SOLVED, EXHAUSTED, NEED_STATES, NEED_TABLE, NEED_ENTRIES, NEED_KEYS, BUDGET,
 NEED_MACROS) = range(9)
# scalar slots
(SC_STATUS, SC_NSTATES, SC_EXPANDED, SC_EVALUATED, SC_GENERATED, SC_DEAD, SC_BEST_H,
 SC_PRIO0, SC_PRIO1, SC_PENDING, SC_GOAL_STATE, SC_NEVENTS, SC_STARTED, SC_STAMP,
 SC_SIZE0, SC_SIZE1, SC_MIN0, SC_MIN1, SC_FREEBLK, SC_NFREEBLK, SC_BLKHW,
 SC_PENDING_H, SC_PENDING_NPREF, SC_MACTOP, SC_LOOKAHEADS, SC_LA_OPS) = range(26)
N_SCALARS = 26
BLOCK = 64       # open-list entries per block
GROWTH = 1.5     # the block pool and the state arrays grow by half
BOOST = 1000
LA_MODE = 1
EMPTY = -1


@njit(cache=True, inline="always")
def _hash(words):
    h = np.uint64(0xCBF29CE484222325)
    for i in range(words.shape[0]):
        h ^= words[i]
        h *= np.uint64(0x100000001B3)
        h ^= h >> np.uint64(29)
    h ^= h >> np.uint64(33)
    h *= np.uint64(0xFF51AFD7ED558CCD)
    h ^= h >> np.uint64(33)
    return h


@njit(cache=True)
def _find_or_insert(states, n, table, cand):
    """Index of ``cand`` in the registry, inserting it (at ``n``) if new: (index, is_new)."""
    mask = np.uint64(table.shape[0] - 1)
    slot = np.int64(_hash(cand) & mask)
    nw = cand.shape[0]
    while True:
        s = table[slot]
        if s == EMPTY:
            table[slot] = n
            states[n, :] = cand
            return n, True
        same = True
        for w in range(nw):
            if states[s, w] != cand[w]:
                same = False
                break
        if same:
            return s, False
        slot = (slot + 1) & np.int64(mask)


@njit(cache=True)
def rehash(states, n, table):
    """Rebuild an (empty, larger) hash table over the first ``n`` registered states."""
    mask = np.uint64(table.shape[0] - 1)
    for s in range(n):
        slot = np.int64(_hash(states[s]) & mask)
        while table[slot] != EMPTY:
            slot = (slot + 1) & np.int64(mask)
        table[slot] = s


@njit(cache=True)
def _pop(L, sc, head_blk, head_pos, tail_blk, tail_pos, blk, blk_next):
    key = sc[SC_MIN0 + L]
    while head_blk[L, key] == EMPTY:
        key += 1
    sc[SC_MIN0 + L] = key
    b = head_blk[L, key]
    p = head_pos[L, key]
    state, op = blk[b, p, 0], blk[b, p, 1]
    p += 1
    done = b == tail_blk[L, key] and p == tail_pos[L, key]
    if done or p == BLOCK:
        if done:
            head_blk[L, key] = EMPTY
            tail_blk[L, key] = EMPTY
        else:
            head_blk[L, key] = blk_next[b]
            head_pos[L, key] = 0
        blk_next[b] = sc[SC_FREEBLK]
        sc[SC_FREEBLK] = b
        sc[SC_NFREEBLK] += 1
    else:
        head_pos[L, key] = p
    sc[SC_SIZE0 + L] -= 1
    return state, op


@njit(cache=True)
def _successor(parent, op, out, T):
    """``out`` = the packed state ``op`` makes of the packed state ``parent``."""
    out[:] = parent
    _apply(out, op, T)


@njit(cache=True)
def creating_ops(path, T, out):
    """``out[k]``: the first operator, in successor order, that leads from packed state
    ``path[k]`` to ``path[k + 1]`` (-1: none). Only operators adding a fact the step makes
    true can make it, so those are the candidates (all operators when it makes none)."""
    nw = path.shape[1]
    cand = np.empty(nw, dtype=np.uint64)
    n_ops = T.npre.shape[0]
    for k in range(path.shape[0] - 1):
        parent, child = path[k], path[k + 1]
        f = -1
        for w in range(nw):
            new = child[w] & ~parent[w]
            if new != 0:
                b = 0
                while not (new >> np.uint64(b)) & np.uint64(1):
                    b += 1
                f = w * 64 + b
                break
        lo, hi = (T.addof_ptr[f], T.addof_ptr[f + 1]) if f >= 0 else (0, n_ops)
        best, best_rank = -1, n_ops
        for j in range(lo, hi):
            o = T.addof_idx[j] if f >= 0 else j
            if T.succ_rank[o] >= best_rank or not _applicable(parent, o, T):
                continue
            _successor(parent, o, cand, T)
            same = True
            for w in range(nw):
                if cand[w] != child[w]:
                    same = False
                    break
            if same:
                best, best_rank = o, T.succ_rank[o]
        out[k] = best


@njit(cache=True, inline="always")
def _applicable(words, o, T):
    return all_set(words, T.pre_idx, T.pre_ptr[o], T.pre_ptr[o + 1])


@njit(cache=True, inline="always")
def _apply(words, o, T):
    apply_op(words, o, T.add_ptr, T.add_idx, T.del_ptr, T.del_idx)


@njit(cache=True, inline="always")
def _harm(words, o, T, need):
    """Facts ``o`` deletes that are true in ``words`` and still needed (``need``: the goal,
    and preconditions of relaxed-plan operators not yet applied), ``o``'s own uses aside."""
    harm = 0
    for j in range(T.del_ptr[o], T.del_ptr[o + 1]):
        f = T.del_idx[j]
        if need[f] == 0 or not (words[f >> 6] >> np.uint64(f & 63)) & np.uint64(1):
            continue
        own = 0
        for k in range(T.pre_ptr[o], T.pre_ptr[o + 1]):
            if T.pre_idx[k] == f:
                own = 1
                break
        if need[f] > own:
            harm += 1
    return harm


@njit(cache=True)
def _lookahead(src, cand, nplan, T, S, mac, start, cap, mode):
    """YAHSP's lookahead (Vidal, ICAPS 2004) from the state ``src`` whose evaluation left
    its relaxed plan in ``S.plan_list[:nplan]``: the plan's operators, cheapest first
    (h_add), applied while one is applicable, the one deleting the fewest facts still
    needed first (``mode`` 1; 0: the cheapest); when none is, an applicable operator
    adding a missing precondition of the first such plan operator, again the least
    harmful, is applied instead (a repair). The state reached is left in ``cand``, the
    operators applied in ``mac[start:]`` (at most ``cap``); returns their number."""
    la, plan, opcount, need = S.la_list, S.plan_list, S.opcount, S.la_need
    for i in range(nplan):         # insertion sort by cost, ties by the plan's order
        o = plan[i]
        j = i
        while j > 0 and opcount[2 * la[j - 1] + 1] > opcount[2 * o + 1]:
            la[j] = la[j - 1]
            j -= 1
        la[j] = o
    pre_ptr, pre_idx = T.pre_ptr, T.pre_idx
    addof_ptr, addof_idx = T.addof_ptr, T.addof_idx
    for i in range(nplan):
        o = la[i]
        for j in range(pre_ptr[o], pre_ptr[o + 1]):
            need[pre_idx[j]] += 1
    for i in range(T.goal.shape[0]):
        need[T.goal[i]] += 1
    cand[:] = src
    n = 0
    left = nplan
    while n < cap and left > 0:
        done = -1
        best = 1 << 30
        pick = -1
        for i in range(nplan):
            o = la[i]
            if o >= 0 and _applicable(cand, o, T):
                if mode == 0:
                    pick = i
                    break
                hm = _harm(cand, o, T, need)
                if hm < best:
                    best = hm
                    pick = i
                    if hm == 0:
                        break
        if pick >= 0:
            done = la[pick]
            la[pick] = -1
            left -= 1
            for j in range(pre_ptr[done], pre_ptr[done + 1]):
                need[pre_idx[j]] -= 1
        else:                       # repair: the first plan operator's first missing fact
            for i in range(nplan):
                o = la[i]
                if o < 0:
                    continue
                for j in range(pre_ptr[o], pre_ptr[o + 1]):
                    f = pre_idx[j]
                    if (cand[f >> 6] >> np.uint64(f & 63)) & np.uint64(1):
                        continue
                    for k in range(addof_ptr[f], addof_ptr[f + 1]):
                        a = addof_idx[k]
                        if _applicable(cand, a, T):
                            if mode == 0:
                                done = a
                                break
                            hm = _harm(cand, a, T, need)
                            if hm < best:
                                best = hm
                                done = a
                                if hm == 0:
                                    break
                    if done >= 0:
                        break
                if done >= 0:
                    break
            if done < 0:
                break
        _apply(cand, done, T)
        mac[start + n] = done
        n += 1
    for i in range(nplan):          # need back to zero: the plan's facts and the goal
        o = plan[i]
        for j in range(pre_ptr[o], pre_ptr[o + 1]):
            need[pre_idx[j]] = 0
    for i in range(T.goal.shape[0]):
        need[T.goal[i]] = 0
    return n


@njit(cache=True)
def _record_event(sc, events, h):
    k = sc[SC_NEVENTS]
    if k < events.shape[0]:
        events[k, 0] = h
        events[k, 1] = sc[SC_EXPANDED]
        events[k, 2] = sc[SC_EVALUATED]
        events[k, 3] = sc[SC_GENERATED]
        sc[SC_NEVENTS] = k + 1


@njit(cache=True)
def search_kernel(T, S, heap, kind, use_preferred, init_words, states, table, st_parent,
                  head_blk, head_pos, tail_blk, tail_pos, blk, blk_next, sc, events,
                  budget, cand, st_macro, mac, lookahead, la_mode):
    """Run the lazy search until done, out of room, or ``budget`` expansions; return status.

    ``lookahead`` > 0 (h_FF only): after a state is expanded, the state its relaxed plan
    leads to (:func:`_lookahead`, at most ``lookahead`` times the plan's length in
    operators) is registered with the expanded state as parent and its operators in
    ``mac`` (``st_macro``: where they start, -1 for a one-operator step), evaluated, and
    expanded next unless a dead end. Every other state is expanded as without it, so the
    search stays complete and an exhausted space still proves there is no plan."""
    hcap = head_blk.shape[1]
    sc[SC_NEVENTS] = 0
    steps = 0
    if sc[SC_STARTED] == 0:
        # the initial state: registered and evaluated, then expanded like any other
        if states.shape[0] < 1 or table.shape[0] < 2:
            return NEED_STATES
        s, _ = _find_or_insert(states, 0, table, init_words)
        sc[SC_NSTATES] = 1
        st_parent[s] = -1
        st_macro[s] = -1
        h, npref = H.evaluate(states[s], kind, use_preferred, T, S, heap)
        sc[SC_EVALUATED] += 1
        sc[SC_STARTED] = 1
        if h == H.DEAD_END:
            sc[SC_DEAD] += 1
            return EXHAUSTED
        sc[SC_PENDING] = s
        sc[SC_PENDING_H] = h
        sc[SC_PENDING_NPREF] = npref
    while True:
        s = sc[SC_PENDING]
        if s == EMPTY:
            # ---- phase A: fetch the next entry, build, register, evaluate
            if steps >= budget:
                return BUDGET
            if sc[SC_SIZE0] == 0 and sc[SC_SIZE1] == 0:
                return EXHAUSTED
            n = sc[SC_NSTATES]
            if n >= states.shape[0]:
                return NEED_STATES
            if 4 * (n + 1) > 3 * table.shape[0]:
                return NEED_TABLE
            L = 0
            if sc[SC_SIZE0] == 0 or (sc[SC_SIZE1] > 0 and sc[SC_PRIO1] < sc[SC_PRIO0]):
                L = 1
            sc[SC_PRIO0 + L] += 1
            parent, op = _pop(L, sc, head_blk, head_pos, tail_blk, tail_pos, blk, blk_next)
            _successor(states[parent], op, cand, T)
            s, is_new = _find_or_insert(states, n, table, cand)
            if not is_new:
                continue
            sc[SC_NSTATES] = n + 1
            st_parent[s] = parent
            st_macro[s] = -1
            h, npref = H.evaluate(states[s], kind, use_preferred, T, S, heap)
            sc[SC_EVALUATED] += 1
            if h == H.DEAD_END:
                sc[SC_DEAD] += 1
                continue
            sc[SC_PENDING] = s
            sc[SC_PENDING_H] = h
            sc[SC_PENDING_NPREF] = npref
        # ---- phase B: expand the pending state s (its preferred flags are set in S)
        h = sc[SC_PENDING_H]
        if h >= hcap:
            return NEED_KEYS
        if H.is_goal_state(states[s], T):
            sc[SC_GOAL_STATE] = s
            return SOLVED
        sc[SC_STAMP] += 1
        napp = H.applicable_ops(states[s], T, S, sc[SC_STAMP])
        # worst case: both lists open a new tail block and fill napp entries
        if blk.shape[0] - sc[SC_BLKHW] + sc[SC_NFREEBLK] < 2 * (napp // BLOCK + 2):
            return NEED_ENTRIES
        if sc[SC_BEST_H] < 0 or h < sc[SC_BEST_H]:
            # progress: a new best h boosts the preferred list; the initial state's h is
            # the first value, not an improvement, and earns no boost (as in FD)
            if sc[SC_BEST_H] >= 0:
                sc[SC_PRIO1] -= BOOST
            sc[SC_BEST_H] = h
            _record_event(sc, events, h)
        sc[SC_GENERATED] += napp
        app = S.app
        pref_flag = S.pref_flag
        for i in range(napp):
            o = app[i]
            # push (s, o) at key h on the regular list, and on the preferred one if o is
            # preferred; inlined (a call passing the arrays is slower than the push itself)
            for L in range(2):
                if L == 1 and not pref_flag[o]:
                    break
                b = tail_blk[L, h]
                if b == EMPTY or tail_pos[L, h] == BLOCK:
                    nb = sc[SC_FREEBLK]
                    if nb != EMPTY:
                        sc[SC_FREEBLK] = blk_next[nb]
                        sc[SC_NFREEBLK] -= 1
                    else:
                        nb = sc[SC_BLKHW]
                        sc[SC_BLKHW] = nb + 1
                    blk_next[nb] = EMPTY
                    if b == EMPTY:
                        head_blk[L, h] = nb
                        head_pos[L, h] = 0
                    else:
                        blk_next[b] = nb
                    tail_blk[L, h] = nb
                    tail_pos[L, h] = 0
                    b = nb
                q = tail_pos[L, h]
                blk[b, q, 0] = s
                blk[b, q, 1] = o
                tail_pos[L, h] = q + 1
                sc[SC_SIZE0 + L] += 1
                if h < sc[SC_MIN0 + L]:
                    sc[SC_MIN0 + L] = h
        pl = S.pref_list
        for i in range(sc[SC_PENDING_NPREF]):
            pref_flag[pl[i]] = 0
        sc[SC_EXPANDED] += 1
        sc[SC_PENDING] = EMPTY
        steps += 1
        if lookahead <= 0 or kind != H.H_FF or h == 0:
            continue
        # ---- phase C: the lookahead state of s, expanded next (skipped when full)
        n = sc[SC_NSTATES]
        if n >= states.shape[0] or 4 * (n + 1) > 3 * table.shape[0]:
            continue
        cap = lookahead * h
        top = sc[SC_MACTOP]
        if top + cap + 1 > mac.shape[0]:
            return NEED_MACROS
        k = _lookahead(states[s], cand, h, T, S, mac, top + 1, cap, la_mode)
        if k < 2:                  # one operator: a successor the search has anyway
            continue
        la, is_new = _find_or_insert(states, n, table, cand)
        if not is_new:
            continue
        sc[SC_NSTATES] = n + 1
        st_parent[la] = s
        st_macro[la] = top
        mac[top] = k
        sc[SC_MACTOP] = top + k + 1
        sc[SC_LOOKAHEADS] += 1
        sc[SC_LA_OPS] += k
        h, npref = H.evaluate(states[la], kind, use_preferred, T, S, heap)
        sc[SC_EVALUATED] += 1
        if h == H.DEAD_END:
            sc[SC_DEAD] += 1
            continue
        sc[SC_PENDING] = la
        sc[SC_PENDING_H] = h
        sc[SC_PENDING_NPREF] = npref


# --------------------------------------------------------------------------------------------
# the Python driver: owns the arrays, grows them, keeps time, prints progress


@dataclass
class SearchOutcome:
    status: str                  # "solved" | "unsolvable" | "timeout" | "memory"
    plan: list[int]              # operator ids
    stats: dict = field(default_factory=dict)


class _Arrays:
    """All arrays of one search; growth doubles an array and copies what it held."""

    def __init__(self, n_facts: int, n_ops: int):
        nw = H.state_words(n_facts)
        cap = 1024
        self.states = np.zeros((cap, nw), dtype=np.uint64)
        self.table = np.full(2 * cap, EMPTY, dtype=np.int32)
        self.st_parent = np.zeros(cap, dtype=np.int32)
        self.st_macro = np.zeros(cap, dtype=np.int32)
        self.mac = np.zeros(1 << 12, dtype=np.int32)     # lookahead operators, grown
        hcap = n_ops + 2
        self.head_blk = np.full((2, hcap), EMPTY, dtype=np.int32)
        self.head_pos = np.zeros((2, hcap), dtype=np.int32)
        self.tail_blk = np.full((2, hcap), EMPTY, dtype=np.int32)
        self.tail_pos = np.zeros((2, hcap), dtype=np.int32)
        nblk = max(64, 2 * ((n_ops + 2) // BLOCK + 2))
        self.blk = np.zeros((nblk, BLOCK, 2), dtype=np.int32)
        self.blk_next = np.zeros(nblk, dtype=np.int32)
        self.cand = np.zeros(nw, dtype=np.uint64)

    def nbytes(self) -> int:
        return sum(a.nbytes for a in vars(self).values() if isinstance(a, np.ndarray))

    def open_bytes(self) -> int:
        return self.blk.nbytes + self.blk_next.nbytes + sum(
            getattr(self, n).nbytes for n in ("head_blk", "head_pos", "tail_blk", "tail_pos"))

    def registry_bytes(self) -> int:
        """Bytes of the state registry beyond the packed states themselves."""
        return self.table.nbytes + self.st_parent.nbytes + self.st_macro.nbytes + self.mac.nbytes

    def growth_bytes(self, status: int) -> int:
        """Extra bytes the growth answering ``status`` allocates (checked before it does)."""
        if status == NEED_STATES:
            return int((GROWTH - 1) * (self.states.nbytes + self.st_parent.nbytes
                                       + self.st_macro.nbytes)) + 1
        if status == NEED_TABLE:
            return 2 * self.table.nbytes
        if status == NEED_ENTRIES:
            return int((GROWTH - 1) * (self.blk.nbytes + self.blk_next.nbytes)) + 1
        if status == NEED_MACROS:
            return self.mac.nbytes
        if status == NEED_KEYS:
            return self.open_bytes() - self.blk.nbytes - self.blk_next.nbytes
        return 0

    def grow_states(self) -> None:
        extra = max(1, int(self.states.shape[0] * (GROWTH - 1)))
        self.states = np.concatenate(
            [self.states, np.zeros((extra, self.states.shape[1]), dtype=self.states.dtype)])
        self.st_parent = np.concatenate([self.st_parent, np.zeros(extra, dtype=np.int32)])
        self.st_macro = np.concatenate([self.st_macro, np.zeros(extra, dtype=np.int32)])

    def grow_macros(self) -> None:
        self.mac = np.concatenate([self.mac, np.zeros(self.mac.shape[0], dtype=np.int32)])

    def grow_table(self, n: int) -> None:
        self.table = np.full(2 * self.table.shape[0], EMPTY, dtype=np.int32)
        rehash(self.states, n, self.table)

    def grow_entries(self) -> None:
        n = self.blk.shape[0]
        extra = max(1, int(n * (GROWTH - 1)))
        self.blk = np.concatenate([self.blk, np.zeros((extra, BLOCK, 2), dtype=np.int32)])
        self.blk_next = np.concatenate([self.blk_next, np.zeros(extra, dtype=np.int32)])

    def grow_keys(self, needed: int) -> None:
        cap = self.head_blk.shape[1]
        new = max(2 * cap, needed + 1)
        for name, fill in (("head_blk", EMPTY), ("head_pos", 0), ("tail_blk", EMPTY),
                           ("tail_pos", 0)):
            a = getattr(self, name)
            b = np.full((2, new), fill, dtype=np.int32)
            b[:, :cap] = a
            setattr(self, name, b)


def _stats(sc: np.ndarray, search_s: float, arrays: _Arrays, setup_s: float = 0.0) -> dict:
    return dict(expanded=int(sc[SC_EXPANDED]), evaluated=int(sc[SC_EVALUATED]),
                setup_s=setup_s, best_h=int(sc[SC_BEST_H]),
                generated=int(sc[SC_GENERATED]), dead_ends=int(sc[SC_DEAD]),
                registered=int(sc[SC_NSTATES]), evaluations=int(sc[SC_EVALUATED]),
                search_s=search_s,
                evals_per_s=(sc[SC_EVALUATED] / search_s) if search_s > 0 else 0.0,
                search_bytes=arrays.nbytes(), open_entries=int(sc[SC_SIZE0] + sc[SC_SIZE1]),
                open_bytes=arrays.open_bytes(), registry_bytes=arrays.registry_bytes(),
                state_bytes=arrays.states.nbytes, lookaheads=int(sc[SC_LOOKAHEADS]),
                lookahead_ops=int(sc[SC_LA_OPS]))


def lazy_gbfs(task: GroundTask, heuristic: str = "ff", preferred: bool = True,
              time_limit: float | None = None, memory_limit_mb: float | None = None,
              progress: bool = False, lookahead: int = 0) -> SearchOutcome:
    """Search ``task``; the time and memory limits end it cleanly with that status.

    ``lookahead`` (0: off, Fast Downward's search exactly): YAHSP's lookahead states
    (``search_kernel``), at most that many operators per relaxed-plan operator."""
    spec = H.REGISTRY.get(heuristic)
    if spec is None:
        raise ValueError(f"unknown heuristic {heuristic!r}; choose from {sorted(H.REGISTRY)}")
    t_setup = time.perf_counter()
    kind = spec.code
    use_pref = bool(preferred) and spec.preferred
    T = H.make_kernel_task(task)
    S, heap = H.make_scratch(task)
    A = _Arrays(task.n_facts, task.n_ops)
    sc = np.zeros(N_SCALARS, dtype=np.int64)
    sc[SC_BEST_H] = -1
    sc[SC_PENDING] = EMPTY
    sc[SC_GOAL_STATE] = -1
    sc[SC_FREEBLK] = EMPTY
    for L in (0, 1):
        sc[SC_MIN0 + L] = A.head_blk.shape[1]
    events = np.zeros((256, 4), dtype=np.int64)
    init_words = H.pack_state(task.init, task.n_facts)
    limit_bytes = None if memory_limit_mb is None else memory_limit_mb * 2**20
    t0 = time.perf_counter()
    setup_s = t0 - t_setup  # kernel arrays, dominance pruning: not search time (as in FD)
    budget = 64           # expansions a kernel call, doubled while a call is short
    chunk = budget        # this call's: no more than the time left allows, at the last rate
    while True:
        c0 = time.perf_counter()
        status = search_kernel(T, S, heap, kind, use_pref, init_words, A.states, A.table,
                               A.st_parent, A.head_blk, A.head_pos, A.tail_blk,
                               A.tail_pos, A.blk, A.blk_next, sc, events, chunk, A.cand,
                               A.st_macro, A.mac, lookahead, LA_MODE)
        now = time.perf_counter()
        if progress:
            for k in range(int(sc[SC_NEVENTS])):
                h, ex, ev, _ = (int(x) for x in events[k])
                print(f"[t={now - t0:.3f}s] new best h={h}: expanded {ex}, evaluated {ev}",
                      file=sys.stderr)
        if limit_bytes is not None and A.nbytes() + A.growth_bytes(status) > limit_bytes:
            return SearchOutcome("memory", [], _stats(sc, now - t0, A, setup_s))
        if status == BUDGET:
            if now - c0 < 0.05:
                budget = min(budget * 2, 1 << 20)
            # a call of the full budget can run 0.1 s past the limit: the last call's
            # expansions a second say how many the time left holds
            chunk = budget if time_limit is None or now <= c0 else max(16, min(
                budget, int((time_limit - (now - t_setup)) * chunk / (now - c0)) + 1))
        elif status == NEED_STATES:
            A.grow_states()
        elif status == NEED_TABLE:
            A.grow_table(int(sc[SC_NSTATES]))
        elif status == NEED_ENTRIES:
            A.grow_entries()
        elif status == NEED_MACROS:
            A.grow_macros()
        elif status == NEED_KEYS:
            A.grow_keys(int(sc[SC_PENDING_H]))
            sc[SC_MIN0] = min(sc[SC_MIN0], A.head_blk.shape[1])
            sc[SC_MIN1] = min(sc[SC_MIN1], A.head_blk.shape[1])
        elif status in (SOLVED, EXHAUSTED):
            break
        if time_limit is not None and now - t_setup > time_limit:
            return SearchOutcome("timeout", [], _stats(sc, now - t0, A, setup_s))
        if progress and status == BUDGET and now - t0 > 1.0:
            ev = int(sc[SC_EVALUATED])
            print(f"[t={now - t0:.3f}s] expanded {int(sc[SC_EXPANDED])}, evaluated {ev} "
                  f"({ev / (now - t0):,.0f}/s), best h={int(sc[SC_BEST_H])}",
                  file=sys.stderr)
    elapsed = time.perf_counter() - t0
    stats = _stats(sc, elapsed, A, setup_s)
    if status == EXHAUSTED:
        return SearchOutcome("unsolvable", [], stats)
    path = [int(sc[SC_GOAL_STATE])]
    while A.st_parent[path[-1]] >= 0:
        path.append(int(A.st_parent[path[-1]]))
    path.reverse()
    ops = np.empty(max(len(path) - 1, 0), dtype=np.int32)
    if len(path) > 1:
        creating_ops(A.states[np.array(path)], T, ops)
    plan: list[int] = []
    for k in range(len(path) - 1):
        m = int(A.st_macro[path[k + 1]])
        if m >= 0:         # a lookahead state: its operators were kept
            plan += A.mac[m + 1:m + 1 + A.mac[m]].tolist()
        elif ops[k] < 0:
            raise AssertionError("no operator leads from a plan state to the next")
        else:
            plan.append(int(ops[k]))
    if lookahead > 0 and plan:   # the lookahead's detours, removed
        stats["plan_found"] = len(plan)
        plan = shorten(task, plan)
    return SearchOutcome("solved", plan, stats)


_WARM = {"done": False, "seconds": 0.0}


def warm_up() -> float:
    """Load (or compile) the numba kernels on a two-fact task; seconds spent, once a process.

    Keeps JIT cost out of the search times: ``solve`` reports it as ``jit_s``.
    """
    if _WARM["done"]:
        return 0.0
    from . import compiled
    if compiled.uses_aot("search"):      # built at install: loaded with the module
        _WARM.update(done=True, seconds=compiled.LOAD_S.get("search", 0.0))
        return _WARM["seconds"]
    t0 = time.perf_counter()
    i32 = np.int32
    tiny = GroundTask(facts=["(a)", "(b)"], init=np.array([0], i32), goal=np.array([1], i32),
                      pre_ptr=np.array([0, 1], i32), pre_idx=np.array([0], i32),
                      add_ptr=np.array([0, 1], i32), add_idx=np.array([1], i32),
                      del_ptr=np.array([0, 0], i32), del_idx=np.zeros(0, i32),
                      op_schema=np.zeros(1, i32), op_args=np.zeros((1, 0), i32),
                      schema_names=("go",), objects=())
    from .jit_notice import watch
    with watch("search"):
        lazy_gbfs(tiny, lookahead=1)     # the lookahead's kernels and the plan's shortening
    _WARM["done"] = True
    _WARM["seconds"] = time.perf_counter() - t0
    return _WARM["seconds"]
