"""The default grasps and placements planned up to the boxes' symmetry
(utamp.geometry.symmetry): the reduced task keeps a plan wherever the full one has one,
its plans are plans of the full task, and they execute."""

from __future__ import annotations

import itertools
import random
import re

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from utamp.execution import solve_scene
from utamp.execution.problem import utamp_task
from utamp.geometry import SIDES, base2base, legal_grasps, opposite
from utamp.geometry.symmetry import one_per_mirror, upright_placements
from utamp.run import execute
from utamp.scene import load_scene

from .conftest import assert_plan_valid, sized
from .scene_gen import spread

B2B = {(b2, p2, p1): b1 for b2, p2, p1, b1 in base2base()}
GRASPS = legal_grasps()


def _perp(a: str, b: str) -> bool:
    return a != b and a != opposite(b)


def _kin(test: str, base: str, top: str, palm: str) -> bool:
    """The domain's two static Kin tests: the palm not opposite the side nearest the
    robot (paper), or on that side or on top (base-or-top)."""
    return palm != opposite(base) if test == "paper" else palm in (base, top)


def _place_ok(test: str, g, face: str, b2: str, p2: str) -> bool:
    """Place with grasp ``g``, ``face`` down, on part ``p2`` of a support whose base side
    is ``b2``: the face is not held, and Kin holds for the base the placement gives."""
    return face not in g and _kin(test, B2B[(b2, p2, face)], opposite(face), g[0])


def _misses(test: str, picks, faces) -> int:
    """Support orientations where some grasp of ``picks`` puts the box down on some side
    but none puts it down on one of ``faces``."""
    bad = 0
    for b2, p2 in itertools.product(SIDES, SIDES):
        if not _perp(b2, p2):
            continue
        full = any(_place_ok(test, g, f, b2, p2) for g in picks for f in SIDES)
        bad += full and not any(_place_ok(test, g, f, b2, p2) for g in picks for f in faces)
    return bad


@pytest.mark.parametrize("test", ["paper", "base-or-top"])
def test_upright_placement_loses_no_move(test):
    """The reduction's lemma, over every case: a box standing upright (any side nearest
    the robot) that some grasp can put down on some side, some grasp can put down on
    'under', on a support of any orientation."""
    for base in SIDES:
        if _perp(base, "under"):
            picks = [g for g in GRASPS if "under" not in g and _kin(test, base, "on", g[0])]
            assert picks and _misses(test, picks, ["under"]) == 0


@pytest.mark.parametrize("test", ["paper", "base-or-top"])
def test_a_top_grasp_can_be_made_wherever_any_grasp_can(test):
    """For a box standing upright with any of its horizontal sides blocked by a neighbour,
    any horizontal side nearest the robot, put down upright on any support whose side
    nearest the robot is horizontal: when some grasp can take it and put it down, a top
    grasp can."""
    horizontal = ["left", "right", "front", "back"]
    tops = [g for g in GRASPS if g[0] == "on"]
    cases = 0
    for n in range(5):
        for blocked in itertools.combinations(horizontal, n):
            for base, b2 in itertools.product(horizontal, horizontal):
                def ok(g, blocked=blocked, base=base, b2=b2):
                    return ("under" not in g and not set(g) & set(blocked)
                            and _kin(test, base, "on", g[0])
                            and _place_ok(test, g, "under", b2, "on"))
                if any(map(ok, GRASPS)):
                    cases += 1
                    assert any(map(ok, tops)), (blocked, base, b2)
    assert cases > 100


def test_a_box_from_a_space_is_why_hybrid_scenes_keep_every_placement():
    """Taken from a space with room on its front, left and right only, a box is held with
    the palm on its front; put down upright where the robot faces its back, the palm would
    face away from the robot (paper's Kin): only another side down works."""
    picks = [g for g in GRASPS if set(g) <= {"front", "left", "right"}
             and _kin("paper", "left", "on", g[0])]
    assert picks and _misses("paper", picks, ["under"]) > 0


def test_a_box_on_its_side_is_why_the_reduction_asks_for_upright_boxes():
    """The lemma fails for a box standing on another side (so such a scene is planned
    unreduced), and holds again with that side allowed too."""
    lost = 0
    for test, down, base in itertools.product(["paper", "base-or-top"], SIDES, SIDES):
        if not _perp(down, base):
            continue
        picks = [g for g in GRASPS if down not in g and _kin(test, base, opposite(down), g[0])]
        lost += _misses(test, picks, ["under"])
        assert _misses(test, picks, ["under", down]) == 0
    assert lost > 0


