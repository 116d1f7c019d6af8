"""Goals that cannot hold are said before any search, in the scene's words, exit 11
(utamp.execution.explain); goals that can hold are never refused so."""

from __future__ import annotations

import pytest

from utamp.cli import main
from utamp.execution import solve_scene
from utamp.scene import load_scene, scene_path, shipped_scenes

from .conftest import sized
from .scene_gen import random_stack_scene, table_scene

STACK_GOAL = 'goal = ["b1 on b2", "hand empty"]'


def _three_blocks(goal: str, size1: float = 0.05) -> str:
    text = scene_path("stack").read_text().replace(STACK_GOAL, f"goal = {goal}")
    text = text.replace('name = "b1"\nsize = [0.05, 0.05, 0.05]\nposition = [0.0, -0.2, 0.025]',
                        f'name = "b1"\nsize = [{size1}, {size1}, {size1}]\n'
                        f'position = [0.0, -0.2, {size1 / 2}]')
    return text + '\n[[object]]\nname = "b3"\nsize = [0.05, 0.05, 0.05]\n' \
                  'position = [0.0, 0.0, 0.025]\n'


CASES = [
    (_three_blocks('["b1 on b2", "b2 on b1"]'),
     "the goal stacks b1 on b2 on b1: a cycle"),
    (_three_blocks('["b1 on b2", "b2 on b3", "b3 on b1", "hand empty"]'),
     "the goal stacks b1 on b2 on b3 on b1: a cycle"),
    (_three_blocks('["b1 on b2", "b1 on b3"]'),
     "the goal puts b1 in two places: 'b1 on b2' and 'b1 on b3'"),
    (_three_blocks('["b1 on b2", "b1 at start"]'),
     "the goal puts b1 in two places: 'b1 on b2' and 'b1 at start' (it starts on the table)"),
    (_three_blocks('["b1 on b2", "b3 on b2"]'),
     "the goal puts b1 and b3 on b2, which has room for one"),
    (_three_blocks('["b1 on b2"]', size1=0.07),
     "'b1 on b2': b2's top (5.0 x 5.0 cm) is smaller than b1's footprint (7.0 x 7.0 cm)"),
    # the sizes compared (along the lower box's axes, as Place turns the upper one), not the
    # extents of the boxes as turned on the table
    (_three_blocks('["b1 on b2"]').replace(
        'name = "b1"\nsize = [0.05, 0.05, 0.05]', 'name = "b1"\nsize = [0.06, 0.047, 0.05]')
     .replace('name = "b2"\nsize = [0.05, 0.05, 0.05]\nposition = [0.0, 0.2, 0.025]',
              'name = "b2"\nsize = [0.05, 0.05, 0.05]\nposition = [0.0, 0.2, 0.025]\n'
              'rpy = [0, 0, 0.5]'),
     "'b1 on b2': b2's top (5.0 x 5.0 cm) is smaller than b1's footprint (6.0 x 4.7 cm)"),
    (scene_path("shelf").read_text().replace('goal = ["b1 in sbl", "b2 at start", "hand empty"]',
                                             'goal = ["b1 in sbl", "b2 in sbl"]'),
     "the goal puts b1 and b2 in sbl, which holds one"),
    (scene_path("mixed").read_text().replace('"b2 in s2"', '"b2 in room-a"'),
     "'b2 in room-a': room-a is hand room"),
]


@pytest.mark.parametrize("text, says", CASES)
def test_a_goal_that_cannot_hold_is_said_before_any_search(text, says):
    sol = solve_scene(load_scene(text))
    assert sol.status == "unsolvable"
    assert "expanded" not in sol.stats and "ground_s" not in sol.stats   # no search ran
    assert sol.stats["reason"].startswith(says), sol.stats["reason"]


