"""Scenes: the shipped ones plan end to end; bad scene files are named input errors."""

from __future__ import annotations

import json

import pytest

from utamp.cli import main
from utamp.execution.problem import paper_notation, utamp_task
from utamp.scene import load_scene, scene_path, shipped_scenes
from utamp.search import solve

from .conftest import assert_plan_valid

EXPECTED = {"stack": ["Pk(b1,table1)", "Pl(b1,b2)"],
            "shelf": ["Pk-s(b2,sfm)", "Pl-s(b2,sfr)", "Pk-s(b1,sbm)", "Pl-s(b1,sbl)",
                      "Pk-s(b2,sfr)", "Pl-s(b2,sfm)"]}


@pytest.mark.parametrize("name", shipped_scenes())
def test_shipped_scenes_plan_and_validate(tmp_path, name):
    task = utamp_task(load_scene(scene_path(name)))
    res = solve(task.domain, task.problem)
    assert res.solved
    assert_plan_valid(tmp_path, task.domain, task.problem, res.plan)
    if name in EXPECTED:
        assert [paper_notation(s) for s in res.plan] == EXPECTED[name]


def test_solve_and_export_cli(tmp_path, capsys):
    out = tmp_path / "sol.json"
    assert main(["solve", "shelf", "--quiet", "--json", str(out)]) == 0
    obj = json.loads(out.read_text())
    assert obj["status"] == "solved" and obj["paper_notation"] == EXPECTED["shelf"]
    plan = capsys.readouterr().out.strip().splitlines()[:-1]
    assert main(["export-pddl", "shelf", "-o", str(tmp_path / "pddl")]) == 0
    assert_plan_valid(tmp_path, tmp_path / "pddl" / "domain.pddl",
                      tmp_path / "pddl" / "problem.pddl", plan)


STACK = scene_path("stack").read_text()


B2 = "position = [0.0, 0.2, 0.025]"
BAD_SCENES = [
    (('goal = ["b1 on b2", "hand empty"]', 'goal = ["b9 on b2"]'),
     "task.goal[0]: unknown object 'b9'"),
    ((B2, "position = [0.0, -0.18, 0.025]"), "overlaps object b1"),
    ((B2, "position = [0.0, 0.9, 0.025]"), "object b2: is off the table"),
    (("size = [0.05, 0.05, 0.05]\n" + B2, "size = [0.05, -0.05, 0.05]\n" + B2),
     "object[1].size: sizes must be positive"),
    (('grasps = [["front", "left", "right"]]', 'grasps = [["front", "top", "right"]]'),
     "task.grasps[0]: ['front', 'top', 'right'] is not a legal grasp"),
    (('name = "b2"', 'name = "b1"'), "duplicate name 'b1'"),
    (('mode = "support"', 'mode = "juggle"'), "task.mode: expected one of"),
    (('mode = "support"', 'mode = "support"\ncolour = "red"'), "task.colour: unknown key"),
    (("robot_base = [0.8, 0.0, 0.0]", "robot_base = [0.8, 0.0]"),
     "scene.robot_base: expected a list of 3"),
    (("[scene]", "[scene"), "TOML syntax"),
    # the line to fix is the one the array was opened on, not where tomllib noticed
    (("robot_base = [0.8, 0.0, 0.0]", "robot_base = [0.8, 0.0, 0.0"),
     "TOML syntax: array opened at line 6 is not closed"),
    ((B2, "position = [0.0, 0.2, 0.3]"), "object b2: floats"),
    # on the floor's height but over a table sunk 2 cm: the floor is not under it
    (("position = [0.0, 0.0, -0.025]", "position = [0.0, 0.0, -0.045]"), "object b1: floats"),
    # resting on an edge (lowest corner on the table): valid geometry, but not perceivable
    ((B2, "position = [0.0, 0.2, 0.032763]\nrpy = [0.4, 0, 0]"), "b2 is tilted"),
]