def test_the_reduced_lists():
    one = one_per_mirror(GRASPS)
    assert len(one) == 12 and all((p, b, a) not in one for p, a, b in one)
    assert len(upright_placements(
        [(a, b) for a in SIDES for b in SIDES] + [("in", "in")])) == 7


def _scene(rng: random.Random, kin: str, symmetry: bool) -> str:
    """2-4 cubes, one maybe standing on a larger one, turned about the vertical at random,
    grasps and placements left out; goals: random 'on' pairs and 'on table'."""
    n = rng.randint(2, 4)
    size = [round(rng.uniform(0.04, 0.06), 4) for _ in range(n)]
    pos = spread(rng, n, (0.35, 0.6), (-0.25, 0.25), 0.12)
    z = [s / 2 for s in size]
    if n >= 3 and rng.random() < 0.5:           # the smallest starts on the largest
        a, b = min(range(n), key=size.__getitem__), max(range(n), key=size.__getitem__)
        pos[a], z[a] = pos[b], size[b] + size[a] / 2
    pairs = [(i, j) for i in range(n) for j in range(n) if i != j]
    goal = [f"c{i} on c{j}" for i, j in rng.sample(pairs, rng.randint(1, 2))]
    if rng.random() < 0.3:
        goal.append(f"c{rng.randrange(n)} on table")
    lines = ['[scene]\nname = "sym"\nrobot_base = [0.0, 0.0, 0.0]\n'
             'free_tabletop_parts = true\n[robot]\nmodel = "none"\n',
             f'[task]\nmode = "support"\nkin = "{kin}"\nsymmetry = {str(symmetry).lower()}\n'
             'goal = [' + ", ".join(f'"{g}"' for g in dict.fromkeys(goal)) + ', "hand empty"]\n',
             '[[table]]\nname = "table"\nsize = [0.6, 0.8, 0.05]\n'
             'position = [0.5, 0.0, -0.025]\n']
    for i in range(n):
        lines.append(f'[[object]]\nname = "c{i}"\nsize = [{size[i]}, {size[i]}, {size[i]}]\n'
                     f'position = [{pos[i][0]:.4f}, {pos[i][1]:.4f}, {z[i]!r}]\n'
                     f'rpy = [0, 0, {rng.uniform(-0.6, 0.6):.3f}]\n')
    return "\n".join(lines)


@settings(max_examples=sized(40), deadline=None,
          suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(seed=st.integers(0, 10**6), kin=st.sampled_from(["paper", "base-or-top"]))
def test_reduced_and_full_tasks_agree(tmp_path, seed, kin):
    """Random small tables with the defaults: the reduced task is solved exactly when the
    full one is; its plan is a plan of the full task (VAL and utamp's validator) and
    reaches the goal in the simulator, by the boxes' poses."""
    reduced = load_scene(_scene(random.Random(seed), kin, True))
    full = load_scene(_scene(random.Random(seed), kin, False))
    r, f = solve_scene(reduced, time_limit=60), solve_scene(full, time_limit=60)
    assert r.task.symmetry == ("mirror grasps", "upright placements", "top grasps")
    assert not f.task.symmetry
    assert r.status != "timeout"
    if f.status != "timeout":
        assert r.status == f.status, (r.stats.get("reason"), f.stats.get("reason"))
    if r.solved:
        assert r.stats["ground_actions"] < f.stats.get("ground_actions", 1e9)
        assert_plan_valid(tmp_path, f.task.domain, f.task.problem, r.plan)
        report = execute(reduced, r, time_limit=30)
        assert report.ok and report.goal_reached, report.failure


def test_a_box_on_its_side_is_planned_unreduced():
    text = re.sub(r"rpy = \[0, 0, [-0-9.]+\]", "rpy = [1.5707963, 0, 0]",
                  _scene(random.Random(3), "paper", True), count=1)
    task = utamp_task(load_scene(text))
    assert task.symmetry == ("mirror grasps",) and task.problem.count("(allowed-placement ") == 37


def test_explicit_lists_are_planned_as_written():
    text = _scene(random.Random(3), "paper", True).replace(
        '[task]\n', '[task]\ngrasps = [["on", "left", "right"], ["on", "right", "left"]]\n')
    task = utamp_task(load_scene(text))
    assert not task.symmetry and "(isgrasp on right left)" in task.problem


def test_the_cli_says_the_task_was_reduced_and_how_to_plan_it_whole(tmp_path, capsys):
    from utamp.cli import main
    for symmetry in (True, False):
        scene = tmp_path / f"s{symmetry}.toml"
        scene.write_text(_scene(random.Random(5), "paper", symmetry))
        assert main(["solve", str(scene)]) == 0
        err = capsys.readouterr().err
        assert ("up to the boxes' symmetry: mirror grasps, upright placements, top grasps"
                in err) == symmetry, err
