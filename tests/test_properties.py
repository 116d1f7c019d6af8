"""Property-based tests of grounding, heuristics and search against brute-force semantics."""

from __future__ import annotations

import tempfile
from pathlib import Path

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from utamp.search import solve
from utamp.search.ground import ground
from utamp.search.heuristic import evaluate_facts
from utamp.search.pddl import load

from .conftest import assert_agrees_with_bfs, assert_plan_valid, sized
from .strategies import bfs, goal_holds, relaxed_solvable, strips_tasks

SETTINGS = settings(max_examples=sized(150), deadline=None,
                    suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much])


@pytest.mark.parametrize("encoding", ["fdr", "strips"])
@SETTINGS
@given(task=strips_tasks())
def test_plans_valid_and_unsolvable_agrees_with_bfs(task, encoding):
    solvable, _ = bfs(task)
    assert_agrees_with_bfs(task, solve(task.domain, task.problem, encoding=encoding),
                           solvable)


@SETTINGS
@given(strips_tasks())
def test_no_preferred_and_add_heuristic_agree_on_solvability(task):
    solvable, _ = bfs(task)
    for kw in ({"preferred": False}, {"heuristic": "add"}, {"heuristic": "blind"}):
        res = solve(task.domain, task.problem, **kw)
        assert res.solved == solvable, kw
        if res.solved:
            with tempfile.TemporaryDirectory() as tmp:
                assert_plan_valid(Path(tmp), task.domain, task.problem, res.plan)


def _state_facts(g, state: frozenset) -> list[int]:
    names = {"(" + " ".join([p, *args]) + ")" for p, args in state}
    out = []
    for i, f in enumerate(g.facts):
        if f.startswith("(not "):
            if f[5:-1] not in names:
                out.append(i)
        elif f in names:
            out.append(i)
    return out


@SETTINGS
@given(strips_tasks())
def test_h_zero_at_goal_and_infinite_exactly_when_relaxed_unsolvable(task):
    dom, prob = load(task.domain, task.problem)
    g = ground(dom, prob)
    if g.relaxed_unsolvable:
        assert not relaxed_solvable(task, task.init)
        return
    _, states = bfs(task)
    for s in states[:40]:
        facts = _state_facts(g, s)
        for heuristic in ("ff", "add"):
            h, pref = evaluate_facts(g, facts, heuristic)
            assert (h is None) == (not relaxed_solvable(task, s)), (heuristic, sorted(s))
            if h is not None:
                assert (h == 0) == goal_holds(task, s), (heuristic, h, sorted(s))
                assert (h == 0) == (not pref)


@settings(max_examples=sized(200), deadline=None)
@given(st.lists(st.integers(0, 300), min_size=1, max_size=60))
def test_fd_heap_pops_in_key_order(keys):
    """The h_add queue after FD's switch: libstdc++'s binary heap, by cost alone."""
    import numpy as np

    from utamp.search.heuristic import _std_pop, _std_push
    heap = np.zeros(len(keys), dtype=np.int64)
    n = 0
    for i, k in enumerate(keys):
        n = _std_push(heap, n, (k << 32) | i)
    out = []
    while n:
        top, n = _std_pop(heap, n)
        out.append(int(top) >> 32)
    assert out == sorted(keys)


@settings(max_examples=sized(200), deadline=None)
@given(st.lists(st.integers(0, 40), min_size=1, max_size=60))
def test_switch_to_heap_keeps_each_keys_push_order(keys):
    """FD's BucketQueue hands its entries to the heap sorted by key and, within a key, in
    the order they were pushed (the buckets here are last-in first-out lists)."""
    import numpy as np

    from utamp.search.heuristic import _to_heap
    nb = 64
    bhead = np.full(nb, -1, dtype=np.int32)
    qnext = np.zeros(len(keys), dtype=np.int32)
    qfact = np.arange(len(keys), dtype=np.int32)
    for seq, k in enumerate(keys):
        qnext[seq] = bhead[k]
        bhead[k] = seq
    fh = np.zeros(len(keys), dtype=np.int64)
    n = _to_heap(bhead, qnext, qfact, np.zeros(1, np.int64), 0, fh, max(keys))
    got = [(int(x) >> 32, int(x) & 0xFFFFFFFF) for x in fh[:n]]
    assert got == sorted((k, i) for i, k in enumerate(keys))
    assert (bhead == -1).all()


@settings(max_examples=sized(200), deadline=None)
@given(n=st.integers(0, 300), data=st.data())
def test_a_packed_state_holds_exactly_its_facts(n, data):
    """pack_state: bit f of word f // 64 set for every fact given and for no other, the
    words uint64 and writable (the search copies and edits them), as many as the facts
    need."""
    import numpy as np

    from utamp.search.heuristic import pack_state, state_words
    facts = data.draw(st.sets(st.integers(0, max(n - 1, 0)), max_size=n)) if n else set()
    words = pack_state(np.array(sorted(facts), dtype=np.int32), n)
    assert words.dtype == np.uint64 and words.flags.writeable
    assert words.shape == (state_words(n),)
    got = {w * 64 + b for w in range(words.shape[0]) for b in range(64)
           if (int(words[w]) >> b) & 1}
    assert got == facts


@SETTINGS
@given(strips_tasks(), st.lists(st.integers(0, 10**6), min_size=1, max_size=6))
def test_creating_ops_is_the_first_operator_making_each_step(task, picks):
    """The plan's operators read back from its states (lazy_search.creating_ops): for each
    step of a random walk, the operator of lowest successor rank among those that make
    the step, by a scan of every operator."""
    from utamp.search.heuristic import make_kernel_task, pack_state
    from utamp.search.lazy_search import creating_ops

    g = ground(*load(task.domain, task.problem))
    if g.n_ops == 0:
        return
    T = make_kernel_task(g)

    def apply(facts: set[int], o: int) -> set[int] | None:
        pre, add, dele = (set(idx[ptr[o]:ptr[o + 1]].tolist()) for ptr, idx in (
            (g.pre_ptr, g.pre_idx), (g.add_ptr, g.add_idx), (g.del_ptr, g.del_idx)))
        return (facts - dele) | add if pre <= facts else None

    walk = [set(g.init.tolist())]
    for p in picks:
        nxt = [s for o in range(g.n_ops) if (s := apply(walk[-1], o)) is not None]
        if not nxt:
            break
        walk.append(nxt[p % len(nxt)])
    if len(walk) < 2:
        return
    path = np.stack([pack_state(np.array(sorted(s), dtype=np.int64), g.n_facts) for s in walk])
    got = np.empty(len(walk) - 1, dtype=np.int32)
    creating_ops(path, T, got)
    rank = np.asarray(T.succ_rank)
    for k in range(len(walk) - 1):
        makers = [o for o in range(g.n_ops) if apply(walk[k], o) == walk[k + 1]]
        assert int(got[k]) == min(makers, key=lambda o: rank[o])
