"""Delete-relaxation heuristics (h_add, h_FF) and blind, as numba kernels over flat arrays.

h_add is computed by a Dijkstra-style exploration with per-operator counters of unsatisfied
preconditions, stopping once every goal fact is reached. Each fact remembers the operator that
first reached it at its cheapest cost (its best supporter). h_FF is the number of distinct
operators found walking back from the goals along best supporters (unit costs). Preferred
operators are those relaxed-plan operators whose preconditions all hold in the state.

Tie-breaking follows Fast Downward's exploration order (operators without preconditions
first, then the state's facts in id order; within one cost the most recently queued fact
first), so that relaxed plans and hence expansion counts are comparable with FD's.

Everything here is allocation-free per call: callers pass a :class:`KernelTask` and a
:class:`Scratch` (named tuples of int32 arrays), built once by :func:`make_kernel_task` and
:func:`make_scratch`. :data:`REGISTRY` lists the heuristics the search can run.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from .compiled import njit
from .prune_kernels import same_row
from .registry import H_ADD, H_BLIND, H_FF, HEURISTICS, REGISTRY, HeuristicSpec
from .task import GroundTask, csr_transpose

__all__ = ["DEAD_END", "H_ADD", "H_BLIND", "H_FF", "HEURISTICS", "REGISTRY", "HeuristicSpec",
           "KernelTask", "Scratch", "evaluate", "evaluate_facts", "make_kernel_task",
           "make_scratch"]

DEAD_END = -1


class KernelTask(NamedTuple):
    """The task as the kernels read it: contiguous int32 arrays, by name."""

    pre_ptr: np.ndarray
    pre_idx: np.ndarray
    add_ptr: np.ndarray
    add_idx: np.ndarray
    del_ptr: np.ndarray
    del_idx: np.ndarray
    preof_ptr: np.ndarray     # fact -> operators it is a precondition of
    preof_idx: np.ndarray
    npre: np.ndarray          # preconditions per operator
    nopre: np.ndarray         # operators without preconditions
    goal: np.ndarray
    is_goal: np.ndarray       # per fact
    succ_rank: np.ndarray     # successor order: rank of each op ...
    succ_op: np.ndarray       # ... and op of each rank
    hadd_ptr: np.ndarray      # add effects the relaxation uses (dominated ones dropped)
    hadd_idx: np.ndarray
    addof_ptr: np.ndarray     # fact -> operators adding it (the lookahead's repairs)
    addof_idx: np.ndarray


class Scratch(NamedTuple):
    """Per-evaluation work arrays (int32), reused for every state."""

    fcost: np.ndarray         # per fact: h_add cost, -1 unreached
    reached_by: np.ndarray    # per fact: best supporter, -1 none (or the state)
    marked: np.ndarray        # per fact: visited by the relaxed plan walk
    opcount: np.ndarray       # per op o: [2o] preconditions not yet reached, [2o + 1] 1 +
                              # the sum of their costs (side by side: one cache line read)
    qfact: np.ndarray         # bucket queue entries: fact ...
    pref_flag: np.ndarray     # per op: preferred in this state
    pref_list: np.ndarray
    inplan: np.ndarray        # per op: in the relaxed plan
    plan_list: np.ndarray
    stack: np.ndarray
    stamp: np.ndarray         # applicable_ops: per-op visit stamp ...
    cnt: np.ndarray           # ... and preconditions seen
    app: np.ndarray           # applicable operators, successor order
    qnext: np.ndarray         # ... and next entry in its bucket
    bhead: np.ndarray         # bucket heads
    mode: np.ndarray          # [0]: 0 bucket queue, 1 heap (for the rest of the search)
    la_list: np.ndarray       # lookahead: the relaxed plan's operators by cost, -1 used
    la_need: np.ndarray       # per fact: goal + unused relaxed-plan operators needing it


MAX_SUBSET_PRECONDITIONS = 5


def relaxation_adds(task: GroundTask) -> tuple[np.ndarray, np.ndarray]:
    """The add effects the relaxed exploration uses: dominated unary operators removed.

    A unary operator is one add effect ``e`` of an operator ``o`` with ``pre(o)``. It is
    dominated, and dropped, when an earlier unary operator has the same effect and the same
    preconditions, or when any unary operator reaches ``e`` from a strict subset of
    ``pre(o)`` (looked for only when ``|pre(o)| <= 5``, as the subsets grow as 2^k). With
    unit costs this is the simplification Fast Downward applies before computing h_add and
    h_FF; it never changes h_add, only which supporter wins a tie.
    """
    keep = _undominated(task.pre_ptr.astype(np.int64), task.pre_idx.astype(np.int64),
                        task.add_ptr.astype(np.int64), task.add_idx.astype(np.int64),
                        MAX_SUBSET_PRECONDITIONS)
    u_op = np.repeat(np.arange(task.n_ops), np.diff(task.add_ptr))
    counts = np.bincount(u_op[keep], minlength=task.n_ops)
    ptr = np.zeros(task.n_ops + 1, dtype=np.int32)
    np.cumsum(counts, out=ptr[1:])
    return ptr, task.add_idx[keep]


@njit(cache=True, inline="always")
def _pre_hash(pre_idx, lo, hi, mask_bits):
    """Hash state after the preconditions pre_idx[lo:hi] selected by ``mask_bits``."""
    h = np.uint64(0xCBF29CE484222325)
    for i in range(hi - lo):
        if mask_bits >> i & 1:
            h ^= np.uint64(pre_idx[lo + i] + 1)
            h *= np.uint64(0x100000001B3)
    return h


@njit(cache=True, inline="always")
def _key_hash(h, eff):
    """Hash of (preconditions hashed into ``h`` by :func:`_pre_hash`, effect ``eff``)."""
    h ^= np.uint64(eff + 7)
    h *= np.uint64(0x100000001B3)
    h ^= h >> np.uint64(31)
    return h


@njit(cache=True)
def _undominated(pre_ptr, pre_idx, add_ptr, add_idx, kmax):
    """Per unary operator (an add effect with its operator's preconditions): False when an
    earlier one has the same effect and preconditions, or when any one has the same effect
    and a strict subset of them (looked for when there are at most ``kmax``)."""
    n_ops = pre_ptr.shape[0] - 1
    nu = add_idx.shape[0]
    u_op = np.empty(nu, np.int64)
    for o in range(n_ops):
        for j in range(add_ptr[o], add_ptr[o + 1]):
            u_op[j] = o
    size = 1
    while size < 2 * nu + 2:
        size *= 2
    table = np.full(size, -1, np.int32)  # 4-byte slots: the table is the cache-bound part
    mask = np.uint64(size - 1)
    keep = np.ones(nu, np.bool_)
    full = np.int64(-1)
    # exact keys: the first unary operator of each (preconditions, effect) stays
    hp = np.empty(n_ops, np.uint64)  # each operator's preconditions hashed once
    for o in range(n_ops):
        hp[o] = _pre_hash(pre_idx, pre_ptr[o], pre_ptr[o + 1], full)
    for u in range(nu):
        o = u_op[u]
        slot = np.int64(_key_hash(hp[o], add_idx[u]) & mask)
        while True:
            v = table[slot]
            if v < 0:
                table[slot] = u
                break
            if add_idx[v] == add_idx[u] and same_row(pre_ptr, pre_idx, u_op[v], o):
                keep[u] = False
                break
            slot = (slot + 1) & np.int64(mask)
    # strict subsets of small precondition sets
    for u in range(nu):
        if not keep[u]:
            continue
        o = u_op[u]
        lo, hi = pre_ptr[o], pre_ptr[o + 1]
        k = hi - lo
        if k > kmax or k == 0:
            continue
        for m in range((1 << k) - 1):
            slot = np.int64(_key_hash(_pre_hash(pre_idx, lo, hi, m), add_idx[u]) & mask)
            found = False
            while True:
                v = table[slot]
                if v < 0:
                    break
                if add_idx[v] == add_idx[u] and _is_subset_pick(pre_ptr, pre_idx, u_op[v],
                                                                 lo, hi, m):
                    found = True
                    break
                slot = (slot + 1) & np.int64(mask)
            if found:
                keep[u] = False
                break
    return keep


@njit(cache=True, inline="always")
def _is_subset_pick(pre_ptr, pre_idx, a, lo, hi, m):
    """Are operator ``a``'s preconditions exactly pre_idx[lo:hi] picked by the bits ``m``?"""
    j = pre_ptr[a]
    end = pre_ptr[a + 1]
    for i in range(hi - lo):
        if m >> i & 1:
            if j >= end or pre_idx[j] != pre_idx[lo + i]:
                return False
            j += 1
    return j == end


def make_kernel_task(task: GroundTask) -> KernelTask:
    """The task as named contiguous int32 arrays (numba reads a named tuple of one array
    type field by field as fast as a plain tuple: docs/architecture.md has the figures).
    What depends only on the operators is made once for the same operator arrays (a goal
    agenda's stages share them: sort-clutter:24's 48 stages spent 4 s making it again)."""
    nf = task.n_facts
    ops = (task.pre_ptr, task.pre_idx, task.add_ptr, task.add_idx, task.del_ptr,
           task.del_idx, task.succ_rank)
    base = next((v for k, v in _OPERATOR_ARRAYS
                 if all(a is b for a, b in zip(k, ops, strict=True))), None)
    if base is None:
        preof_ptr, preof_idx = csr_transpose(task.pre_ptr, task.pre_idx, nf)
        npre = np.diff(task.pre_ptr).astype(np.int32)
        rank = (np.arange(task.n_ops) if task.succ_rank is None
                else np.asarray(task.succ_rank))
        succ_op = np.empty(task.n_ops, dtype=np.int64)
        succ_op[rank] = np.arange(task.n_ops)
        hadd_ptr, hadd_idx = relaxation_adds(task)
        addof_ptr, addof_idx = csr_transpose(task.add_ptr, task.add_idx, nf)
        base = tuple(np.ascontiguousarray(a, dtype=np.int32) for a in (
            task.pre_ptr, task.pre_idx, task.add_ptr, task.add_idx, task.del_ptr,
            task.del_idx, preof_ptr, preof_idx, npre, np.flatnonzero(npre == 0), rank,
            succ_op, hadd_ptr, hadd_idx, addof_ptr, addof_idx))
        _OPERATOR_ARRAYS.insert(0, (ops, base))       # (the kernels only read them)
        del _OPERATOR_ARRAYS[_KEPT_OPERATOR_ARRAYS:]
    is_goal = np.zeros(nf, dtype=np.int32)
    is_goal[task.goal] = 1
    return KernelTask(*base[:10], np.ascontiguousarray(task.goal, dtype=np.int32), is_goal,
                      *base[10:])


# the operator arrays of the last tasks made into kernel tasks, and what was made of them:
# kept by identity (the arrays held here, so an id is never reused while kept)
_OPERATOR_ARRAYS: list[tuple[tuple, tuple]] = []
_KEPT_OPERATOR_ARRAYS = 2


def make_scratch(task: GroundTask) -> tuple[Scratch, np.ndarray]:
    """Per-evaluation work arrays (reused for every state) and the heap. The queue's
    entries and the heaps are written before they are read and left unset: they hold one
    entry per add effect (kitchen:25: 13 MB a search, zeroed for each of its 100 stages,
    0.1 s)."""
    nf, no = task.n_facts, task.n_ops
    qcap = nf + len(task.add_idx) + 1
    z, e = np.zeros, np.empty
    scratch = Scratch(z(nf, np.int32), z(nf, np.int32), z(nf, np.int32), z(2 * no, np.int32),
               e(qcap, np.int32), z(no, np.int32), z(no, np.int32),
               z(no, np.int32), z(no, np.int32), z(nf + 1, np.int32), z(no, np.int32),
               z(no, np.int32), z(no + 1, np.int32), e(qcap, np.int32),
               np.full(N_BUCKETS, -1, np.int32), z(2, np.int32), z(no, np.int32),
               z(nf, np.int32))
    return scratch, np.empty((2, qcap), dtype=np.int64)


@njit(cache=True, inline="always")
def has_fact(state, f):
    return (state[f >> 6] >> np.uint64(f & 63)) & np.uint64(1)


@njit(cache=True)
def is_goal_state(state, T):
    goal = T.goal
    for i in range(goal.shape[0]):
        if has_fact(state, goal[i]) == 0:
            return False
    return True


@njit(cache=True)
def _heap_push(heap, n, key):
    i = n
    heap[i] = key
    while i > 0:
        p = (i - 1) >> 1
        if heap[p] <= heap[i]:
            break
        heap[p], heap[i] = heap[i], heap[p]
        i = p
    return n + 1


@njit(cache=True)
def _heap_pop(heap, n):
    top = heap[0]
    n -= 1
    heap[0] = heap[n]
    i = 0
    while True:
        c = 2 * i + 1
        if c >= n:
            break
        if c + 1 < n and heap[c + 1] < heap[c]:
            c += 1
        if heap[i] <= heap[c]:
            break
        heap[i], heap[c] = heap[c], heap[i]
        i = c
    return top, n


@njit(cache=True, inline="always")
def _sift_up(heap, hole, value):
    """libstdc++'s ``__push_heap``: move ``value`` up from ``hole`` (min-heap on bits 32+)."""
    kv = value >> np.int64(32)
    while hole > 0:
        parent = (hole - 1) >> 1
        if (heap[parent] >> np.int64(32)) <= kv:
            break
        heap[hole] = heap[parent]
        hole = parent
    heap[hole] = value


@njit(cache=True)
def _std_push(heap, n, value):
    """``std::push_heap`` of libstdc++ with FD's min-heap order on the key (bits 32+)."""
    _sift_up(heap, n, value)
    return n + 1


@njit(cache=True)
def _std_pop(heap, n):
    """``std::pop_heap`` of libstdc++ (FD's HeapQueue): the top, and the new size."""
    top = heap[0]
    if n > 1:
        length = n - 1
        value = heap[length]
        hole = 0
        second = 0
        while second < (length - 1) // 2:
            second = 2 * (second + 1)
            if (heap[second] >> np.int64(32)) > (heap[second - 1] >> np.int64(32)):
                second -= 1
            heap[hole] = heap[second]
            hole = second
        if (length & 1) == 0 and second == (length - 2) // 2:
            second = 2 * (second + 1)
            heap[hole] = heap[second - 1]
            hole = second - 1
        _sift_up(heap, hole, value)
    return top, n - 1


_SEQ_MASK = np.int64(0xFFFFFFFF)
N_BUCKETS = 4096  # costs below this go to LIFO buckets; rarer larger ones to a heap
SWITCH_KEY = 100  # FD's BucketQueue becomes a heap at a key >= 100 above its pushes so far


@njit(cache=True)
def _to_heap(bhead, qnext, qfact, oh, hn, fh, hi):
    """FD's BucketQueue turned into its HeapQueue: every entry, by key, each key's in the
    order pushed (buckets up to ``hi``, then the overflow heap), as a sorted vector, which
    is already a heap. Empties the buckets; returns the heap's size."""
    n = 0
    for key in range(hi + 1):
        start = n
        e = bhead[key]
        while e != -1:
            fh[n] = (np.int64(key) << np.int64(32)) | np.int64(qfact[e])
            n += 1
            e = qnext[e]
        i, j = start, n - 1
        while i < j:  # the bucket list is last in first; FD's vector is first in first
            fh[i], fh[j] = fh[j], fh[i]
            i += 1
            j -= 1
        bhead[key] = -1
    start = n
    while hn > 0:
        k, hn = _heap_pop(oh, hn)
        c = k >> np.int64(32)
        e = _SEQ_MASK - (k & _SEQ_MASK)
        fh[n] = (c << np.int64(32)) | np.int64(qfact[e])
        n += 1
    i = start
    while i < n:  # equal keys came last in first: reverse each run
        j = i
        while j + 1 < n and (fh[j + 1] >> np.int64(32)) == (fh[i] >> np.int64(32)):
            j += 1
        a, b = i, j
        while a < b:
            fh[a], fh[b] = fh[b], fh[a]
            a += 1
            b -= 1
        i = j + 1
    return n


@njit(cache=True)
def relaxed_exploration(state, T, S, heap):
    """h_add costs of every fact up to the last goal; returns False if a goal is unreachable.

    Hot loop: everything is inlined by hand (a call passing arrays costs reference-count
    updates per array, which dominated an earlier version). A fact is queued when its cost
    strictly improves. The queue is FD's adaptive one: LIFO buckets (costs from
    ``N_BUCKETS`` on in a heap keyed (cost, -sequence), LIFO too) until a key of at least
    ``SWITCH_KEY`` exceeds the number of pushes of this evaluation; from then on, for the
    rest of the search (``S.mode``), a binary heap ordered by cost alone, whose ties
    fall as libstdc++'s ``std::priority_queue`` lets them. The buckets are left empty on
    return, so only the part in use is ever touched.
    """
    nf = T.is_goal.shape[0]
    no = T.npre.shape[0]
    fcost, reached_by, opcount = S.fcost, S.reached_by, S.opcount
    qfact, qnext, bhead, mode = S.qfact, S.qnext, S.bhead, S.mode
    is_goal, npre = T.is_goal, T.npre
    add_ptr, add_idx = T.hadd_ptr, T.hadd_idx
    preof_ptr, preof_idx = T.preof_ptr, T.preof_idx
    nopre = T.nopre
    oh, fh = heap[0], heap[1]
    for f in range(nf):
        fcost[f] = -1
        reached_by[f] = -1
    for o in range(no):
        opcount[2 * o] = npre[o]
        opcount[2 * o + 1] = 1
    nb = bhead.shape[0]
    hn = 0      # overflow heap (bucket mode)
    fn = 0      # FD's heap (heap mode)
    seq = 0
    hi = 0
    cur = 0
    npush = 0
    # operators without preconditions fire first (FD's order), then the state's facts;
    # i < len(nopre) walks the former, the rest of the loop the latter
    for i in range(nopre.shape[0] + nf):
        if i < nopre.shape[0]:
            o = nopre[i]
            c = 1
            k0, k1 = add_ptr[o], add_ptr[o + 1]
        else:
            f = i - nopre.shape[0]
            if not ((state[f >> 6] >> np.uint64(f & 63)) & np.uint64(1)):
                continue
            o = -1
            c = 0
            k0, k1 = 0, 1
        for k in range(k0, k1):
            a = add_idx[k] if o >= 0 else f
            if fcost[a] == -1 or fcost[a] > c:
                fcost[a] = c
                reached_by[a] = o
                if mode[0] == 0:
                    qfact[seq] = a
                    qnext[seq] = bhead[c]
                    bhead[c] = seq
                    seq += 1
                    if c > hi:
                        hi = c
                else:
                    fn = _std_push(fh, fn, (np.int64(c) << np.int64(32)) | np.int64(a))
                npush += 1
    unsolved = T.goal.shape[0]
    solved = unsolved == 0
    while not solved:
        if mode[0] == 0:
            while cur <= hi and bhead[cur] == -1:
                cur += 1
            if cur <= hi:
                e = bhead[cur]
                bhead[cur] = qnext[e]
                d = np.int32(cur)
            elif hn > 0:
                key, hn = _heap_pop(oh, hn)
                d = np.int32(key >> np.int64(32))
                e = np.int32(_SEQ_MASK - (key & _SEQ_MASK))
            else:
                break
            f = qfact[e]
        else:
            if fn == 0:
                break
            top, fn = _std_pop(fh, fn)
            d = np.int32(top >> np.int64(32))
            f = np.int32(top & _SEQ_MASK)
        if fcost[f] < d:
            continue
        if is_goal[f]:
            unsolved -= 1
            if unsolved == 0:
                solved = True
                break
        for j in range(preof_ptr[f], preof_ptr[f + 1]):
            o = preof_idx[j]
            opcount[2 * o + 1] += d
            opcount[2 * o] -= 1
            if opcount[2 * o] == 0:
                c = opcount[2 * o + 1]
                for k in range(add_ptr[o], add_ptr[o + 1]):
                    a = add_idx[k]
                    if fcost[a] == -1 or fcost[a] > c:
                        fcost[a] = c
                        reached_by[a] = o
                        if mode[0] == 0 and c >= SWITCH_KEY and c > npush:
                            fn = _to_heap(bhead, qnext, qfact, oh, hn, fh, hi)
                            hn = 0
                            hi = 0
                            cur = 0
                            mode[0] = 1
                        if mode[0] == 0:
                            qfact[seq] = a
                            if c < nb:
                                qnext[seq] = bhead[c]
                                bhead[c] = seq
                                if c > hi:
                                    hi = c
                            else:
                                key = ((np.int64(c) << np.int64(32))
                                       | (_SEQ_MASK - np.int64(seq)))
                                hn = _heap_push(oh, hn, key)
                            seq += 1
                        else:
                            fn = _std_push(fh, fn, (np.int64(c) << np.int64(32)) | np.int64(a))
                        npush += 1
    if mode[0] == 0:
        for b in range(cur, hi + 1):
            bhead[b] = -1
    return solved


@njit(cache=True)
def mark_relaxed_plan(state, T, S):
    """Walk back from the goals along best supporters: (relaxed plan size, #preferred).

    Preferred operators land in ``S.pref_list`` and are flagged in ``S.pref_flag``.
    """
    goal = T.goal
    pre_ptr, pre_idx = T.pre_ptr, T.pre_idx
    marked, reached_by = S.marked, S.reached_by
    inplan, plan_list, stack = S.inplan, S.plan_list, S.stack
    pref_flag, pref_list = S.pref_flag, S.pref_list
    nf = marked.shape[0]
    for f in range(nf):
        marked[f] = 0
    nplan = 0
    npref = 0
    for gi in range(goal.shape[0]):
        sp = 0
        g = goal[gi]
        if marked[g]:
            continue
        marked[g] = 1
        stack[sp] = g
        sp += 1
        while sp > 0:
            sp -= 1
            f = stack[sp]
            o = reached_by[f]
            if o < 0:
                continue
            preferred = True
            for j in range(pre_ptr[o], pre_ptr[o + 1]):
                p = pre_idx[j]
                if reached_by[p] >= 0:
                    preferred = False
                if not marked[p]:
                    marked[p] = 1
                    stack[sp] = p
                    sp += 1
            if not inplan[o]:
                inplan[o] = 1
                plan_list[nplan] = o
                nplan += 1
                if preferred:
                    pref_flag[o] = 1
                    pref_list[npref] = o
                    npref += 1
    for i in range(nplan):
        inplan[plan_list[i]] = 0
    return nplan, npref


@njit(cache=True)
def evaluate(state, kind, want_preferred, T, S, heap):
    """(h, #preferred) for ``state``; h == DEAD_END when the relaxed goal is unreachable."""
    if kind == H_BLIND:
        return (0 if is_goal_state(state, T) else 1), 0
    if not relaxed_exploration(state, T, S, heap):
        return DEAD_END, 0
    if kind == H_ADD:
        h = 0
        goal = T.goal
        for i in range(goal.shape[0]):
            h += S.fcost[goal[i]]
        npref = 0
        if want_preferred:
            _, npref = mark_relaxed_plan(state, T, S)
        return h, npref
    nplan, npref = mark_relaxed_plan(state, T, S)
    if not want_preferred:
        pf, pl = S.pref_flag, S.pref_list
        for i in range(npref):
            pf[pl[i]] = 0
        npref = 0
    return nplan, npref


@njit(cache=True)
def applicable_ops(state, T, S, stamp_value):
    """Applicable operators of ``state`` in successor order (ascending ``succ_rank``, by
    default the operator id), into ``S.app``; returns their number."""
    preof_ptr, preof_idx, npre = T.preof_ptr, T.preof_idx, T.npre
    stamp, cnt, app = S.stamp, S.cnt, S.app
    nopre = T.nopre
    n = 0
    for i in range(nopre.shape[0]):
        app[n] = nopre[i]
        n += 1
    nw = state.shape[0]
    for w in range(nw):
        word = state[w]
        while word != 0:
            low = word & (~word + np.uint64(1))
            b = 0
            t = low
            while t > np.uint64(1):
                t >>= np.uint64(1)
                b += 1
            word ^= low
            f = w * 64 + b
            for j in range(preof_ptr[f], preof_ptr[f + 1]):
                o = preof_idx[j]
                if stamp[o] != stamp_value:
                    stamp[o] = stamp_value
                    cnt[o] = 0
                cnt[o] += 1
                if cnt[o] == npre[o]:
                    app[n] = o
                    n += 1
    rank, succ_op = T.succ_rank, T.succ_op
    for i in range(n):
        app[i] = rank[app[i]]
    app[:n].sort()
    for i in range(n):
        app[i] = succ_op[app[i]]
    return n


def state_words(n_facts: int) -> int:
    return max(1, (n_facts + 63) // 64)


def pack_state(facts: np.ndarray, n_facts: int) -> np.ndarray:
    """Fact ids -> packed uint64 bit vector."""
    bits = np.zeros(state_words(n_facts) * 64, dtype=np.uint8)
    bits[np.asarray(facts, dtype=np.int64)] = 1
    # bit f of word f // 64 (little-endian bytes: bit k of byte k // 8 of the word)
    return np.packbits(bits, bitorder="little").view("<u8").astype(np.uint64)


def evaluate_facts(task: GroundTask, facts, heuristic: str = "ff") -> tuple[int | None, list[int]]:
    """Convenience for tests and users: h of the state made of ``facts`` and preferred ops."""
    T = make_kernel_task(task)
    S, heap = make_scratch(task)
    h, npref = evaluate(pack_state(np.asarray(facts), task.n_facts), HEURISTICS[heuristic],
                        True, T, S, heap)
    pref = sorted(int(o) for o in S.pref_list[:npref])
    return (None if h == DEAD_END else int(h)), pref
