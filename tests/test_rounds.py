"""Places in rounds (a scene with free tabletop parts planned first on the parts nearest
its objects, then on all) and goals proved impossible on fewer objects
(utamp.execution.explain.projected_conflict): both must keep what the planner says true of
the whole scene."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from utamp.execution import rounds as R
from utamp.execution import solve as S
from utamp.execution import solve_scene
from utamp.execution.explain import projected_conflict, support_closure
from utamp.execution.problem import utamp_task, with_fixed
from utamp.execution.solution import plan_holds
from utamp.scene import load_scene
from utamp.search import solve
from utamp.search.pddl import parse_domain, parse_problem

from .conftest import assert_fd_finds_no_plan, assert_plan_valid, sized
from .scene_gen import random_default_scene, table_scene

FREE = 'model = "none"'


def _parts(scene) -> dict[str, np.ndarray]:
    return {b.name: b.pose.position for b in scene.boxes if scene.table_of(b.name)}


def test_the_first_round_keeps_the_free_parts_nearest_the_objects_by_their_names():
    scene = load_scene(random_default_scene(3, robot=FREE))
    assert scene.free_tabletop_parts
    first = R.first_places(scene)
    assert first is not None
    full, kept = _parts(scene), _parts(first)
    assert set(kept) < set(full)
    for name, at in kept.items():                     # the same part, the same place
        assert np.allclose(at, full[name])
    objects = [i for i in scene.items if i.kind == "object"]
    standing = len(full) - (len(scene.boxes) - len(first.boxes)) - len(kept)
    assert standing == 0                                 # only free parts were left out
    free_kept = len(kept) - sum(1 for o in objects if any(
        np.allclose(o.pose.position[:2], p[:2]) for p in full.values()))
    assert free_kept == max(R.FIRST_PLACES, R.PLACES_PER_OBJECT * len(objects))
    # the kept free parts are the nearest the objects' centroid: none left out is nearer
    c = np.mean([o.pose.position[:2] for o in objects], axis=0)
    left_out = [np.hypot(*(full[n][:2] - c)) for n in set(full) - set(kept)]
    far_kept = max(np.hypot(*(at[:2] - c)) for n, at in kept.items()
                   if not any(np.allclose(o.pose.position[:2], at[:2]) for o in objects))
    assert far_kept <= min(left_out) + 1e-9


@pytest.mark.parametrize("seed", [7, 22, 72])
def test_a_first_round_plan_holds_with_every_place_and_executes(tmp_path, seed):
    """The plan found on the nearest parts is a plan of the whole scene's task (VAL and
    the lifted validator on that task), and the simulator executes it to the goal."""
    from utamp.run import execute
    scene = load_scene(random_default_scene(seed, robot=FREE))
    sol = solve_scene(scene)
    assert sol.solved, sol.stats.get("reason")
    kept, total = map(int, sol.stats["table_places"].split(" of "))
    assert kept < total and "first_round_s" not in sol.stats
    assert sol.scene is scene                      # the solution is the user's scene's
    whole = utamp_task(scene)
    assert plan_holds(whole, sol.plan)
    assert_plan_valid(tmp_path, whole.domain, whole.problem, sol.plan)
    report = execute(scene, sol)
    assert report.ok and report.goal_reached, str(report.failure)


ON_TABLE = table_scene("stacked", ["b0 on table", "hand empty"], {
    "b0": ([0.04, 0.04, 0.04], [0.5, 0.0, 0.08]),
    "b1": ([0.06, 0.06, 0.06], [0.5, 0.0, 0.03])},
    scene="free_tabletop_parts = true\n", robot=FREE)


def test_no_plan_in_the_first_round_plans_again_with_every_place(monkeypatch, capsys):
    """With no free part kept in the first round, b0 (on b1 at the start) has no place on
    the table there: the second round, with every part, finds the plan."""
    scene = load_scene(ON_TABLE)
    first = solve_scene(scene)
    assert first.solved and "first_round_s" not in first.stats
    monkeypatch.setattr(R, "FIRST_PLACES", 0)
    monkeypatch.setattr(R, "PLACES_PER_OBJECT", 0)
    sol = solve_scene(scene, progress=True)
    assert sol.solved, sol.stats.get("reason")
    total = len(_parts(scene))
    assert sol.stats["table_places"] == f"{total} of {total}"
    assert sol.stats["first_round_s"] > 0
    assert "planning with all of them" in capsys.readouterr().err
    no_room = solve_scene(load_scene(ON_TABLE.replace("free_tabletop_parts = true",
                                                      "free_tabletop_parts = false")))
    assert no_room.status == "unsolvable"       # so the second round's room was needed


# ------------------------------------------------------------------ fewer objects


def test_the_support_closure_follows_what_could_carry_what():
    fits = {("big", "mid"), ("mid", "small"), ("big", "small")}
    objects = {"big", "mid", "small", "other"}
    assert support_closure({"small"}, objects, fits, {}) == {"small", "mid", "big"}
    assert support_closure({"big"}, objects, fits, {}) == {"big"}
    assert support_closure({"big"}, objects, fits, {"big": "other"}) == {"big", "other"}


def test_three_large_boxes_with_no_room_to_swap_are_proved_so_on_their_own():
    """random_default_scene(40): b0 stands on b7 and must go on the table, whose only
    places large enough are under b7 and b3; b0, b3 and b7 cannot be rearranged so. The
    whole scene's space has 76,520 states; the three boxes' a handful."""
    scene = load_scene(random_default_scene(40))
    task = utamp_task(scene)
    why = projected_conflict(scene, task)
    assert why.startswith("'b0 on table' has no plan even alone: not with b0, b3 and b7 "
                          "alone"), why
    sol = solve_scene(scene)
    assert sol.status == "unsolvable" and "not with b0, b3 and b7 alone" in \
        sol.stats["reason"]


@pytest.mark.parametrize("seed", [19, 50, 117])
def test_a_goal_proved_on_fewer_objects_has_no_plan_on_all(seed):
    """Small random tables where the proof on fewer objects fires: the whole task's
    search runs out of states too, and Fast Downward proves it unsolvable."""
    scene = load_scene(random_default_scene(seed, n_min=3, n_max=6, robot=FREE))
    task = utamp_task(scene)
    assert projected_conflict(scene, task)
    assert solve(task.domain, task.problem, encoding="strips").status == "unsolvable"
    assert_fd_finds_no_plan(task.domain, task.problem)


@settings(max_examples=12, deadline=None,
          suppress_health_check=[HealthCheck.too_slow])
@given(seed=st.integers(1_000, 10**6), panda=st.booleans())
def test_no_proof_on_fewer_objects_for_a_task_that_has_a_plan(seed, panda):
    """Random tables of 3-6 boxes, the floating hand or the Panda: where the whole task
    has a plan, the proof on fewer objects never says it has none."""
    scene = load_scene(random_default_scene(seed, n_min=3, n_max=6,
                                            robot=None if panda else FREE))
    task = utamp_task(scene)
    why = projected_conflict(scene, task, budget_s=5.0)
    res = solve(task.domain, task.problem, encoding="strips", time_limit=20)
    assert not (why and res.solved), (why, res.plan)


def test_a_smaller_scene_keeps_the_parts_and_the_base_yaw():
    """What the proof plans on: the same tabletop parts by name and pose, and the base
    turned as the whole scene turns it, though its objects' centroid moved."""
    scene = load_scene(random_default_scene(40, robot=None))
    parts = tuple(b for b in scene.boxes if scene.table_of(b.name))
    small = dataclasses.replace(
        scene, items=tuple(i for i in scene.items if i.name not in ("b1", "b2")),
        pinned_parts=parts, yaw_kept=scene.base_yaw)
    assert small.base_yaw == scene.base_yaw
    got = _parts(small)
    for b in parts:
        assert np.allclose(got[b.name], b.pose.position)


