"""Plan neighbourhood graph search (utamp.search.neighbourhood): the plan it returns is
valid and never longer; searched deep enough (the plan's length less one) it is a
shortest plan, as breadth-first search over the whole space says; it finds the shortcut
that action elimination cannot; it stays within its budget; and scenes plan with it."""

from __future__ import annotations

from collections import deque

from hypothesis import HealthCheck, given, settings

from utamp.scene import open_scene
from utamp.search import solve
from utamp.search.ground import ground_actions, strips_task
from utamp.search.lazy_search import lazy_gbfs
from utamp.search.neighbourhood import improve
from utamp.search.pddl import parse_domain, parse_problem
from utamp.search.shorten import shorten

from .conftest import sized
from .strategies import strips_tasks

SETTINGS = settings(max_examples=sized(150), deadline=None,
                    suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much])


def _task(domain: str, problem: str):
    dom = parse_domain(domain)
    return strips_task(ground_actions(dom, parse_problem(problem, dom)))


def _step(g, state: frozenset, o: int) -> frozenset | None:
    if not set(g.pre_idx[g.pre_ptr[o]:g.pre_ptr[o + 1]].tolist()) <= state:
        return None
    return (state - set(g.del_idx[g.del_ptr[o]:g.del_ptr[o + 1]].tolist())) | \
        set(g.add_idx[g.add_ptr[o]:g.add_ptr[o + 1]].tolist())


def _reaches_goal(g, plan) -> bool:
    state = frozenset(g.init.tolist())
    for o in plan:
        state = _step(g, state, o)
        if state is None:
            return False
    return set(g.goal.tolist()) <= state


def _shortest(g) -> int | None:
    """The length of a shortest plan, breadth first over the ground task's states."""
    start = frozenset(g.init.tolist())
    goal = set(g.goal.tolist())
    dist = {start: 0}
    queue = deque([start])
    while queue:
        s = queue.popleft()
        if goal <= s:
            return dist[s]
        for o in range(g.n_ops):
            t = _step(g, s, o)
            if t is not None and t not in dist:
                dist[t] = dist[s] + 1
                queue.append(t)
    return None


@SETTINGS
@given(task=strips_tasks())
def test_the_improved_plan_is_valid_no_longer_and_shortest_when_searched_deep(task):
    g = _task(task.domain, task.problem)
    if g.relaxed_unsolvable:
        return
    out = lazy_gbfs(g, lookahead=2)
    if out.status != "solved":
        return
    shallow, _ = improve(g, list(out.plan), depths=2)
    assert _reaches_goal(g, shallow) and len(shallow) <= len(out.plan)
    deep, st = improve(g, list(out.plan), max_states=10**6, depths=len(out.plan) + 1)
    assert _reaches_goal(g, deep)
    assert len(deep) == _shortest(g), (len(out.plan), st)


DETOUR = """(define (domain d) (:requirements :strips)
  (:predicates (at-a) (at-b) (at-c) (done))
  (:action a-b :parameters () :precondition (at-a) :effect (and (at-b) (not (at-a))))
  (:action b-c :parameters () :precondition (at-b) :effect (and (at-c) (not (at-b))))
  (:action a-c :parameters () :precondition (at-a) :effect (and (at-c) (not (at-a))))
  (:action finish :parameters () :precondition (at-c) :effect (done)))"""


def test_two_steps_traded_for_one_where_elimination_keeps_both():
    """a-b, b-c, finish: every step is needed (elimination keeps all three), but a-c does
    the first two at once; the neighbourhood at depth 1 holds it."""
    g = _task(DETOUR, "(define (problem p) (:domain d) (:init (at-a)) (:goal (done)))")
    names = [g.op_step(o)[0] for o in range(g.n_ops)]
    plan = [names.index(n) for n in ("a-b", "b-c", "finish")]
    assert shorten(g, plan) == plan
    better, st = improve(g, plan)
    assert [names[o] for o in better] == ["a-c", "finish"]
    assert st["improve_from"] == 3 and st["improve_depth"] >= 1


def test_a_neighbourhood_beyond_the_budget_is_not_searched():
    """With room for fewer states than the plan has, nothing is searched and the plan is
    the eliminated one; with the search's branching given, depth 1 is foreseen so."""
    g = _task(DETOUR, "(define (problem p) (:domain d) (:init (at-a)) (:goal (done)))")
    names = [g.op_step(o)[0] for o in range(g.n_ops)]
    plan = [names.index(n) for n in ("a-b", "b-c", "finish")]
    kept, st = improve(g, plan, max_states=2, depths=3)
    assert kept == plan and st["improve_depth"] == 0
    kept, st = improve(g, plan, max_states=16, branching=100.0)
    assert kept == plan and st["improve_states"] == []


def test_a_scene_plans_shorter_and_pddl_input_keeps_fast_downwards_plan():
    """green-blocks: the search's 34 steps, 30 after the neighbourhood (docs/search.md,
    "Plan improvement"); its exported PDDL solved as PDDL input keeps the 34 FD finds."""
    from utamp.execution import solve_scene
    sol = solve_scene(open_scene("green-blocks"))
    assert sol.stats["improved_from"] == 34 and sol.stats["plan_length"] == 30
    res = solve(sol.task.domain, sol.task.problem)
    assert len(res.plan) == 34 and "improved_from" not in res.stats
