"""Tables with containers and the defaults a user leaves (tests/scene_gen.
random_shelf_scene), and what they showed: the free tabletop parts must take the boxes
stored in spaces too, and the simulator must judge a place onto a box or a part lying on
its side by the level face."""

from __future__ import annotations

import pytest

from utamp.execution import solve_scene
from utamp.run import execute
from utamp.scene import load_scene

from .conftest import assert_plan_valid
from .scene_gen import random_shelf_scene, table_scene


def test_a_box_stored_in_a_space_larger_than_any_on_the_table_can_be_put_on_it(tmp_path):
    """random_shelf_scene(9): b4 (5.45 cm) stands in a cell, every box on the table is
    smaller; the free parts were sized by those alone, so 'b4 on table' had no place."""
    scene = load_scene(random_shelf_scene(9))
    big = max(i.size[0] for i in scene.items if i.kind == "object")
    parts = [b for b in scene.boxes if scene.table_of(b.name)]
    assert any(min(p.size[:2]) >= big - 1e-9 for p in parts)
    sol = solve_scene(scene)
    assert sol.solved, sol.stats.get("reason")
    assert_plan_valid(tmp_path, sol.task.domain, sol.task.problem, sol.plan)
    report = execute(scene, sol)
    assert report.ok and report.goal_reached, str(report.failure)


def test_a_place_onto_a_box_lying_on_its_side_is_judged_by_its_level_face():
    """b5 lies on its side at the start, so its tabletop part is turned as it is: the
    simulator took the part's own x and y as level and refused to put b5 back on it."""
    text = table_scene("lying", ["b4 on b5", "hand empty"], {
        "b4": ([0.042, 0.042, 0.042], [0.45, -0.2, 0.021]),
        "b5": ([0.065, 0.05, 0.06], [0.45, 0.1, 0.0325])}, robot='model = "none"\n')
    text = text.replace("position = [0.45, 0.1, 0.0325]",
                        "position = [0.45, 0.1, 0.0325]\nrpy = [0, 1.5707963267948966, 0]")
    scene = load_scene(text)
    sol = solve_scene(scene)
    assert sol.solved
    report = execute(scene, sol)
    assert report.ok and report.goal_reached, str(report.failure)


@pytest.mark.parametrize("seed", [2, 22, 27, 37])
def test_random_shelves_execute_to_the_goal(tmp_path, seed):
    """Into cells, out onto the table and onto boxes (hybrid mode, every grasp and
    placement): VAL and the lifted validator accept the plan, the simulator reaches the
    goal by the boxes' poses."""
    scene = load_scene(random_shelf_scene(seed))
    sol = solve_scene(scene)
    assert sol.solved, sol.stats.get("reason")
    assert_plan_valid(tmp_path, sol.task.domain, sol.task.problem, sol.plan)
    report = execute(scene, sol)
    assert report.ok and report.goal_reached, str(report.failure)