def test_utamp_solve_says_on_how_many_places_it_planned(tmp_path, capsys):
    from utamp.cli import main
    path = tmp_path / "scene.toml"
    path.write_text(random_default_scene(7, robot=FREE))
    assert main(["solve", str(path)]) == 0
    err = capsys.readouterr().err
    line = next(x for x in err.splitlines() if x.startswith("places: "))
    kept, total = line.removeprefix("places: ").split(" tabletop")[0].split(
        " of the tables' ")
    assert int(kept) < int(total) and "nearest the objects" in line
    objects = next(x for x in err.splitlines() if x.startswith("objects: "))
    moved, of = objects.removeprefix("objects: planned with ").split(" movable")[0].split(
        " of the ")
    assert int(moved) < int(of) and "those the goal involves" in objects


# ------------------------------------------------------------------ a round of objects


BESIDE = table_scene("beside", ["b0 on b3", "hand empty"], {
    "b0": ([0.04, 0.04, 0.04], [0.50, 0.00, 0.07]),      # on b1
    "b1": ([0.06, 0.06, 0.05], [0.50, 0.00, 0.025]),
    "b2": ([0.05, 0.05, 0.05], [0.50, 0.065, 0.025]),    # beside b1, its side's occupant
    "b3": ([0.06, 0.06, 0.04], [0.40, -0.20, 0.02]),
    "b4": ([0.06, 0.06, 0.04], [0.40, 0.20, 0.02]),
    "b5": ([0.04, 0.04, 0.04], [0.40, 0.20, 0.06])},     # on b4, far from the goal
    robot=FREE)


