"""Execution: TAMP actions and trajectories; replaying them reproduces the goal when the
final scene is perceived again."""

from __future__ import annotations

import json
import tempfile
from pathlib import Path

import numpy as np
import pytest
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

from utamp.execution import solve_scene
from utamp.geometry import Box, perceive
from utamp.run import execute
from utamp.scene import load_scene, open_scene, scene_path, shipped_scenes

from .conftest import assert_fd_finds_no_plan, assert_plan_valid, sized


def reperceived(solution) -> set[str]:
    """Facts of the final scene: objects at their final poses, everything else unchanged
    (tabletop parts are not regenerated: they stay where they were made)."""
    boxes = [Box(b.name, b.size, solution.final_poses.get(b.name, b.pose), b.kind)
             for b in solution.scene.boxes]
    return set(perceive(boxes, solution.scene.robot_base).pddl())


def geometric_goal(solution) -> list[str]:
    return [g for g in solution.task.goal_atoms if g.startswith("(oc ") and
            "hand" not in g]


@pytest.mark.parametrize("name", shipped_scenes())
def test_replay_reproduces_the_goal(tmp_path, name):
    sol = solve_scene(load_scene(scene_path(name)))
    assert sol.solved
    assert_plan_valid(tmp_path, sol.task.domain, sol.task.problem, sol.plan)
    facts = reperceived(sol)
    missing = [g for g in geometric_goal(sol) if g not in facts]
    assert not missing, missing
    expected = {"pick": ["moveF", "grasp"], "pick-space": ["moveF", "grasp"],
                "place": ["moveH", "release"], "place-space": ["moveH", "release"],
                "clean": ["process"], "cook": ["process"]}
    kinds = [k for step in sol.plan for k in expected[step.strip("()").split()[0]]]
    assert [a.kind for a in sol.actions] == kinds


def test_trajectories_pass_through_their_waypoints():
    sol = solve_scene(load_scene(scene_path("stack")), samples=400)
    for a, tr in zip(sol.actions, sol.trajectories, strict=True):
        if tr is None:
            continue
        assert np.allclose(tr.positions[0], a.hand_start.position)
        assert np.allclose(tr.positions[-1], a.hand_end.position)
        assert np.allclose(tr.rotations[-1], a.hand_end.rotation, atol=1e-9)
        for R in tr.rotations:
            assert np.allclose(R.T @ R, np.eye(3), atol=1e-9)
        assert any(w.isclose(a.pre) for w in a.via)
        for w in a.via:  # every waypoint, the pre-pose among them, lies on the path
            assert np.linalg.norm(tr.positions - w.position, axis=1).min() < 5e-3
        # the last leg is the approach: straight from the pre-pose to the contact
        tail = tr.positions[tr.times >= tr.times[np.argmin(
            np.linalg.norm(tr.positions - a.pre.position, axis=1))]]
        d = a.hand_end.position - a.pre.position
        off = np.cross(tail - a.pre.position, d / np.linalg.norm(d))
        assert np.abs(off).max() < 1e-6


@pytest.mark.parametrize("name", shipped_scenes())
def test_hand_origin_never_inside_another_box(name):
    """A first, partial collision check (the full one, with the hand's palm and fingers and
    the held object, belongs to the simulator): along every trajectory the hand's origin
    stays out of every other object and support, at their current poses."""
    sol = solve_scene(load_scene(scene_path(name)), samples=120)
    assert sol.solved and sol.actions, sol.status
    boxes = {b.name: b for b in sol.scene.boxes if b.kind in ("object", "support")}
    world = {n: b.pose for n, b in boxes.items()}
    for a, tr in zip(sol.actions, sol.trajectories, strict=True):
        if tr is not None:
            for n, b in boxes.items():
                if n != a.obj:     # every sample at once, in the box's frame (Box.contains)
                    local = (tr.positions - world[n].position) @ world[n].rotation
                    inside = np.all(np.abs(local) <= b.size / 2.0 - 1e-6, axis=1)
                    assert not inside.any(), (a.step, a.kind, a.obj, n,
                                              tr.positions[inside][0])
        if a.kind == "release":
            world[a.obj] = a.object_pose


