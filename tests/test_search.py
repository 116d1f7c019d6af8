"""End-to-end planning on classic domains and the U-TAMP reference tasks, plans validated."""

from __future__ import annotations

import pytest

from utamp.examples.classic import blocksworld, domain_text, gripper, logistics, visitall
from utamp.search import solve

from .conftest import REFERENCE, assert_plan_valid

CLASSIC = [
    ("blocksworld", blocksworld(6, 1)), ("blocksworld", blocksworld(12, 3)),
    ("gripper", gripper(5)), ("logistics", logistics(2, 2, 4, 1, 7)),
    ("logistics", logistics(3, 2, 6, 2, 2)), ("visitall", visitall(4, 4, 2, 0.15, 5)),
    ("visitall", visitall(5, 3, 1, 0.0, 1)),
]


@pytest.mark.parametrize("name,problem", CLASSIC, ids=[f"{n}-{i}" for i, (n, _) in
                                                       enumerate(CLASSIC)])
@pytest.mark.parametrize("heuristic,preferred", [("ff", True), ("ff", False), ("add", True)])
def test_classic_plans_are_valid(tmp_path, name, problem, heuristic, preferred):
    dom = domain_text(name)
    res = solve(dom, problem, heuristic=heuristic, preferred=preferred)
    assert res.status == "solved"
    assert len(res.plan) > 0
    assert_plan_valid(tmp_path, dom, problem, res.plan)


def test_blind_search_finds_valid_plan(tmp_path):
    dom, prob = domain_text("blocksworld"), blocksworld(4, 2)
    res = solve(dom, prob, heuristic="blind")
    assert res.solved
    assert_plan_valid(tmp_path, dom, prob, res.plan)


@pytest.mark.parametrize("name,length", [("support", 2), ("support_1grasp", 2),
                                         ("container_nonmono", 6), ("hybrid_dinner_mini", 14)])
def test_reference_utamp_tasks(tmp_path, name, length):
    """The literal U-TAMP reading solves; FD's plans have the same lengths (domain.md)."""
    dom, prob = REFERENCE / "reference-domain.pddl", REFERENCE / f"{name}.pddl"
    res = solve(dom, prob)
    assert res.solved
    assert len(res.plan) == length
    assert_plan_valid(tmp_path, dom, prob, res.plan)


def test_reference_unsolvable_is_proved_by_the_relaxation():
    res = solve(REFERENCE / "reference-domain.pddl", REFERENCE / "container_blocked.pddl")
    assert res.status == "unsolvable"
    assert "delete effects" in res.stats["reason"]


def test_unsolvable_by_exhausted_search():
    """Relaxed-solvable but unsolvable: a one-way door closes behind the robot."""
    dom = """(define (domain door) (:requirements :strips)
      (:predicates (in-a) (in-b) (open) (done))
      (:action pass :parameters () :precondition (and (in-a) (open))
        :effect (and (in-b) (not (in-a)) (not (open))))
      (:action back :parameters () :precondition (and (in-b) (open))
        :effect (and (in-a) (not (in-b))))
      (:action finish :parameters () :precondition (and (in-a) (in-b)) :effect (done)))"""
    prob = """(define (problem p) (:domain door) (:init (in-a) (open)) (:goal (done)))"""
    res = solve(dom, prob, encoding="strips")
    assert res.status == "unsolvable"
    assert res.stats["expanded"] >= 1
    assert "exhausted" in res.stats["reason"]
    # the finite-domain translation sees that in-a and in-b are mutex: finish can never
    # apply, so the goal is unreachable before any search (as in FD's translator)
    res = solve(dom, prob, encoding="fdr")
    assert res.status == "unsolvable"
    assert res.stats["expanded"] == 0


def test_same_plan_every_run(tmp_path):
    dom, prob = domain_text("logistics"), logistics(3, 2, 6, 1, 11)
    plans = {tuple(solve(dom, prob).plan) for _ in range(3)}
    assert len(plans) == 1
    assert_plan_valid(tmp_path, dom, prob, list(plans.pop()))


def test_time_limit_ends_search_cleanly():
    dom, prob = domain_text("visitall"), visitall(9, 9, 1, 0.0, 0)
    res = solve(dom, prob, heuristic="blind", time_limit=0.2)
    assert res.status == "timeout"
    assert res.plan == []


def test_memory_limit_ends_search_cleanly():
    dom, prob = domain_text("visitall"), visitall(9, 9, 1, 0.0, 0)
    res = solve(dom, prob, heuristic="blind", memory_limit_mb=2)
    assert res.status == "memory"
    assert res.stats["search_bytes"] <= 2 * 2**20, "the limit is checked before growing"
    assert res.stats["expanded"] > 1000


def test_goal_true_initially_gives_empty_plan(tmp_path):
    dom = domain_text("blocksworld")
    prob = "(define (problem p) (:domain blocksworld) (:objects a) " \
           "(:init (ontable a) (clear a) (handempty)) (:goal (ontable a)))"
    res = solve(dom, prob)
    assert res.solved and res.plan == []
    assert_plan_valid(tmp_path, dom, prob, res.plan)


def test_stats_fields(tmp_path):
    res = solve(domain_text("gripper"), gripper(3))
    assert_plan_valid(tmp_path, domain_text("gripper"), gripper(3), res.plan)
    for key in ("parse_s", "ground_s", "search_s", "expanded", "evaluated", "generated",
                "ground_actions", "facts"):
        assert key in res.stats
    assert res.stats["expanded"] >= len(res.plan)


def _chain(n: int, goal_all: bool) -> tuple[str, str]:
    """f0 -> f1 -> ... -> fn: one operator per link."""
    preds = " ".join(f"(f{i})" for i in range(n + 1))
    acts = "\n".join(f"(:action s{i} :parameters () :precondition (f{i}) :effect (f{i + 1}))"
                     for i in range(n))
    dom = f"(define (domain chain) (:requirements :strips) (:predicates {preds})\n{acts})"
    goal = " ".join(f"(f{i})" for i in range(1, n + 1)) if goal_all else f"(f{n})"
    prob = f"(define (problem c) (:domain chain) (:init (f0)) (:goal (and {goal})))"
    return dom, prob


def test_large_costs_use_the_heap_and_grow_the_open_lists(tmp_path):
    """h_add = 1 + 2 + ... + 100 = 5050: beyond the 4096 buckets (heap) and beyond the
    open lists' initial key range (n_ops + 2), which must grow."""
    from utamp.search.ground import ground
    from utamp.search.heuristic import evaluate_facts
    from utamp.search.pddl import load
    dom, prob = _chain(100, goal_all=True)
    g = ground(*load(dom, prob))
    h_add, _ = evaluate_facts(g, g.init, "add")
    h_ff, _ = evaluate_facts(g, g.init, "ff")
    assert (h_add, h_ff) == (5050, 100)
    res = solve(dom, prob, heuristic="add")
    assert res.solved and len(res.plan) == 100
    assert_plan_valid(tmp_path, dom, prob, res.plan)


def test_long_chain_h_beyond_buckets():
    from utamp.search.ground import ground
    from utamp.search.heuristic import evaluate_facts
    from utamp.search.pddl import load
    dom, prob = _chain(4200, goal_all=False)
    g = ground(*load(dom, prob))
    assert evaluate_facts(g, g.init, "add")[0] == 4200
    assert evaluate_facts(g, g.init, "ff")[0] == 4200