def test_the_cli_says_it_on_one_line(tmp_path, capsys):
    path = tmp_path / "cycle.toml"
    path.write_text(CASES[0][0])
    assert main(["solve", str(path), "--quiet"]) == 11
    err = capsys.readouterr().err.strip()
    assert err == "utamp: unsolvable: " + solve_scene(load_scene(CASES[0][0])).stats["reason"]
    assert main(["simulate", str(path), "--quiet"]) == 11
    assert "a cycle" in capsys.readouterr().err


@pytest.mark.parametrize("name", shipped_scenes())
def test_no_shipped_goal_is_refused(name):
    from utamp.execution.explain import goal_conflict
    from utamp.geometry import perceive
    scene = load_scene(scene_path(name))
    assert goal_conflict(scene, perceive(scene)) == ""


@pytest.mark.parametrize("seed", range(10))
def test_no_random_tower_is_refused(seed):
    """Towers with each cube on a larger one (tests/scene_gen.py) can hold."""
    from utamp.execution.explain import goal_conflict
    from utamp.geometry import perceive
    scene = load_scene(random_stack_scene(seed, robot='model = "none"'))
    assert goal_conflict(scene, perceive(scene)) == ""


LONE = scene_path("shelf").read_text().replace(
    'goal = ["b1 in sbl", "b2 at start", "hand empty"]', 'goal = ["b2 in lone", "hand empty"]'
) + '\n[[space]]\nname = "lone"\nsize = [0.1, 0.1, 0.1]\nposition = [0.6, 0.6, 0.05]\n'
BACK = scene_path("stack").read_text().replace(
    'grasps = [["front", "left", "right"]]', 'grasps = [["back", "left", "right"]]').replace(
    'mode = "support"', 'mode = "support"\nkin = "paper"')


@pytest.mark.parametrize("text, says", [
    (LONE, "'b2 in lone': b2 can be picked up but never put in lone: lone has no space "
           "beside it on the front, left and right sides"),
    (BACK, "'b1 on b2': b1 can never be picked up where it stands on the table: the "
           "paper's kinematic test (kin = \"paper\") allows no grasp"),
])
def test_a_relaxed_unreachable_goal_says_which_item_and_why(text, says):
    sol = solve_scene(load_scene(text))
    assert sol.status == "unsolvable" and sol.stats["expanded"] == 0
    why = sol.stats["reason"]
    assert why.startswith(says), why
    assert "(oc " not in why and "?o" not in why and "\n" not in why


# ------------------------------------------------------------------ "A on <table>"

ON_TABLE = scene_path("stack").read_text().replace(
    STACK_GOAL, 'goal = ["b1 on table", "hand empty"]').replace(
    "position = [0.0, -0.2, 0.025]", "position = [0.0, 0.2, 0.075]").replace(
    "[scene]\n", "[scene]\nfree_tabletop_parts = true\n", 1)      # b1 starts on b2


def test_a_table_is_a_goal_target(tmp_path):
    from utamp.run import execute

    from .conftest import assert_plan_valid
    scene = load_scene(ON_TABLE)
    sol = solve_scene(scene)
    assert sol.solved, sol.stats.get("reason")
    assert sol.task.goal_atoms == ("(on-table b1 table)", "(oc in hand air)")
    assert_plan_valid(tmp_path, sol.task.domain, sol.task.problem, sol.plan)
    assert [s.split("(")[0] for s in sol.paper_plan()] == ["Pk", "Pl", "Stay"]
    assert sol.paper_plan()[1].startswith("Pl(b1,table")          # onto a tabletop part
    report = execute(scene, sol, disturb=1, seed=3)                 # replans keep the goal
    assert report.ok and report.goal_reached, str(report.failure)
    final = {i.name: i for i in report.final_scene.items}
    assert abs(final["b1"].pose.position[2] - 0.025) < 1e-6        # down on the table


def test_on_the_table_already_is_one_step_and_no_motion():
    text = scene_path("stack").read_text().replace(STACK_GOAL, 'goal = ["b1 on table"]')
    sol = solve_scene(load_scene(text))
    assert sol.solved and sol.paper_plan() == ["Stay(b1,table)"] and sol.actions == []