def test_second_move_starts_where_the_first_left(tmp_path):
    sol = solve_scene(load_scene(scene_path("shelf")))
    assert_plan_valid(tmp_path, sol.task.domain, sol.task.problem, sol.plan)
    moves = [a for a in sol.actions if a.kind == "moveF" and a.obj == "b2"]
    releases = [a for a in sol.actions if a.kind == "release" and a.obj == "b2"]
    assert len(moves) == 2
    assert moves[1].object_pose.isclose(releases[0].object_pose)


def test_solution_json(tmp_path):
    sol = solve_scene(load_scene(scene_path("stack")))
    assert_plan_valid(tmp_path, sol.task.domain, sol.task.problem, sol.plan)
    obj = json.loads(json.dumps(sol.to_json()))
    assert obj["paper_notation"] == ["Pk(b1,table1)", "Pl(b1,b2)"]
    assert len(obj["tamp_actions"]) == 4 and obj["trajectories"][1] is None
    assert len(obj["trajectories"][0]["position"]) == 50


def _shelf_scene(cols: int, blocks: list[int], goal_space: int, mover: int) -> str:
    """A one-row shelf of ``cols`` spaces with hand room around; blocks in some spaces."""
    lines = ['[scene]\nname = "rnd"\nrobot_base = [1.0, 0.0, 0.05]\n',
             '[robot]\nmodel = "none"\n',     # the floating hand's checks
             '[task]\nmode = "container"\ngrasps = [["front", "left", "right"]]\n'
             f'goal = ["b{mover} in s{goal_space}", "hand empty"]\n']

    def space(name, x, y, room):
        tag = '\ntags = ["room"]' if room else ""
        lines.append(f'[[space]]\nname = "{name}"\nsize = [0.1, 0.1, 0.1]\n'
                     f'position = [{x}, {y:.2f}, 0.05]{tag}\n')
    for c in range(cols):
        y = 0.1 * c
        space(f"s{c}", 0.0, y, False)
        space(f"f{c}", 0.1, y, True)
    space("endl", 0.0, -0.1, True)
    space("endr", 0.0, 0.1 * cols, True)
    for i, c in enumerate(blocks):
        lines.append(f'[[object]]\nname = "b{i}"\nsize = [0.05, 0.05, 0.05]\n'
                     f'position = [0.0, {0.1 * c:.2f}, 0.025]\n')
    return "\n".join(lines)


@settings(max_examples=sized(25), deadline=None,
          suppress_health_check=[HealthCheck.too_slow])
@given(st.integers(3, 6).flatmap(lambda n: st.tuples(
    st.just(n), st.lists(st.integers(0, n - 1), min_size=1, max_size=n - 1, unique=True),
    st.integers(0, n - 1))))
def test_random_shelves(args):
    """Random shelves and goals: when a plan exists it is valid, replaying its poses puts
    the block in the goal space as perceived again, and the simulator executes it without a
    failed check; when none is found, Fast Downward finds none either."""
    cols, blocks, goal = args
    assume(goal not in blocks[1:])  # the goal space holds another block: not asked for
    scene = load_scene(_shelf_scene(cols, blocks, goal, 0))
    sol = solve_scene(scene)
    if not sol.solved:       # Fast Downward, independently, finds no plan either
        assert sol.status == "unsolvable"
        assert_fd_finds_no_plan(sol.task.domain, sol.task.problem)
        return
    with tempfile.TemporaryDirectory() as tmp:
        assert_plan_valid(Path(tmp), sol.task.domain, sol.task.problem, sol.plan)
    assert f"(oc in s{goal} b0)" in reperceived(sol)
    r = execute(scene, sol)
    assert r.ok and r.goal_reached, str(r.failure)


