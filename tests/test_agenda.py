"""The goal agenda (utamp.search.agenda): stage by stage on one grounded task, and the
whole goal at once when a stage walks into a dead end."""

from __future__ import annotations

from utamp.execution import solve_scene
from utamp.execution.agenda import goal_stages
from utamp.scene import load_scene
from utamp.search import solve

from .conftest import assert_plan_valid
from .scene_gen import random_stack_scene

# stage 1 asks for a; the first action that gives it uses up the key b needs
TRAP_DOMAIN = """(define (domain trap) (:requirements :strips)
  (:predicates (a) (b) (key))
  (:action quick-a :parameters () :precondition (and) :effect (and (a) (not (key))))
  (:action slow-a :parameters () :precondition (and (b)) :effect (a))
  (:action make-b :parameters () :precondition (key) :effect (b)))"""
TRAP_PROBLEM = """(define (problem t) (:domain trap) (:init (key)) (:goal (and (a) (b))))"""


def test_a_stage_that_walks_into_a_dead_end_gives_way_to_the_whole_goal(tmp_path):
    staged_only = solve(TRAP_DOMAIN, TRAP_PROBLEM, encoding="strips",
                        agenda=[["(a)"], ["(b)"]])
    assert staged_only.solved and "agenda_stages" not in staged_only.stats
    assert staged_only.plan[0] == "(make-b)" and len(staged_only.plan) == 2
    assert_plan_valid(tmp_path, TRAP_DOMAIN, TRAP_PROBLEM, staged_only.plan)


def test_the_trap_is_one():
    """Stage 1 alone takes quick-a, after which (b) is out of reach: staged() says None."""
    from utamp.search.agenda import staged
    from utamp.search.lazy_search import lazy_gbfs
    from utamp.search.pddl import parse_domain, parse_problem
    from utamp.search.solve import ground_task
    dom = parse_domain(TRAP_DOMAIN)
    task = ground_task(dom, parse_problem(TRAP_PROBLEM, dom), "strips")
    assert staged(task, [["(a)"], ["(b)"]],
                  lambda sub, left: lazy_gbfs(sub, time_limit=left), None) is None
    assert staged(task, [["(b)"], ["(a)"]],
                  lambda sub, left: lazy_gbfs(sub, time_limit=left), None) is not None


def test_an_atom_the_task_lacks_gives_way_to_the_whole_goal():
    res = solve(TRAP_DOMAIN, TRAP_PROBLEM, encoding="strips",
                agenda=[["(nothing)"], ["(a)", "(b)"]])
    assert res.solved and "agenda_stages" not in res.stats


def test_tower_stages_go_bottom_up():
    atoms = ("(oc under c1 c2)", "(oc on c2 c1)", "(resting-on c1 c2)",
             "(oc under c2 c0)", "(oc on c0 c2)", "(resting-on c2 c0)", "(oc in hand air)")
    assert goal_stages(atoms) == [list(atoms[3:6]), [*atoms[:3], atoms[6]]]
    assert goal_stages(atoms[:3] + atoms[6:]) is None     # one item: no stages
    assert goal_stages(atoms, "none") is None


def test_item_stages_one_object_each_towers_first():
    atoms = ("(cooked x)", "(oc in s1 x)", "(oc under c1 c2)", "(oc on c2 c1)",
             "(resting-on c1 c2)", "(on-table y table)", "(oc in hand air)")
    assert goal_stages(atoms, "items") == [list(atoms[2:5]), list(atoms[:2]),
                                           [atoms[5], atoms[6]]]


def test_a_tower_is_built_bottom_up_without_detours(tmp_path):
    """These tables' towers were planned with the top cube put on first and taken off
    again (6-8 steps); staged, each is four."""
    for seed in (6, 50, 65, 90):
        sol = solve_scene(load_scene(random_stack_scene(seed)), time_limit=60)
        assert sol.solved and sol.stats["agenda_stages"] == 2
        assert len(sol.steps) == 4, sol.plan
        assert_plan_valid(tmp_path, sol.task.domain, sol.task.problem, sol.plan)


def test_a_staged_plan_longer_than_the_whole_goals_gives_way():
    """Towers of Hanoi: staged bottom up, GBFS's stages made 42 steps where the plain search
    makes 30; the shorter is kept, and stats say which."""
    from utamp.scene import open_scene
    staged = solve_scene(open_scene("hanoi-panda:4"))
    assert staged.solved and len(staged.steps) == 30
    assert staged.stats["agenda_longer"] > 30 and "agenda_stages" not in staged.stats
