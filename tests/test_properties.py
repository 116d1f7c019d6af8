"""Property-based tests of grounding, heuristics and search against brute-force semantics."""

from __future__ import annotations

import tempfile
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings

from utamp.search import solve
from utamp.search.ground import ground
from utamp.search.heuristic import evaluate_facts
from utamp.search.pddl import load

from .conftest import assert_plan_valid
from .strategies import bfs, goal_holds, relaxed_solvable, strips_tasks

SETTINGS = settings(max_examples=150, deadline=None,
                    suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much])


@pytest.mark.parametrize("encoding", ["fdr", "strips"])
@SETTINGS
@given(task=strips_tasks())
def test_plans_valid_and_unsolvable_agrees_with_bfs(task, encoding):
    solvable, _ = bfs(task)
    res = solve(task.domain, task.problem, encoding=encoding)
    assert res.status == ("solved" if solvable else "unsolvable")
    if res.solved:
        with tempfile.TemporaryDirectory() as tmp:
            assert_plan_valid(Path(tmp), task.domain, task.problem, res.plan)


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