def test_a_table_goal_needs_pick_and_place():
    from utamp.scene import SceneError
    text = scene_path("shelf").read_text().replace(
        'goal = ["b1 in sbl", "b2 at start", "hand empty"]', 'goal = ["b1 on floor"]')
    text += '\n[[table]]\nname = "floor"\nsize = [2.0, 2.0, 0.05]\nposition = [0, 0, -0.025]\n'
    with pytest.raises(SceneError, match="putting on a table needs Pick and Place"):
        load_scene(text)


def test_no_free_part_on_the_table_is_said():
    text = ON_TABLE.replace("free_tabletop_parts = true\n", "")
    sol = solve_scene(load_scene(text))
    assert sol.status == "unsolvable"
    assert "free_tabletop_parts = true gives it free room" in sol.stats["reason"]


def test_a_search_that_ends_without_a_plan_says_which_limit_and_how_far():
    sol = solve_scene(load_scene(ON_TABLE.replace("free_tabletop_parts = true\n", "")))
    assert sol.status == "unsolvable" and sol.stats["expanded"] > 0
    assert sol.stats["reason"].startswith("every state reachable from the start was searched")
    from utamp.scene.benchmarks import benchmark_scene
    text = benchmark_scene("sort-clutter:16").replace("[task]\n", "[task]\nlookahead = false\n")
    sol = solve_scene(load_scene(text), time_limit=5.0)    # grounds in ~1 s, plans in ~45 s
    assert sol.status == "timeout" and "expanded" in sol.stats   # without the lookahead
    assert sol.stats["reason"].startswith("the time limit (5 s) ended the search after ")
    assert "still lacked about" in sol.stats["reason"]


# ------------------------------------------------------------------ goals mean what they say

UPSIDE_DOWN = """
[scene]
name = "flipped"
robot_base = [0.8, 0.0, 0.0]
free_tabletop_parts = true
[robot]
model = "none"
[task]
mode = "support"
grasps = [["front", "left", "right"]]
placements = [["under", "on"], ["on", "on"], ["on", "under"]]
goal = ["a on b", "hand empty"]
[[table]]
name = "table"
size = [0.6, 0.8, 0.05]
position = [0.0, 0.0, -0.025]
[[object]]
name = "a"
size = [0.05, 0.05, 0.05]
position = [0.0, 0.0, 0.025]
rpy = [3.141592653589793, 0.0, 0.0]
[[object]]
name = "b"
size = [0.05, 0.05, 0.05]
position = [0.0, 0.0, 0.075]
rpy = [3.141592653589793, 0.0, 0.0]
"""


def test_a_goal_on_labels_alone_is_not_met_by_the_opposite_stack(tmp_path):
    """a and b both upside down, b on a: a's labelled under side touches b and b's on side
    touches a, as 'a on b' names them, but b is on a. The goal is not met until a rests
    on b's top; the plan moves them, and the simulator reads the end from the poses."""
    from utamp.run import execute

    from .conftest import assert_plan_valid
    scene = load_scene(UPSIDE_DOWN)
    sol = solve_scene(scene)
    assert sol.solved and len(sol.plan) >= 4, sol.plan         # not the empty plan
    assert_plan_valid(tmp_path, sol.task.domain, sol.task.problem, sol.plan)
    report = execute(scene, sol)
    assert report.ok, str(report.failure)
    final = {i.name: i.pose.position for i in report.final_scene.items}
    assert final["a"][2] > final["b"][2] + 0.04                 # a above b at the end


def test_goal_items_that_cannot_hold_together_are_named():
    """Relaxed-reachable, but the search runs out of states: each space's hand room is the
    other's place, so b1 in sbl and b2 in sbm exclude each other; b2's own return to
    where it stands is not part of the conflict."""
    text = scene_path("shelf").read_text().replace(
        'goal = ["b1 in sbl", "b2 at start", "hand empty"]',
        'goal = ["b1 in sbl", "b2 in sbm", "hand empty"]')
    sol = solve_scene(load_scene(text))
    assert sol.status == "unsolvable" and sol.stats["expanded"] > 0
    assert sol.stats["reason"].endswith(": 'b1 in sbl' and 'b2 in sbm' cannot hold together "
                                        "(any one of them left out, the rest can)")
    for keep in ('["b1 in sbl", "hand empty"]', '["b2 in sbm", "hand empty"]'):
        alone = text.replace('["b1 in sbl", "b2 in sbm", "hand empty"]', keep)
        assert solve_scene(load_scene(alone)).solved, keep