def _table_scene(positions: list[tuple[float, float]], top: int, bottom: int) -> str:
    lines = ['[scene]\nname = "rnd-stack"\nrobot_base = [1.0, 0.0, 0.0]\n',
             '[robot]\nmodel = "none"\n',     # the floating hand's checks
             '[task]\nmode = "support"\ngrasps = [["front", "left", "right"]]\n'
             f'placements = [["under", "on"]]\ngoal = ["b{top} on b{bottom}", "hand empty"]\n',
             '[[table]]\nname = "table"\nsize = [1.0, 1.0, 0.05]\n'
             'position = [0.0, 0.0, -0.025]\n']
    for i, (x, y) in enumerate(positions):
        lines.append(f'[[object]]\nname = "b{i}"\nsize = [0.05, 0.05, 0.05]\n'
                     f'position = [{x:.3f}, {y:.3f}, 0.025]\n')
    return "\n".join(lines)


@settings(max_examples=sized(20), deadline=None,
          suppress_health_check=[HealthCheck.too_slow])
@given(st.lists(st.tuples(st.integers(0, 3), st.integers(0, 3)), min_size=2, max_size=4,
                unique=True), st.data())
def test_random_stacks(cells, data):
    """Random blocks on a table and a random "bi on bj": a valid plan whose replayed poses,
    perceived again, put bi on bj."""
    positions = [(-0.3 + 0.2 * cx, -0.3 + 0.2 * cy) for cx, cy in cells]
    top = data.draw(st.integers(0, len(cells) - 1))
    bottom = data.draw(st.integers(0, len(cells) - 1).filter(lambda b: b != top))
    sol = solve_scene(load_scene(_table_scene(positions, top, bottom)))
    assert sol.solved
    with tempfile.TemporaryDirectory() as tmp:
        assert_plan_valid(Path(tmp), sol.task.domain, sol.task.problem, sol.plan)
    facts = reperceived(sol)
    assert f"(oc under b{top} b{bottom})" in facts and f"(oc on b{bottom} b{top})" in facts


@pytest.mark.parametrize("which", ["green-blocks-panda", "random", "capitals",
                                   "green-blocks", "kitchen:3", "random-hand"])
def test_parsed_task_is_the_problem_text_parsed(which):
    """The search reads a task with its initial facts (perception's, the static ones, the
    arm's) added as atoms (parsed_task), not read back from the text: the same domain and
    problem as parsing the whole text, names in capitals included (PDDL is read
    lower-cased); with the floating hand too."""
    from tests.scene_gen import random_default_scene
    arm = which in ("green-blocks-panda", "random", "capitals")
    if arm:
        pytest.importorskip("pybullet")
    from utamp.execution.problem import utamp_task
    from utamp.search.pddl import parse_domain, parse_problem
    if which == "random":
        scene = load_scene(random_default_scene(11, robot=None))
    elif which == "capitals":
        scene = load_scene('[scene]\nname = "Caps"\nrobot_base = [0.0, 0.0, 0.0]\n'
                           '[task]\nmode = "support"\ngoal = ["Small on Big"]\n'
                           '[[table]]\nname = "Table"\nsize = [0.6, 0.8, 0.05]\n'
                           'position = [0.5, 0.0, -0.025]\n'
                           '[[object]]\nname = "Big"\nsize = [0.06, 0.06, 0.06]\n'
                           'position = [0.45, 0.1, 0.03]\n'
                           '[[object]]\nname = "Small"\nsize = [0.04, 0.04, 0.04]\n'
                           'position = [0.45, -0.1, 0.02]\n')
    elif which == "random-hand":
        scene = load_scene(random_default_scene(11))
    elif which == "kitchen:3":
        scene = open_scene(which)
    else:
        scene = load_scene(scene_path(which))
    task = utamp_task(scene)
    assert task.lean_problem and task.lean_init
    assert (task.arm is not None and bool(task.arm.facts)) == arm
    dom, prob = task.parsed()
    ref = parse_problem(task.problem, parse_domain(task.domain))
    assert prob.init == ref.init and prob.goal == ref.goal and prob.objects == ref.objects
    assert len(prob.init) > len(parse_problem(task.lean_problem, dom).init)
    assert task.parsed() is task.parsed()               # kept with the task
