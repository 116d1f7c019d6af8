"""The simulator's verification core: it passes good solutions and names what breaks a bad
one (the first failing action, the check, the objects)."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from utamp.execution import Trajectory, solve_scene
from utamp.geometry import Pose
from utamp.scene import load_scene, scene_path, shipped_scenes
from utamp.sim import execute, hand_parts

from .test_execution import _table_scene


@pytest.fixture(scope="module")
def stack():
    return solve_scene(load_scene(scene_path("stack")), samples=30)


@pytest.mark.parametrize("name", shipped_scenes())
def test_shipped_solutions_execute_ok(name):
    sol = solve_scene(load_scene(scene_path(name)), samples=20)
    report = execute(sol)
    assert report.ok, str(report.failure)
    moves = sum(a.kind in ("moveF", "moveH") for a in sol.actions)
    assert report.samples >= 20 * moves


def test_hand_parts_open_to_the_object():
    parts = {p.name: p for p in hand_parts(("front", "left", "right"), [0.05, 0.07, 0.09])}
    gap = parts["finger2"].offset.position[1] - parts["finger1"].offset.position[1]
    assert gap - parts["finger1"].size[1] == pytest.approx(0.07)
    assert parts["palm"].offset.position[2] < 0 < parts["finger1"].offset.position[2]


def _copy(sol, actions=None, trajectories=None):
    return dataclasses.replace(sol, actions=actions if actions is not None else sol.actions,
                               trajectories=trajectories if trajectories is not None
                               else sol.trajectories)


def test_an_action_removed(stack):
    # drop the grasp of b1: the following moveH/release act on an object not held
    acts = [a for a in stack.actions if a.kind != "grasp"]
    trajs = [t for a, t in zip(stack.actions, stack.trajectories, strict=True)
             if a.kind != "grasp"]
    r = execute(_copy(stack, acts, trajs))
    assert not r.ok
    assert (r.failure.check, r.failure.objects) == ("placement", ("b1",))
    assert r.failure.step == "Pl(b1,b2)" and "not held" in r.failure.detail


def test_a_grasp_part_swapped(stack):
    acts = list(stack.actions)
    i = next(k for k, a in enumerate(acts) if a.kind == "grasp")
    acts[i] = dataclasses.replace(acts[i], grasp=("front", "right", "left"))
    r = execute(_copy(stack, acts))
    assert not r.ok
    assert (r.failure.action, r.failure.check, r.failure.objects) == (i, "grasp", ("b1",))
    assert r.failure.step == "Pk(b1,table1)"


def test_a_place_onto_an_occupied_support(stack):
    # release b1 where b2 stands (the hand lowered by b2's height)
    acts = list(stack.actions)
    i = next(k for k, a in enumerate(acts) if a.kind == "release")
    down = Pose(np.array([0.0, 0.0, -0.05]), np.eye(3))
    acts[i] = dataclasses.replace(acts[i], hand_end=down @ acts[i].hand_end)
    r = execute(_copy(stack, acts))
    assert not r.ok
    assert (r.failure.action, r.failure.check) == (i, "placement")
    assert "overlap" in r.failure.detail and "b2" in r.failure.detail


def test_a_trajectory_shifted_through_a_neighbour(stack):
    # shift the first motion (to b1) by b1 -> b2 and 2 cm further along the approach, so
    # that the palm pushes into b2 instead of touching b1
    trajs = list(stack.trajectories)
    t0 = trajs[0]
    shift = np.array([-0.02, 0.4, 0.0])
    trajs[0] = Trajectory(t0.times, t0.positions + shift, t0.rotations)
    r = execute(_copy(stack, trajectories=trajs))
    assert not r.ok
    assert (r.failure.action, r.failure.check) == (0, "collision")
    assert "b2" in r.failure.objects and r.failure.t is not None


def test_simulate_cli_with_picture(tmp_path, capsys):
    from utamp.cli import main
    png = tmp_path / "shelf.png"
    assert main(["simulate", "shelf", "--png", str(png)]) == 0
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and png.stat().st_size > 10_000
    assert "ok" in capsys.readouterr().out


@settings(max_examples=15, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.lists(st.tuples(st.integers(0, 3), st.integers(0, 3)), min_size=3, max_size=4,
                unique=True), st.data())
def test_an_object_nudged_into_the_hand_path_is_reported(cells, data):
    """Random stacks: the plan executes ok; then a bystander block is moved onto a point of
    the first motion's path (after planning), and the simulator reports that collision."""
    positions = [(-0.3 + 0.2 * cx, -0.3 + 0.2 * cy) for cx, cy in cells]
    top, bottom = 0, 1
    scene = load_scene(_table_scene(positions, top, bottom))
    sol = solve_scene(scene, samples=40)
    assert execute(sol).ok
    first = next(k for k, t in enumerate(sol.trajectories) if t is not None)
    tr = sol.trajectories[first]
    k = data.draw(st.integers(5, 34))                  # a point well inside the path
    p = tr.positions[k]
    bystander = "b2"
    moved = [dataclasses.replace(i, pose=Pose(p, np.eye(3))) if i.name == bystander else i
             for i in scene.items]
    nudged = dataclasses.replace(sol, scene=dataclasses.replace(scene, items=tuple(moved)))
    r = execute(nudged)
    assert not r.ok
    assert r.failure.check == "collision" and bystander in r.failure.objects
    assert r.failure.action <= first