@pytest.mark.parametrize("seed", range(sized(24)))
def test_a_goal_refused_up_front_has_no_plan_indeed(seed):
    """Random goals over 3-4 blocks of random sizes (random pairs 'X on Y', cycles and
    repeats allowed): whenever goal_conflict refuses one, the planner, asked directly,
    finds no plan either (and where it proves there is none, Fast Downward does too)."""
    import random

    from utamp.execution.explain import goal_conflict
    from utamp.execution.problem import utamp_task
    from utamp.geometry import perceive
    from utamp.search import solve

    from .conftest import assert_fd_finds_no_plan
    rng = random.Random(seed)
    n = rng.randint(3, 4)
    names = [f"c{i}" for i in range(n)]
    pairs = [rng.sample(names, 2) for _ in range(rng.randint(1, 3))]
    goal = ", ".join(f'"{a} on {b}"' for a, b in pairs)
    text = ("[scene]\nname = \"rnd\"\nrobot_base = [0.8, 0.0, 0.0]\nfree_tabletop_parts = "
            "true\n[robot]\nmodel = \"none\"\n[task]\nmode = \"support\"\ngrasps = "
            "[[\"front\", \"left\", \"right\"]]\nplacements = [[\"under\", \"on\"]]\n"
            f"goal = [{goal}]\n[[table]]\nname = \"table\"\nsize = [0.4, 1.0, 0.05]\n"
            "position = [0.0, 0.0, -0.025]\n")
    for i, name in enumerate(names):
        s = rng.choice([0.04, 0.05, 0.06])
        text += (f"[[object]]\nname = \"{name}\"\nsize = [{s}, {s}, {s}]\n"
                 f"position = [0.0, {-0.3 + 0.2 * i:.2f}, {s / 2}]\n")
    scene = load_scene(text)
    why = goal_conflict(scene, perceive(scene))
    task = utamp_task(scene)
    res = solve(task.domain, task.problem, time_limit=5)
    if why:      # never a plan; where the search proves it quickly, FD proves it too (a
        assert res.status in ("unsolvable", "timeout"), (why, res.plan)   # cycle may
        if res.status == "unsolvable":                  # run for minutes: the issue's
            assert_fd_finds_no_plan(task.domain, task.problem)              # point)


def test_a_stacked_start_with_no_table_room_is_said_with_the_remedy():
    """b0 stands on b2 at the start; the goal wants b2 on b1 and b0 back on b2. Without
    free tabletop parts the table's only places are the two where b1 and b2 stood, so b0
    can go only onto b1, and then b2 cannot: every state is searched. The reason names b0
    and free_tabletop_parts, and with free room the same task is solved."""
    text = table_scene("stacked", ["b2 on b1", "b0 on b2", "hand empty"], {
        "b0": ([0.04, 0.04, 0.04], [0.6, -0.15, 0.09]),
        "b1": ([0.06, 0.06, 0.07], [0.4, 0.18, 0.035]),
        "b2": ([0.05, 0.05, 0.07], [0.6, -0.15, 0.035])},
        scene="free_tabletop_parts = false\n", robot='model = "none"\n')
    sol = solve_scene(load_scene(text))
    assert sol.status == "unsolvable"
    why = sol.stats["reason"]
    assert "b0 stands on another box" in why and "free_tabletop_parts = true" in why, why
    free = solve_scene(load_scene(text.replace("free_tabletop_parts = false",
                                               "free_tabletop_parts = true")))
    assert free.solved
