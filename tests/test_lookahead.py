"""The search's lookahead states and the plan's shortening (utamp.search.lazy_search,
utamp.search.shorten): plans valid (VAL and the lifted validator), solvability as
breadth-first search says (an exhausted space still proves there is no plan), the
shortened plan a valid subsequence no step of which greedy elimination removes again,
and on a scene family the lookahead's plan executes."""

from __future__ import annotations

import random

import numpy as np
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from utamp.search import solve
from utamp.search.ground import ground_actions, strips_task
from utamp.search.heuristic import pack_state
from utamp.search.lazy_search import lazy_gbfs
from utamp.search.pddl import parse_domain, parse_problem
from utamp.search.shorten import eliminate, shorten

from .conftest import assert_agrees_with_bfs, assert_plan_valid, sized
from .strategies import bfs, strips_tasks

SETTINGS = settings(max_examples=sized(150), deadline=None,
                    suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much])


def _task(t):
    dom = parse_domain(t.domain)
    return strips_task(ground_actions(dom, parse_problem(t.problem, dom)))


def _replay(g, plan) -> bool:
    """Does ``plan`` (operator ids) run from the initial state to the goal?"""
    state = set(g.init.tolist())
    for o in plan:
        if not set(g.pre_idx[g.pre_ptr[o]:g.pre_ptr[o + 1]].tolist()) <= state:
            return False
        state -= set(g.del_idx[g.del_ptr[o]:g.del_ptr[o + 1]].tolist())
        state |= set(g.add_idx[g.add_ptr[o]:g.add_ptr[o + 1]].tolist())
    return set(g.goal.tolist()) <= state


@SETTINGS
@given(task=strips_tasks())
def test_lookahead_plans_valid_and_unsolvable_agrees_with_bfs(task):
    solvable, _ = bfs(task)
    for la in (1, 2):
        res = solve(task.domain, task.problem, encoding="strips", lookahead=la)
        assert_agrees_with_bfs(task, res, solvable)


@SETTINGS
@given(task=strips_tasks())
def test_shortened_plan_is_a_valid_subsequence_that_cannot_shrink_again(task):
    g = _task(task)
    if g.relaxed_unsolvable:
        return
    out = lazy_gbfs(g, lookahead=2)
    if out.status != "solved":
        return
    found = out.stats.get("plan_found", len(out.plan))
    assert len(out.plan) <= found
    assert _replay(g, out.plan)
    assert shorten(g, out.plan) == out.plan       # a fixpoint: no step removable


def _eliminate_by_replay(g, plan, goal) -> list[bool]:
    """Greedy action elimination as it is defined: each trial replays the whole rest of
    the plan (the reference for the kernel, which decides a trial early)."""
    def pre(o): return set(g.pre_idx[g.pre_ptr[o]:g.pre_ptr[o + 1]].tolist())
    def run(s, o): return (s - set(g.del_idx[g.del_ptr[o]:g.del_ptr[o + 1]].tolist())) | \
        set(g.add_idx[g.add_ptr[o]:g.add_ptr[o + 1]].tolist())
    keep = [True] * len(plan)
    changed = True
    while changed:
        changed = False
        state = set(g.init.tolist())
        for i, o in enumerate(plan):
            if not keep[i]:
                continue
            trial, drop = set(state), [i]
            for j in range(i + 1, len(plan)):
                if keep[j]:
                    if pre(plan[j]) <= trial:
                        trial = run(trial, plan[j])
                    else:
                        drop.append(j)
            if goal <= trial:
                for j in drop:
                    keep[j] = False
                changed = True
                continue
            state = run(state, o)
    return keep


@SETTINGS
@given(task=strips_tasks(), seed=st.integers(0, 2**31), length=st.integers(0, 40))
def test_elimination_decides_each_trial_as_a_replay_would(task, seed, length):
    """The kernel's early decision (the trial's state a superset of the plan's) keeps
    exactly the steps the full replay keeps, on random walks with detours and a goal
    drawn from the walk's last state."""
    g = _task(task)
    rng = random.Random(seed)
    state, plan = set(g.init.tolist()), []
    for _ in range(length):
        ok = [o for o in range(g.n_ops)
              if set(g.pre_idx[g.pre_ptr[o]:g.pre_ptr[o + 1]].tolist()) <= state]
        if not ok:
            break
        o = rng.choice(ok)
        plan.append(o)
        state = (state - set(g.del_idx[g.del_ptr[o]:g.del_ptr[o + 1]].tolist())) | \
            set(g.add_idx[g.add_ptr[o]:g.add_ptr[o + 1]].tolist())
    goal = {f for f in sorted(state) if rng.random() < 0.3}
    arrays = (np.ascontiguousarray(a, dtype=np.int32) for a in (
        g.pre_ptr, g.pre_idx, g.add_ptr, g.add_idx, g.del_ptr, g.del_idx))
    keep = eliminate(pack_state(g.init, g.n_facts), np.asarray(plan, dtype=np.int32),
                     *arrays, np.array(sorted(goal), dtype=np.int32))
    assert keep.tolist() == _eliminate_by_replay(g, plan, goal)


