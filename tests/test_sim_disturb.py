"""Disturbances: pushes between actions, perception again, replanning to the same goal."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

import utamp.run.loop as loop
from utamp.execution import solve_scene
from utamp.run import execute
from utamp.scene import load_scene, scene_path
from utamp.sim.disturb import SHIFT, YAW


@pytest.fixture(scope="module")
def dinner():
    scene = load_scene(scene_path("dinner-for-two"))
    return scene, solve_scene(scene)


def test_pushes_are_seeded_and_bounded(dinner):
    scene, sol = dinner
    a = execute(scene, sol, disturb=3, seed=7)
    b = execute(scene, sol, disturb=3, seed=7)
    c = execute(scene, sol, disturb=3, seed=8)

    def pushes(r):
        return [(d.plan, d.after_action, d.obj, d.shift, d.yaw) for d in r.disturbances]
    assert pushes(a) == pushes(b) and pushes(a) != pushes(c)
    assert len(a.disturbances) == 3
    for d in a.disturbances + c.disturbances:
        assert np.hypot(*d.shift) <= SHIFT + 1e-12 and abs(d.yaw) <= YAW
        assert d.replan is not None and d.replan.status == "solved"


def test_a_disturbed_run_replans_and_reaches_the_goal(dinner):
    scene, sol = dinner
    r = execute(scene, sol, disturb=3, seed=0)
    assert r.ok and r.goal_reached, str(r.failure)
    assert len(r.solutions) == 1 + len(r.replans) == 4
    # every replan starts where the previous plan left the hand, with the first goal
    for prev, new, d in zip(r.solutions[:-1], r.solutions[1:], r.disturbances, strict=True):
        assert new.task.goal_atoms == sol.task.goal_atoms
        assert new.actions[0].hand_start.isclose(prev.actions[d.after_action].hand_end)
        assert len(new.plan) == d.replan.length
    # the pushed object is where the push put it in the scene the next plan was made in
    d = r.disturbances[0]
    before = next(i for i in r.solutions[0].scene.items if i.name == d.obj).pose
    now = next(i for i in r.solutions[1].scene.items if i.name == d.obj).pose
    assert not now.isclose(before, atol=1e-9)


def test_what_was_cleaned_is_carried_into_the_replan(dinner):
    scene, sol = dinner
    r = execute(scene, sol, disturb=1, seed=3)
    assert r.ok
    d = r.disturbances[0]
    facts: set[str] = set()
    for step in sol.plan[: sol.actions[d.after_action].step + 1]:   # the domain's effects
        verb, obj = step.strip("()").split()[:2]
        if verb == "clean":
            facts.add(f"(cleaned {obj})")
        elif verb == "cook":
            facts.discard(f"(cleaned {obj})")
            facts.add(f"(cooked {obj})")
    init = r.solutions[1].task.problem.split("(:goal")[0]
    assert facts and all(f in init for f in facts)
    assert not any(f"(cleaned {o})" in init for o in ("bcabbage1", "bcabbage2")
                   if f"(cooked {o})" in facts)


def test_no_plan_after_a_push_is_reported_and_the_state_kept(monkeypatch):
    """Replanning to a goal nothing can reach (the planner proves it): the report says so
    and the scene is left as the push made it."""
    real = loop.solve_scene

    def impossible(now, **kw):
        kw["goal_atoms"] = (*kw["goal_atoms"], "(oc in hand hand)")
        return real(now, **kw)

    monkeypatch.setattr(loop, "solve_scene", impossible)
    scene = load_scene(scene_path("mixed"))
    sol = solve_scene(scene)
    r = execute(scene, sol, disturb=1, seed=0)
    assert not r.ok and not r.goal_reached
    assert r.failure.check == "replan" and "unsolvable" in r.failure.detail
    d = r.disturbances[0]
    assert d.replan.status == "unsolvable"
    pushed = next(i for i in r.final_scene.items if i.name == d.obj).pose
    start = next(i for i in scene.items if i.name == d.obj).pose
    assert not pushed.isclose(start, atol=1e-9)


def test_simulate_cli_disturb_gif_glb(tmp_path, capsys):
    import trimesh
    from PIL import Image

    from utamp.cli import main
    gif, glb, png = tmp_path / "m.gif", tmp_path / "m.glb", tmp_path / "m.png"
    js = tmp_path / "m.json"
    assert main(["simulate", "mixed", "--disturb", "1", "--seed", "0", "--gif", str(gif),
                 "--glb", str(glb), "--png", str(png), "--json", str(js), "--quiet"]) == 0
    import json
    rep = json.loads(js.read_text())
    assert rep["ok"] and rep["goal_reached"] and len(rep["disturbances"]) == 1
    assert len(rep["plans"]) == 2 and rep["disturbances"][0]["replan"]["status"] == "solved"
    out = capsys.readouterr().out
    assert "disturbance 1:" in out and "goal reached: yes" in out
    im = Image.open(gif)
    assert im.n_frames > 50
    mesh = trimesh.load(glb)
    names = set(mesh.geometry)
    assert {"b1", "b2", "plate", "table", "hand/palm"} <= names
    assert png.read_bytes()[:4] == b"\x89PNG"


def test_simulate_cli_rejects_bad_options(tmp_path, capsys):
    from utamp.cli import main
    assert main(["simulate", "mixed", "--disturb", "-1"]) == 2
    assert main(["simulate", "mixed", "--png", str(tmp_path / "no" / "x.png")]) == 2
    assert "no such directory" in capsys.readouterr().err


def test_the_push_keeps_objects_supported_and_clear(dinner):
    scene, sol = dinner
    from utamp.sim.checks import solids_of
    from utamp.sim.world import World
    for seed in range(5):
        r = execute(scene, sol, disturb=2, seed=seed)
        for new, d in zip(r.solutions[1:], r.disturbances, strict=False):
            w = World(solids_of(new.scene), [i.box() for i in new.scene.of_kind("space")])
            pose = w.poses[d.obj]
            assert w.supports_under(d.obj), (seed, d)
            assert w.overlaps(pose, w.size[w.index[d.obj]], {d.obj}) == []


def test_same_scene_changed_after_planning_is_checked_against_the_new_one(dinner):
    scene, sol = dinner
    moved = [dataclasses.replace(i, pose=dataclasses.replace(
        i.pose, position=i.pose.position + [0.0, 0.0, 0.03])) if i.name == "bglass3" else i
        for i in scene.items]
    r = execute(dataclasses.replace(scene, items=tuple(moved)), sol)
    assert (r.failure.check, r.failure.objects) == ("fall", ("bglass3",))


def test_nothing_to_push_is_reported_not_invented():
    """A block on a table exactly its size: every push would leave the table, so none is
    made and the world is unchanged."""
    from utamp.geometry import Box, Pose
    from utamp.sim.disturb import Disturbance, displace
    from utamp.sim.world import World
    table = Box("table", np.array([0.05, 0.05, 0.05]),
                Pose(np.array([0.0, 0.0, -0.025]), np.eye(3)), "support")
    block = Box("b0", np.array([0.05, 0.05, 0.05]),
                Pose(np.array([0.0, 0.0, 0.025]), np.eye(3)), "object")
    w = World([(table, "table"), (block, "object")])
    assert displace(w, [], np.random.default_rng(0)) is None
    assert w.poses["b0"].isclose(block.pose, atol=0.0)
    assert str(Disturbance(1, 0, 3, "", (0.0, 0.0), 0.0)) == (
        "disturbance 1: no object could be pushed after action 3 of plan 0")
