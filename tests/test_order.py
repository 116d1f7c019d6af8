"""Operator orders (utamp.search.order): a permutation of the same operators, so
solvability is breadth-first search's and every plan is valid on the task as written (VAL
and the lifted validator); the operators that take away what a goal's operators need
are the ones put last; scenes search with them last, PDDL input without."""

from __future__ import annotations

import numpy as np
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from utamp.search import solve
from utamp.search.ground import ground_actions, strips_task
from utamp.search.order import clobbers_last, goal_clobbers, permuted
from utamp.search.pddl import parse_domain, parse_problem
from utamp.search.solve import solve_task

from .conftest import assert_agrees_with_bfs, assert_plan_valid, sized
from .strategies import bfs, strips_tasks

SETTINGS = settings(max_examples=sized(120), deadline=None,
                    suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much])


def _task(t):
    dom = parse_domain(t.domain)
    return strips_task(ground_actions(dom, parse_problem(t.problem, dom)))


def _ops(g):
    """Each operator as (name, pre, add, del) by fact name: what a permutation keeps."""
    return sorted(
        (g.op_name(o), *(tuple(sorted(g.facts[f] for f in idx[ptr[o]:ptr[o + 1]]))
                         for ptr, idx in ((g.pre_ptr, g.pre_idx), (g.add_ptr, g.add_idx),
                                          (g.del_ptr, g.del_idx))))
        for o in range(g.n_ops))


@SETTINGS
@given(task=strips_tasks(), seed=st.integers(0, 2**31 - 1))
def test_a_permuted_task_has_the_same_operators_and_plans_that_hold(task, seed):
    g = _task(task)
    order = np.random.default_rng(seed).permutation(g.n_ops)
    p = permuted(g, order)
    assert _ops(p) == _ops(g)
    assert [p.op_name(i) for i in range(p.n_ops)] == [g.op_name(o) for o in order]
    solvable, _ = bfs(task)
    for t in (p, clobbers_last(g)):
        for la in (0, 2):
            assert_agrees_with_bfs(task, solve_task(t, lookahead=la), solvable)


@SETTINGS
@given(task=strips_tasks())
def test_the_clobbers_are_exactly_the_operators_deleting_what_a_goal_reacher_needs(task):
    g = _task(task)
    goal = set(g.goal.tolist()) - set(g.init.tolist())

    def facts(ptr, idx, o):
        return set(idx[ptr[o]:ptr[o + 1]].tolist())
    reachers = [o for o in range(g.n_ops) if facts(g.add_ptr, g.add_idx, o) & goal]
    needed = set().union(*(facts(g.pre_ptr, g.pre_idx, o) for o in reachers))
    want = [bool(facts(g.del_ptr, g.del_idx, o) & needed) and o not in reachers
            for o in range(g.n_ops)]
    assert goal_clobbers(g).tolist() == want
    out = clobbers_last(g)
    k = out.stats["clobbers_last"]
    assert k == sum(want)
    names = [g.op_name(o) for o in range(g.n_ops)]
    assert ([out.op_name(i) for i in range(out.n_ops - k, out.n_ops)]
            == [n for n, w in zip(names, want, strict=True) if w])


def test_a_blocker_is_parked_off_the_goal_slots_on_sort_clutter(tmp_path):
    """sort-clutter:12 one stage per object: with the goal's clobbers last no stick is
    put into a slot another stick's goal names; without, the first green stick moved
    went into one (sblue10 or sblue1, the first places by id)."""
    from utamp.execution.problem import utamp_task
    from utamp.execution.solve import search_options
    from utamp.scene import open_scene
    scene = open_scene("sort-clutter:12")
    task = utamp_task(scene)
    how = search_options(scene, task.goal_atoms)
    assert how["clobbers_last"]
    goals = {a.strip("()").split()[2]: a.strip("()").split()[3] for a in task.goal_atoms
             if a.startswith("(oc in ")}

    def parked_wrong(res):
        return [s for s in res.steps if s[0] == "place-space" and s[1][1] in goals
                and goals[s[1][1]] != s[1][0]]
    kwargs = {**how, "plain_first": 0.0}
    on = solve(*task.parsed(), time_limit=60, **kwargs)
    off = solve(*task.parsed(), time_limit=60, **{**kwargs, "clobbers_last": False})
    assert on.solved and off.solved
    assert not parked_wrong(on) and parked_wrong(off)
    assert_plan_valid(tmp_path, task.domain, task.problem, on.plan)