def test_elimination_removes_a_detour():
    """A pick-and-put-back detour in a hand-made plan is removed, the rest kept."""
    domain = """(define (domain d) (:requirements :strips)
      (:predicates (home) (held) (free) (done))
      (:action take :parameters () :precondition (and (free) (home))
         :effect (and (held) (not (free)) (not (home))))
      (:action back :parameters () :precondition (held)
         :effect (and (free) (home) (not (held))))
      (:action finish :parameters () :precondition (free) :effect (done)))"""
    problem = """(define (problem p) (:domain d)
      (:init (free) (home)) (:goal (done)))"""
    dom = parse_domain(domain)
    g = strips_task(ground_actions(dom, parse_problem(problem, dom)))
    names = [g.op_step(o)[0] for o in range(g.n_ops)]
    take, back, finish = (names.index(n) for n in ("take", "back", "finish"))
    assert shorten(g, [take, back, finish]) == [finish]
    assert shorten(g, [finish]) == [finish]
    assert shorten(g, []) == []


def test_lookahead_plans_a_kitchen_the_plain_search_cannot_in_a_minute(tmp_path):
    """kitchen:8 (32 objects): the plain search of the whole goal ran out of 60 s here;
    with the lookahead it plans in tens of expansions, and the simulator executes it."""
    from utamp.execution import solve_scene
    from utamp.run import execute
    from utamp.scene import open_scene
    scene = open_scene("kitchen:8")
    sol = solve_scene(scene, time_limit=60)
    assert sol.solved and sol.stats["lookaheads"] > 0
    assert sol.stats["expanded"] < 1000
    assert_plan_valid(tmp_path, sol.task.domain, sol.task.problem, sol.plan)
    r = execute(scene, sol, time_limit=60)
    assert r.ok and r.goal_reached, r.failure


def test_lookahead_off_in_the_scene_is_the_plain_search():
    """``[task] lookahead = false``: no lookahead states; a value not a boolean is refused
    naming the key."""
    import pytest

    from utamp.execution import solve_scene
    from utamp.scene import load_scene
    from utamp.scene.benchmarks import benchmark_scene
    from utamp.scene.load import SceneError
    text = benchmark_scene("kitchen:2").replace("[task]\n", "[task]\nlookahead = false\n", 1)
    sol = solve_scene(load_scene(text), time_limit=60)
    assert sol.solved and sol.stats["lookaheads"] == 0
    with pytest.raises(SceneError, match="task.lookahead"):
        load_scene(text.replace("lookahead = false", 'lookahead = "yes"'))


def test_the_stages_per_object_come_first_and_the_whole_goal_second(tmp_path):
    """Under the default agenda a one-stage goal is searched one stage per object first
    (``items_first``) and that plan kept; the plan is valid (VAL and the lifted
    validator)."""
    from utamp.execution.problem import utamp_task
    from utamp.execution.solve import search_options
    from utamp.scene import open_scene
    scene = open_scene("non-monotonic:8")
    task = utamp_task(scene)
    how = dict(search_options(scene, task.goal_atoms), plain_first=0.0)
    assert how["items"] and len(how["items"]) > 1
    res = solve(*task.parsed(), time_limit=60, **how)
    assert res.solved and res.stats.get("items_first")
    assert res.stats["agenda_stages"] == len(how["items"])
    assert_plan_valid(tmp_path, task.domain, task.problem, res.plan)


def test_the_plain_search_is_skipped_from_a_far_initial_state(tmp_path):
    """``plain_max_h``: the plain search first only when the initial state's h_FF is
    below it; at or above, the lookahead's search at once (``plain_skipped_h`` says the
    h), and its plan is valid."""
    from utamp.execution.problem import utamp_task
    from utamp.execution.solve import search_options
    from utamp.scene import open_scene
    from utamp.search.heuristic import evaluate_facts
    from utamp.search.solve import ground_task
    scene = open_scene("green-blocks")
    task = utamp_task(scene)
    how = search_options(scene, task.goal_atoms)
    dom, prob = task.parsed()
    ground = ground_task(dom, prob, how["encoding"])
    h0 = evaluate_facts(ground, ground.init)[0]
    assert h0 is not None and 0 < h0 < how["plain_max_h"]
    kept = solve(dom, prob, time_limit=60, **how)
    assert kept.solved and "plain_skipped_h" not in kept.stats
    assert "lookaheads" not in kept.stats or kept.stats["lookaheads"] == 0
    skipped = solve(dom, prob, time_limit=60, **{**how, "plain_max_h": h0})
    assert skipped.solved and skipped.stats["plain_skipped_h"] == h0
    assert skipped.stats["lookaheads"] > 0
    assert_plan_valid(tmp_path, task.domain, task.problem, skipped.plan)
