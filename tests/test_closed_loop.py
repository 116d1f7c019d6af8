"""The closed loop after a push (issue 11): objects pushed partly over a support, into a
hand-room cell, or while the hand holds something are perceived so the next plan runs."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from utamp.domains import vocabulary as V
from utamp.execution import plan_solution, solve_scene
from utamp.execution.problem import utamp_task
from utamp.geometry import Box, Pose, perceive
from utamp.run import execute
from utamp.scene import load_scene, scene_path
from utamp.search import solve

from .conftest import assert_plan_valid


def _moved(scene, name: str, xy, yaw_deg: float = 0.0):
    c, s = np.cos(np.radians(yaw_deg)), np.sin(np.radians(yaw_deg))
    rz = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
    items = tuple(dataclasses.replace(i, pose=Pose(np.array([*xy, i.pose.position[2]]),
                                                   rz @ i.pose.rotation))
                  if i.name == name else i for i in scene.items)
    return dataclasses.replace(scene, items=items)


@pytest.fixture(scope="module")
def dinner():
    return load_scene(scene_path("dinner-for-two"))


def test_an_object_partly_over_a_support_rests_on_it_askew(dinner):
    # bglass1 pushed 3.5 cm past the dishwasher's centre: its centroid is over the table
    scene = _moved(dinner, "bglass1", (0.335, 0.2), 10.0)
    assert scene.leaning == {"bglass1": "dishw"}
    facts = set(perceive(scene).pddl())
    assert {"(oc under bglass1 dishw)", "(oc on dishw bglass1)", "(askew bglass1)"} <= facts
    # no tabletop part of its own: nothing could be placed where it stands
    own = [b for b in scene.boxes if b.kind == "support" and b.name.startswith("table")
           and np.allclose(b.pose.position[:2], (0.335, 0.2))]
    assert not own


def test_an_askew_object_is_placed_again_before_its_process(tmp_path, dinner):
    scene = _moved(dinner, "bglass1", (0.335, 0.2), 10.0)
    task = utamp_task(scene, goal_atoms=("(cleaned bglass1)", "(oc in hand air)"))
    res = solve(task.domain, task.problem, encoding="strips")
    assert res.solved
    names = [(s.name, s.args[0]) for s in res.steps]
    assert names[-1] == ("clean", "bglass1")
    assert ("pick", "bglass1") in names[:-1] and ("place", "bglass1") in names[:-1]
    assert_plan_valid(tmp_path, task.domain, task.problem, res.plan)
    report = execute(scene, plan_solution(scene, task, res.steps))
    assert report.ok, str(report.failure)


def test_resting_contact_is_mutual():
    # a block yawed and shifted on a part: its centroid is in the part's on-space, the
    # part's centroid is not in the block's under-space; both relations hold
    part = Box("p", np.full(3, 0.05), Pose(np.array([0.0, 0.0, -0.025]), np.eye(3)),
               "support")
    c, s = np.cos(np.radians(30)), np.sin(np.radians(30))
    block = Box("b", np.array([0.05, 0.03, 0.05]),
                Pose(np.array([0.02, 0.02, 0.025]),
                     np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])), "object")
    facts = set(perceive([part, block], robot_base=np.array([1.0, 0.0, 0.0])).pddl())
    assert {"(oc on p b)", "(oc under b p)"} <= facts


def test_a_block_in_a_hand_room_cell_is_picked_and_none_is_placed_in_one():
    scene = load_scene(scene_path("green-blocks"))
    first = solve_scene(scene)
    # room1-10 lies between the blue and the cyan columns with spaces on its four sides, so
    # the hand has room to take a block out of it (in many other cells it has not: the
    # domain then proves the goal unreachable, as it should)
    room = next(i for i in scene.items if i.name == "room1-10")
    assert V.ROOM_TAG in room.tags
    block = "bcyan1"
    moved = _moved(scene, block, room.pose.position[:2])
    sol = solve_scene(moved, goal_atoms=first.task.goal_atoms)
    assert sol.solved, sol.status
    rooms = {i.name for i in scene.items if V.ROOM_TAG in i.tags}
    assert any(s.name == "pick-space" and s.args[:2] == (block, room.name) for s in sol.steps)
    assert not any(s.name == "place-space" and s.args[1] in rooms for s in sol.steps)
    assert execute(moved, sol).ok


def _pushed_while_holding(scene, sol, disturb: int, wanted, seeds: int = 12):
    """The execution of the first seed (of ``seeds``) whose first push with something
    held finds ``wanted(held)`` true."""
    for seed in range(seeds):
        r = execute(scene, sol, disturb=disturb, seed=seed)
        held = next((d.holding for d in r.disturbances if d.holding), None)
        if wanted(held):
            return r
    raise AssertionError(f"no push of seeds 0-{seeds - 1} came while the hand held one")


def test_a_push_with_the_hand_full_replans_from_the_grasp():
    scene = load_scene(scene_path("green-blocks"))
    sol = solve_scene(scene)
    # the first seed whose push comes while a block is held (seed 7 of 0-11 pushed bcyan2
    # while bgreen1 was held under the plan of 2026-12-22; the plan decides which seed)
    r = _pushed_while_holding(scene, sol, 1, lambda held: held is not None)
    d = r.disturbances[0]
    held = d.holding
    assert d.obj != held
    assert r.ok and r.goal_reached, str(r.failure)
    new = r.solutions[1]
    init = new.task.problem.split("(:init", 1)[1].split("(:goal", 1)[0]
    assert f"(oc in hand {held})" in init and "(oc in hand air)" not in init
    assert new.steps[0].args[0] == held and new.actions[0].kind == "moveH"


def test_the_held_object_keeps_its_size_facts(dinner):
    """Perception leaves the held object out, but not its sizes: without (can-support s o)
    for it, no Place could put it down, and 15 of 20 pushed dinner runs ended unsolvable
    once the size rule came in."""
    task = utamp_task(dinner, held=("bglass1", ("front", "left", "right")))
    init = task.problem.split("(:init", 1)[1].split("(:goal", 1)[0]
    assert "(can-support dishw bglass1)" in init and "(oc in hand bglass1)" in init
    sol = solve_scene(dinner)
    # the first seed with a push while a glass is held (seed 0 pushed with bglass1 held
    # under the plan before 2026-12-22; the plan decides which seed)
    r = _pushed_while_holding(dinner, sol, 3, lambda held: (held or "").startswith("bglass"))
    assert r.ok and r.goal_reached, str(r.failure)
