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

from utamp.execution import solve as S
from utamp.execution import solve_scene
from utamp.execution.explain import projected_conflict, support_closure
from utamp.execution.problem import utamp_task
from utamp.execution.solution import plan_holds
from utamp.scene import load_scene
from utamp.search import solve

from .conftest import assert_fd_finds_no_plan, assert_plan_valid
from .scene_gen import random_default_scene, table_scene

FREE = 'model = "none"'


def _parts(scene) -> dict[str, np.ndarray]:
    return {b.name: b.pose.position for b in scene.boxes if scene.table_of(b.name)}


def test_the_first_round_keeps_the_free_parts_nearest_the_objects_by_their_names():
    scene = load_scene(random_default_scene(3, robot=FREE))
    assert scene.free_tabletop_parts
    first = S._first_places(scene)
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
    assert free_kept == max(S.FIRST_PLACES, S.PLACES_PER_OBJECT * len(objects))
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
    monkeypatch.setattr(S, "FIRST_PLACES", 0)
    monkeypatch.setattr(S, "PLACES_PER_OBJECT", 0)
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
    path.write_text(random_default_scene(22, robot=FREE))
    assert main(["solve", str(path)]) == 0
    err = capsys.readouterr().err
    line = next(x for x in err.splitlines() if x.startswith("places: "))
    kept, total = line.removeprefix("places: ").split(" tabletop")[0].split(
        " of the tables' ")
    assert int(kept) < int(total) and "nearest the objects" in line