@pytest.mark.parametrize("edit,message", BAD_SCENES)
def test_bad_scene_files(tmp_path, capsys, edit, message):
    bad = STACK.replace(*edit)
    assert bad != STACK
    f = tmp_path / "bad.toml"
    f.write_text(bad)
    code = main(["solve", str(f), "--quiet"])
    cap = capsys.readouterr()
    assert code == 31, cap.err
    assert message in cap.err and "bad.toml" in cap.err
    assert cap.out == "" and "Traceback" not in cap.err


def test_paper_layouts_match_the_shipped_files(tmp_path):
    from utamp.scene.layouts import LAYOUTS, write_all
    write_all(tmp_path)
    for name in LAYOUTS:
        assert (tmp_path / f"{name}.toml").read_text() == scene_path(name).read_text(), name


def test_green_blocks_task(tmp_path):
    """Task 1: the greens end behind the cyans, blue and cyan blocks where they started."""
    scene = load_scene(scene_path("green-blocks"))
    assert len([i for i in scene.items if i.kind == "object"]) == 11
    task = utamp_task(scene)
    res = solve(task.domain, task.problem)
    assert res.solved
    assert_plan_valid(tmp_path, task.domain, task.problem, res.plan)
    steps = [paper_notation(s) for s in res.plan]
    assert all(s.startswith(("Pk-s(", "Pl-s(")) for s in steps)
    assert {"Pl-s(bgreen1,sgreeng1)", "Pl-s(bgreen2,sgreeng2)", "Pl-s(bgreen3,sgreeng3)"} <= \
        set(steps)


def test_demo_cli(tmp_path, capsys):
    out = tmp_path / "demo.json"
    assert main(["demo", "--quiet", "--json", str(out)]) == 0
    obj = json.loads(out.read_text())
    assert obj["scene"] == "green-blocks" and obj["status"] == "solved"
    task = utamp_task(load_scene(scene_path("green-blocks")))   # the demo's own task
    assert_plan_valid(tmp_path, task.domain, task.problem, obj["plan"])
    assert len(obj["tamp_actions"]) == 2 * len(obj["plan"])
    assert capsys.readouterr().out.strip().splitlines()[-1].startswith("; cost = ")


def test_dinner_for_two_task(tmp_path):
    """Task 2: cabbages cleaned before cooking, cooked, plated; glasses washed and set."""
    task = utamp_task(load_scene(scene_path("dinner-for-two")))
    res = solve(task.domain, task.problem)
    assert res.solved
    assert_plan_valid(tmp_path, task.domain, task.problem, res.plan)
    steps = [paper_notation(s) for s in res.plan]
    for k in (1, 2):
        i_clean = steps.index(f"clean(bcabbage{k},dishw)")
        i_cook = steps.index(f"cook(bcabbage{k},microw)")
        assert i_clean < i_cook < steps.index(f"Pl(bcabbage{k},plate{k})")
    assert {"Pl(bglass1,table-glass1)", "Pl(bglass2,table-glass2)"} <= set(steps)


def test_at_start_without_support(tmp_path, capsys):
    """'at start' for an object on no support and in no space: exit 31, named."""
    text = ('[scene]\nname = "x"\nrobot_base = [1, 0, 0]\n[task]\nmode = "support"\n'
            'goal = ["b at start"]\n[[object]]\nname = "b"\nsize = [0.05, 0.05, 0.05]\n'
            'position = [0, 0, 0.025]\n')
    f = tmp_path / "nosupport.toml"
    f.write_text(text)
    code = main(["solve", str(f), "--quiet"])
    err = capsys.readouterr().err
    assert code == 31 and "nosupport.toml" in err and "b at start" in err


@pytest.mark.parametrize("typed, says", [("green-block", "did you mean green-blocks?"),
                                         ("hanio:4", "did you mean hanoi:4?"),
                                         ("zzz", "utamp scenes lists them")])
def test_a_wrong_scene_name_suggests_the_nearest(capsys, typed, says):
    assert main(["solve", typed, "--quiet"]) == 31
    err = capsys.readouterr().err.strip()
    assert err.startswith(f"utamp: error: {typed}: no such scene file") and says in err