def test_the_movable_objects_are_the_goals_and_those_in_their_way():
    """b0 and b3 (the goal's); not b1, which b0 rests on, nor b2 beside b1, nor b4 and b5
    far away. A box on b3 or beside b0 would join them; with b3 under b5 the closure
    follows b5 to b4's top too but not to b4 (b5 rests on it)."""
    scene = load_scene(BESIDE)
    assert R.movable_objects(scene, utamp_task(scene)) == {"b0", "b3"}
    onto = load_scene(BESIDE.replace('"b0 on b3"', '"b0 on b5"'))
    assert R.movable_objects(onto, utamp_task(onto)) == {"b0", "b5"}
    under = load_scene(BESIDE.replace('"b0 on b3"', '"b1 on b3"'))
    assert R.movable_objects(under, utamp_task(under)) == {"b0", "b1", "b2", "b3"}
    held = R.movable_objects(scene, utamp_task(scene), held="b5")
    assert held == {"b0", "b3", "b5"}
    everything = load_scene(BESIDE.replace('"b0 on b3"', '"b1 on b3", "b4 on b1"'))
    assert R.movable_objects(everything, utamp_task(everything)) is None


def test_a_fixed_object_is_never_picked():
    """The same task with b0 fixed has no plan (b0 must move), with b1 fixed it has the
    same plan, and each plan of a round is a plan of the whole task."""
    scene = load_scene(BESIDE)
    task = utamp_task(scene)
    assert solve(task.domain, task.problem).solved
    assert solve((with_fixed(task, {"b0"})).domain,
                 with_fixed(task, {"b0"}).problem).status == "unsolvable"
    fixed = with_fixed(task, {"b1", "b2", "b4", "b5"})
    res = solve(fixed.domain, fixed.problem)
    assert res.solved and {s.args[0] for s in res.steps} == {"b0"}
    assert plan_holds(task, res.plan)
    dom, prob = fixed.parsed()                       # the atoms as the text has them
    assert prob.init == parse_problem(fixed.problem, parse_domain(fixed.domain)).init


def test_no_plan_in_the_round_of_objects_plans_again_with_every_object(monkeypatch, capsys):
    """Told that only b0 may move, the round finds no plan (b5 must leave b4's top for
    b0), and the next round, every object movable, does."""
    scene = load_scene(BESIDE.replace('"b0 on b3"', '"b0 on b4"'))
    assert solve_scene(scene).stats["objects_round"] == "3 of 6"
    monkeypatch.setattr(S, "movable_objects", lambda *a, **k: frozenset({"b0", "b4"}))
    sol = solve_scene(scene, progress=True)
    assert sol.solved, sol.stats.get("reason")
    assert sol.stats["objects_round"] == "6 of 6" and sol.stats["first_objects_s"] > 0
    assert "b5" in {s.args[0] for s in sol.steps}
    assert "no plan moving 2 of the 6 objects" in capsys.readouterr().err


@settings(max_examples=10, deadline=None,
          suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture])
@given(seed=st.integers(0, 10**6))
def test_a_plan_of_the_round_of_objects_is_a_plan_of_the_scene(tmp_path, seed):
    """Random tables of 8-20 boxes: a plan found moving only some of them is valid on the
    whole scene's task (VAL and the lifted validator), every place and object in it."""
    scene = load_scene(random_default_scene(seed, n_min=8, n_max=20, grow=True))
    sol = solve_scene(scene, time_limit=60)
    moved, total = sol.stats.get("objects_round", "0 of 0").split(" of ")
    if not sol.solved or moved == total:
        return                                  # no plan, or none moving fewer
    whole = utamp_task(scene)
    assert plan_holds(whole, sol.plan)
    assert_plan_valid(tmp_path, whole.domain, whole.problem, sol.plan)


