"""The simulator beyond collisions: falls, processes, solid containers, random scenes."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from utamp.execution import Trajectory, solve_scene, spline_trajectory
from utamp.execution.tamp import tamp_actions
from utamp.geometry.motion import RESOLUTION, densify
from utamp.run import execute
from utamp.scene import load_scene, scene_path
from utamp.search.plan import as_steps
from utamp.sim.walls import container_walls

from .test_execution import _table_scene


def _copy(sol, **kw):
    if "plan" in kw:  # a Solution holds its plan as steps; ``plan`` is their IPC text
        kw["steps"] = as_steps(kw.pop("plan"))
    return dataclasses.replace(sol, **kw)


def test_picking_the_bottom_of_a_stack_drops_the_top():
    """After b0 is stacked on b1, a plan that picks b1 makes b0 fall: reported at that
    grasp, naming both."""
    scene = load_scene(_table_scene([(0.0, -0.2), (0.0, 0.2)], 0, 1))
    sol = solve_scene(scene)
    assert execute(scene, sol).ok
    stacked = dataclasses.replace(scene, items=tuple(
        dataclasses.replace(i, pose=sol.final_poses[i.name]) if i.name in sol.final_poses
        else i for i in scene.items))
    pick = next(s for s in sol.plan if s.startswith("(pick b0 "))
    plan = [pick.replace("(pick b0 ", "(pick b1 ")]
    acts, _ = tamp_actions(stacked, plan)
    trajs = [spline_trajectory(list(a.via), 40) if a.via else None for a in acts]
    bad = _copy(sol, scene=stacked, plan=plan, actions=acts, trajectories=trajs)
    r = execute(stacked, bad)
    assert not r.ok
    assert (r.failure.action, r.failure.check, r.failure.objects) == (1, "fall", ("b0", "b1"))
    assert r.failure.step == "Pk(b1,table1)"


def test_a_floating_object_at_the_start_falls():
    scene = load_scene(scene_path("stack"))
    sol = solve_scene(scene)
    up = [dataclasses.replace(i, pose=dataclasses.replace(
        i.pose, position=i.pose.position + [0, 0, 0.02])) if i.name == "b2" else i
        for i in scene.items]
    r = execute(dataclasses.replace(scene, items=tuple(up)), sol)
    assert (r.failure.check, r.failure.objects, r.failure.step) == ("fall", ("b2",), "start")


def test_cleaning_needs_the_dishwasher():
    """dinner-for-two executes ok; the same solution with one clean step naming the
    microwave fails at that step: the glass is on the dishwasher."""
    scene = load_scene(scene_path("dinner-for-two"))
    sol = solve_scene(scene)
    r = execute(scene, sol)
    assert r.ok and r.checks["process"] == sum(a.kind == "process" for a in sol.actions)
    k = next(i for i, s in enumerate(sol.plan) if s.startswith("(clean "))
    plan = list(sol.plan)
    plan[k] = plan[k].replace(" dishw ", " microw ")
    r = execute(scene, _copy(sol, plan=plan))
    i = next(j for j, a in enumerate(sol.actions) if a.step == k)
    glass = sol.plan[k].split()[1]
    assert (r.failure.action, r.failure.check, r.failure.objects) == (i, "process",
                                                                      (glass, "microw"))


def _solid_scene() -> str:
    """mixed.toml with s1 solid: b1 leaves it through the open side."""
    text = open(scene_path("mixed")).read()
    return text.replace('name = "s1"\nsize = [0.1, 0.1, 0.1]\nposition = [0.0, 0.5, 0.05]',
                        'name = "s1"\nsize = [0.1, 0.1, 0.1]\nposition = [0.0, 0.5, 0.05]\n'
                        'tags = ["solid"]')


def test_solid_container_walls_open_towards_the_robot():
    scene = load_scene(_solid_scene())
    s1 = next(i for i in scene.items if i.name == "s1")
    walls = {b.name: b for b in container_walls(s1, scene.robot_base)}
    assert set(walls) == {"s1/floor", "s1/back", "s1/left", "s1/right"}   # robot at +x
    assert walls["s1/back"].pose.position[0] < s1.pose.position[0]


def test_a_solid_container_is_entered_only_through_its_opening():
    scene = load_scene(_solid_scene())
    sol = solve_scene(scene)
    assert execute(scene, sol).ok
    # slide the motion's last fifth into s1 sideways by 3 cm: a finger meets the side wall
    k = next(i for i, a in enumerate(sol.actions) if a.kind == "moveF" and a.obj == "b1")
    t = sol.trajectories[k]
    ramp = np.clip((t.times - 0.8) / 0.2, 0.0, 1.0)[:, None]
    trajs = list(sol.trajectories)
    trajs[k] = Trajectory(t.times, t.positions + ramp * [0.0, 0.03, 0.0], t.rotations)
    r = execute(scene, _copy(sol, trajectories=trajs))
    assert (r.failure.action, r.failure.check) == (k, "collision")
    assert "s1/left" in r.failure.objects


def test_densify_bounds_every_step():
    sol = solve_scene(load_scene(scene_path("stack")), samples=8)
    t = sol.trajectories[0]
    d = densify(t, reach=0.1)
    steps = np.linalg.norm(np.diff(d.positions, axis=0), axis=1)
    assert steps.max() <= RESOLUTION + 1e-12 and len(d.times) > len(t.times)
    assert np.allclose(d.positions[[0, -1]], t.positions[[0, -1]])
    # the given samples are kept, in order
    assert all(np.isclose(d.positions, p).all(axis=1).any() for p in t.positions)


@pytest.mark.parametrize("name", ["green-blocks", "dinner-for-two"])
def test_paper_tasks_execute_ok(name):
    scene = load_scene(scene_path(name))
    sol = solve_scene(scene)
    r = execute(scene, sol)
    assert r.ok and r.goal_reached, str(r.failure)
    assert r.checks["grasp"] == r.checks["placement"] == sum(a.kind == "grasp"
                                                             for a in sol.actions)
