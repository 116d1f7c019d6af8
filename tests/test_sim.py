"""The simulator's verification core: it passes good solutions and names what breaks a bad
one (the first failing action, the check, the objects)."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

from utamp.execution import Trajectory, solve_scene, spline_trajectory
from utamp.execution.tamp import tamp_actions
from utamp.geometry import Pose
from utamp.run import execute
from utamp.scene import load_scene, scene_path, shipped_scenes
from utamp.sim import hand_parts

from .conftest import sized
from .test_execution import _table_scene


@pytest.fixture(scope="module")
def stack():
    return solve_scene(load_scene(scene_path("stack")), samples=30)


@pytest.mark.parametrize("name", shipped_scenes())
def test_shipped_solutions_execute_ok(name):
    """Every shipped scene executes as planned; the -panda ones with the Panda following
    the hand (its checks ran, none failed: no arm replan)."""
    sol = solve_scene(load_scene(scene_path(name)), samples=20)
    report = execute(sol.scene, sol)
    assert report.ok, str(report.failure)
    moves = sum(a.kind in ("moveF", "moveH") for a in sol.actions)
    assert report.samples >= 20 * moves
    assert not report.arm_replans, [str(r) for r in report.arm_replans]
    if name.endswith("-panda"):
        assert report.arm["model"] == "panda" and sol.stats["kin"] == "arm", report.arm
        assert report.arm["samples"] >= report.samples / 2, report.arm


def test_every_hand_only_scene_has_a_panda_twin():
    names = set(shipped_scenes())
    for n in names:
        robot = load_scene(scene_path(n)).robot.model
        assert (robot == "none") == (not n.endswith("-panda")), (n, robot)
        if robot == "none":
            assert f"{n}-panda" in names, n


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
    r = execute(stack.scene, _copy(stack, acts, trajs))
    assert not r.ok
    assert (r.failure.check, r.failure.objects) == ("placement", ("b1",))
    assert r.failure.step == "Pl(b1,b2)" and "not held" in r.failure.detail


def test_a_grasp_part_swapped(stack):
    acts = list(stack.actions)
    i = next(k for k, a in enumerate(acts) if a.kind == "grasp")
    g = acts[i].grasp                          # the fingers swapped, the hand not turned
    acts[i] = dataclasses.replace(acts[i], grasp=(g[0], g[2], g[1]))
    r = execute(stack.scene, _copy(stack, acts))
    assert not r.ok
    assert (r.failure.action, r.failure.check, r.failure.objects) == (i, "grasp", ("b1",))
    assert r.failure.step == "Pk(b1,table1)"
    assert r.failure.detail == f"the finger1 does not face b1's {g[2]} face"


def test_a_grasp_short_of_the_face(stack):
    # the first motion stops 5 mm before b1's front face: the palm does not touch it
    trajs = list(stack.trajectories)
    t0 = trajs[0]
    back = -t0.rotations[-1][:, 2] * 0.005          # against the approach direction
    ramp = np.clip((np.arange(len(t0.times)) - (len(t0.times) - 5)) / 4, 0.0, 1.0)[:, None]
    trajs[0] = Trajectory(t0.times, t0.positions + ramp * back, t0.rotations)
    acts = list(stack.actions)
    r = execute(stack.scene, _copy(stack, acts, trajs))
    assert (r.failure.action, r.failure.check, r.failure.objects) == (1, "grasp", ("b1",))
    assert "the palm is 5.0 mm short of b1's front face" in r.failure.detail


def test_a_place_onto_an_occupied_support(stack):
    # the plan puts b1 on b2; sent to table2 instead, where b2 stands, the held b1 runs
    # into b2 at the end of its motion
    plan = [s.replace("(place b1 b2 ", "(place b1 table2 ") for s in stack.plan]
    assert plan != stack.plan
    acts, _ = tamp_actions(stack.scene, plan)
    trajs = [spline_trajectory(list(a.via), 30) if a.via else None for a in acts]
    r = execute(stack.scene, _copy(stack, acts, trajs))
    assert not r.ok
    i = next(k for k, a in enumerate(acts) if a.kind == "moveH")
    assert (r.failure.action, r.failure.check, r.failure.objects) == (i, "collision",
                                                                      ("b1", "b2"))
    assert r.failure.t == pytest.approx(1.0, abs=0.1)


def test_a_release_on_the_wrong_support(stack):
    # the hand puts b1 on b2 but the release names table2: the support check says so
    acts = list(stack.actions)
    i = next(k for k, a in enumerate(acts) if a.kind == "release")
    acts[i] = dataclasses.replace(acts[i], support="table2")
    r = execute(stack.scene, _copy(stack, acts))
    assert (r.failure.action, r.failure.check, r.failure.objects) == (i, "placement",
                                                                      ("b1", "table2"))
    assert "+0.050 m off table2's top face" in r.failure.detail


def test_a_trajectory_shifted_through_a_neighbour(stack):
    # shift the first motion (to b1) by b1 -> b2 and 2 cm further along the approach, so
    # that the palm pushes into b2 instead of touching b1; the shift grows in over the
    # first fifth of the motion, which still starts where the hand is
    trajs = list(stack.trajectories)
    t0 = trajs[0]
    ramp = np.clip(np.arange(len(t0.times)) / (0.2 * len(t0.times)), 0.0, 1.0)[:, None]
    shift = np.array([-0.02, 0.4, 0.0])
    trajs[0] = Trajectory(t0.times, t0.positions + ramp * shift, t0.rotations)
    r = execute(stack.scene, _copy(stack, trajectories=trajs))
    assert not r.ok
    assert (r.failure.action, r.failure.check) == (0, "collision")
    assert "b2" in r.failure.objects and r.failure.t is not None


def test_a_motion_that_does_not_start_at_the_hand(stack):
    trajs = list(stack.trajectories)
    t0 = trajs[0]
    trajs[0] = Trajectory(t0.times, t0.positions + [0.0, 0.0, 0.01], t0.rotations)
    r = execute(stack.scene, _copy(stack, trajectories=trajs))
    assert (r.failure.action, r.failure.check) == (0, "motion")


def test_simulate_cli_with_picture(tmp_path, capsys):
    from utamp.cli import main
    png = tmp_path / "shelf.png"
    assert main(["simulate", "shelf", "--png", str(png)]) == 0
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and png.stat().st_size > 10_000
    assert "ok" in capsys.readouterr().out


@settings(max_examples=sized(15), deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.lists(st.tuples(st.integers(0, 3), st.integers(0, 3)), min_size=3, max_size=4,
                unique=True), st.data())
def test_an_object_nudged_into_the_hand_path_is_reported(cells, data):
    """Random stacks: the plan executes ok; then a bystander block is slid along the table
    to a point of the first motion's path, after planning, and the simulator reports that
    collision in that motion."""
    positions = [(-0.3 + 0.2 * cx, -0.3 + 0.2 * cy) for cx, cy in cells]
    scene = load_scene(_table_scene(positions, 0, 1))
    sol = solve_scene(scene, samples=40)
    report = execute(scene, sol)
    assert report.ok and report.goal_reached
    first = next(k for k, t in enumerate(sol.trajectories) if t is not None)
    target = sol.actions[first].obj
    tr = sol.trajectories[first]
    xy = np.array(positions)
    # path points at table level that a block centred there can stand on, clear of all
    low = [k for k in range(len(tr.times)) if tr.positions[k, 2] < 0.05
           and np.min(np.linalg.norm(xy - tr.positions[k, :2], axis=1)) > 0.056]
    assume(low)
    k = data.draw(st.sampled_from(low))
    bystander = data.draw(st.sampled_from([f"b{i}" for i in range(len(cells))
                                           if f"b{i}" != target]))
    at = Pose(np.array([*tr.positions[k, :2], 0.025]), np.eye(3))
    moved = [dataclasses.replace(i, pose=at) if i.name == bystander else i
             for i in scene.items]
    r = execute(dataclasses.replace(scene, items=tuple(moved)), sol)
    assert not r.ok and not r.goal_reached
    assert (r.failure.action, r.failure.check) == (first, "collision")
    assert bystander in r.failure.objects


def test_a_box_lower_than_the_fingers_is_taken_from_the_top_and_put_down():
    """A 2.5 cm box taken from the top: the fingers reach at most its depth when they
    close (utamp.sim.hand), and so on the way down, empty (they came down 4 cm long and
    entered the table); and after the release, rising empty from a short box on a stack,
    no deeper than at the release."""
    from .scene_gen import table_scene
    text = table_scene("short-box", ["s on big", "t on s", "hand empty"], {
        "s": ([0.045, 0.04, 0.025], [0.45, 0.1, 0.0125]),
        "t": ([0.04, 0.04, 0.05], [0.55, 0.1, 0.025]),
        "big": ([0.06, 0.06, 0.06], [0.5, -0.1, 0.03])}, robot='model = "none"\n',
        task='grasps = [["on", "front", "back"]]\nplacements = [["under", "on"]]\n')
    sol = solve_scene(load_scene(text))
    assert sol.solved
    report = execute(sol.scene, sol)
    assert report.ok, str(report.failure)