@pytest.mark.parametrize("seed", [1001, 1014, 1015])
def test_a_plan_of_the_round_of_objects_executes(seed):
    """Tables of 9-20 boxes whose plans move 3-6 of them: the simulator executes each to
    the goal."""
    from utamp.run import execute
    scene = load_scene(random_default_scene(seed, n_min=8, n_max=20, grow=True))
    sol = solve_scene(scene, time_limit=60)
    moved, total = map(int, sol.stats["objects_round"].split(" of "))
    assert sol.solved and moved < total
    report = execute(scene, sol)
    assert report.ok and report.goal_reached, str(report.failure)


def _reference_closure(scene, task, held=None) -> set[str]:
    """The round of objects' closure written plainly over perception's facts (dicts and
    sets, no arrays): what utamp.execution.rounds finds with numpy."""
    from utamp.domains import vocabulary as V
    objects = {i.name for i in scene.items if i.kind == "object"}
    names = {b.name for b in scene.boxes}
    tables = {i.name for i in scene.of_kind("table")}
    facts, absorbed = task.percept.facts, task.percept.absorbed
    seeds = {w for a in task.goal_atoms for w in a.strip("()").split()[1:]
             if w in names and w not in tables}
    if any(a.startswith(("(cleaned ", "(cooked ")) for a in task.goal_atoms):
        seeds |= {i.name for i in scene.items if {"dishwasher", "microwave"} & set(i.tags)}
    if held:
        seeds.add(held)
    support = {o: s[0] for o, s in V.resting(facts, objects).items()}
    for a in task.goal_atoms:
        if a.startswith("(on-table "):
            o, t = a.strip("()").split()[1:3]
            if scene.table_of(support.get(o, "")) != t and not any(
                    scene.table_of(b.name) == t and b.name not in support.values()
                    for b in scene.boxes):
                seeds |= {x for x, s in support.items() if scene.table_of(s) == t}
    near: dict[str, set[str]] = {}
    for f in facts:
        if f[0] == "oc" and f[2] in names and f[3] in names:
            near.setdefault(f[2], set()).add(f[3])
            near.setdefault(f[3], set()).add(f[2])
    contents: dict[str, set[str]] = {}
    for o, sp in absorbed.items():
        contents.setdefault(sp, set()).add(o)
    keep, todo = set(seeds), list(seeds)
    while todo:
        r = todo.pop()
        reach = {x for x in near.get(r, ()) if support.get(r) != x}
        space = absorbed.get(r) if r in objects else r
        if space is not None:
            reach |= contents.get(space, set())
            for beside in near.get(space, ()):
                reach |= contents.get(beside, set())
        for x in reach - keep:
            if x in objects:
                keep.add(x)
                todo.append(x)
    return keep & objects


@settings(max_examples=sized(40), deadline=None,
          suppress_health_check=[HealthCheck.too_slow])
@given(seed=st.integers(0, 10**6), shelf=st.booleans())
def test_the_movable_objects_are_the_plain_closure(seed, shelf):
    """Random tables and shelves: the movable objects are those of the closure written
    plainly (``_reference_closure``), with and without an object in the hand."""
    from .scene_gen import random_shelf_scene
    scene = load_scene(random_shelf_scene(seed, robot=FREE) if shelf
                       else random_default_scene(seed, n_min=3, n_max=14, grow=True))
    task = utamp_task(scene)
    objects = {i.name for i in scene.items if i.kind == "object"}
    for held in (None, sorted(objects)[seed % len(objects)]):
        want = _reference_closure(scene, task, held)
        got = R.movable_objects(scene, task, held)
        assert (set(got) if got is not None else objects) == want


def test_the_arm_pass_of_a_round_asks_about_the_movable_objects_alone():
    """The Panda on a random table: the round's arm facts are the whole pass's facts of
    the movable objects, and none of the others'; the others get (stays o)."""
    pytest.importorskip("pybullet")
    scene = load_scene(random_default_scene(7, robot=None))
    whole = utamp_task(scene)
    assert whole.kin == "arm", whole.note
    movable = R.movable_objects(scene, whole)
    assert movable is not None
    first = utamp_task(scene, percept=whole.percept, movable=movable)
    mine = {f for f in whole.arm.facts if f[1] in movable}
    assert set(first.arm.facts) == mine and mine
    others = {i.name for i in scene.items if i.kind == "object"} - movable
    assert {f"(stays {o})" for o in others} <= set(first.lean_init)
    assert "(not (stays ?o1))" in first.domain
