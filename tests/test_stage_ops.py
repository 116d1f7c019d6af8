"""Stages of a goal agenda searched over fewer operators (utamp.search.agenda.staged with
``stage_ops``; a scene's: utamp.execution.rounds.stage_ops): a task cut to some of its
operators is the same task on those; a stage that has no plan on them is searched again
on all; a scene's staged plans on fewer operators are valid on the whole task and
execute."""

from __future__ import annotations

import numpy as np
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from utamp.execution import plan_holds, solve_scene
from utamp.execution.problem import utamp_task
from utamp.execution.rounds import STAGE_SHARE, stage_ops
from utamp.scene import open_scene
from utamp.search.agenda import staged
from utamp.search.ground import ground_actions, strips_task
from utamp.search.lazy_search import lazy_gbfs
from utamp.search.pddl import parse_domain, parse_problem
from utamp.search.task import select_ops

from .conftest import assert_plan_valid, sized
from .strategies import strips_tasks


def _task(domain: str, problem: str):
    dom = parse_domain(domain)
    return strips_task(ground_actions(dom, parse_problem(problem, dom)))


def _row(ptr, idx, o) -> list[int]:
    return idx[ptr[o]:ptr[o + 1]].tolist()


@settings(max_examples=sized(100), deadline=None,
          suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much])
@given(t=strips_tasks(), data=st.data())
def test_a_task_cut_to_some_operators_is_the_same_task_on_those(t, data):
    g = _task(t.domain, t.problem)
    if g.n_ops == 0:
        return
    keep = sorted(data.draw(st.sets(st.integers(0, g.n_ops - 1), min_size=1)))
    rank = data.draw(st.permutations(range(g.n_ops)))
    g.succ_rank = np.array(rank, dtype=np.int32)
    sub = select_ops(g, np.array(keep))
    assert sub.n_ops == len(keep)
    for i, o in enumerate(keep):
        for part in ("pre", "add", "del"):
            assert _row(getattr(sub, f"{part}_ptr"), getattr(sub, f"{part}_idx"), i) == \
                _row(getattr(g, f"{part}_ptr"), getattr(g, f"{part}_idx"), o)
        assert sub.op_name(i) == g.op_name(o)
    # the successor order among the kept operators is the task's
    assert sorted(range(len(keep)), key=lambda i: sub.succ_rank[i]) == \
        sorted(range(len(keep)), key=lambda i: rank[keep[i]])
    assert sorted(sub.succ_rank.tolist()) == list(range(len(keep)))


def _search(sub, left):
    return lazy_gbfs(sub, time_limit=left)


def test_a_stage_with_no_plan_on_its_operators_is_searched_on_all():
    """Given only the operators that move nothing (clean, cook), every stage of
    kitchen:2's agenda that must move something finds no plan on them and is searched
    again on all: the same plan as without ``stage_ops``."""
    scene = open_scene("kitchen:2")
    task = utamp_task(scene)
    dom, prob = task.parsed()
    g = strips_task(ground_actions(dom, prob))
    stages = [[a] for a in task.goal_atoms]
    still = {i for i, n in enumerate(g.schema_names) if n in ("clean", "cook")}

    def none_that_move(t, state, atoms):
        return np.array([o for o in range(t.n_ops) if t.op_schema[o] in still],
                        dtype=np.int64)

    plain = staged(g, stages, _search, None)
    again = staged(g, stages, _search, None, none_that_move)
    assert plain is not None and again is not None
    assert again[0] == plain[0]
    assert again[1]["stages_on_fewer_ops"] == len(stages)
    # a stage searched again is one whose plan moves something
    moves = sum(1 for o in plain[0] if g.op_step(o)[0] not in ("clean", "cook"))
    assert 0 < again[1]["stages_again"] <= min(moves, len(stages))


def test_a_scene_stage_searches_over_the_moves_of_the_objects_its_items_involve():
    """kitchen:4's first stage: the moves of its cabbage, the dishwasher's and the
    microwave's contents and the radishes in the way of its cell; not those of the glasses
    or the other cabbages."""
    scene = open_scene("kitchen:4")
    task = utamp_task(scene)
    dom, prob = task.parsed()
    g = strips_task(ground_actions(dom, prob))
    ops = stage_ops(scene, task.percept)
    first = [a for a in task.goal_atoms if "cabbage1" in a]
    some = ops(g, g.init, first)
    assert some is not None and 0 < len(some) < g.n_ops
    moved = {g.op_step(o)[1][0] for o in some if g.op_step(o)[0] in (
        "pick", "place", "pick-space", "place-space")}
    assert "cabbage1" in moved
    assert not moved & {"cabbage2", "cabbage3", "cabbage4", "glass1", "glass2"}, moved
    everything = ops(g, g.init, list(task.goal_atoms))
    assert everything is None                          # the whole goal moves them all


def test_kitchen_plans_on_fewer_operators_are_plans_of_the_whole_task(tmp_path):
    """kitchen:6 planned stage by stage on fewer operators (the scene's default): VAL and
    the lifted validator accept the plan on the whole task, and the simulator executes
    it with the goal holding."""
    from utamp.run import execute
    scene = open_scene("kitchen:6")
    sol = solve_scene(scene)
    assert sol.solved and sol.stats["stages_on_fewer_ops"] == sol.stats["agenda_stages"]
    whole = utamp_task(scene)
    assert plan_holds(whole, sol.plan)
    assert_plan_valid(tmp_path, whole.domain, whole.problem, sol.plan)
    report = execute(scene, sol)
    assert report.ok and report.goal_reached, str(report.failure)


def test_a_stage_at_the_start_moves_what_the_round_of_objects_would():
    """From the initial state, a stage's operators move exactly the objects the round of
    objects finds for the stage's items from perception (the task's facts read back and
    the static relations stand in for it), or all of them when those are more than
    ``STAGE_SHARE`` of the objects, on kitchen, sort-clutter and a shelf."""
    import dataclasses

    from utamp.execution.rounds import movable_objects
    from utamp.scene import load_scene

    from .scene_gen import random_shelf_scene
    for scene in (open_scene("kitchen:4"), open_scene("sort-clutter"),
                  load_scene(random_shelf_scene(3, robot='model = "none"'))):
        task = utamp_task(scene)
        dom, prob = task.parsed()
        g = strips_task(ground_actions(dom, prob))
        ops = stage_ops(scene, task.percept)
        objects = {i.name for i in scene.items if i.kind == "object"}
        for atom in task.goal_atoms:
            some = ops(g, g.init, [atom])
            want = movable_objects(scene, dataclasses.replace(task, goal_atoms=(atom,)))
            if want is None or some is None:
                # all of them, or more than the share a stage is cut to
                assert some is None and (want is None or len(want) > STAGE_SHARE * len(
                    objects)), (scene.name, atom)
                continue
            moved = {g.op_step(o)[1][0] for o in some if g.op_step(o)[0] in (
                "pick", "place", "pick-space", "place-space")}
            # (an object with no move at all in the task is in neither)
            can_move = {g.op_step(o)[1][0] for o in range(g.n_ops) if g.op_step(o)[0] in (
                "pick", "place", "pick-space", "place-space")}
            assert moved == set(want) & can_move & objects, (scene.name, atom)
