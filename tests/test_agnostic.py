"""The constraint-agnostic baseline (utamp.baselines.agnostic): plans the simulator accepts,
found by planning without motion constraints, refining and learning what failed."""

from __future__ import annotations

import pytest

from utamp.baselines.agnostic import Learned, Settings, abstract_problem, solve_agnostic
from utamp.cli import main
from utamp.execution.problem import utamp_task
from utamp.run import execute, solve_scene
from utamp.scene import open_scene
from utamp.search import solve


@pytest.mark.parametrize("spec", ["stack", "hanoi:3", "non-monotonic:1", "kitchen:1",
                                  "green-blocks"])
def test_agnostic_plans_execute(spec):
    scene = open_scene(spec)
    sol = solve_scene(scene, method="agnostic")
    assert sol.solved, sol.stats.get("reason")
    assert sol.stats["method"] == "agnostic" and sol.stats["rounds"] >= 1
    report = execute(scene, sol)
    assert report.ok, str(report.failure)


def test_it_learns_what_is_in_the_way():
    """The green block stands behind a red one (grasps from the front only): the first
    abstract plan picks it at once, the simulator refuses every grasp, and the red block's
    cell is learned to be in the way of that pick."""
    scene = open_scene("non-monotonic:1")
    sol = solve_agnostic(scene)
    assert sol.solved and sol.stats["rounds"] > 1 and sol.stats["learned"] >= 1
    task = utamp_task(scene)
    first = solve(*abstract_problem(scene, task, Learned()), encoding="strips")
    assert first.steps[0].name == "pick-space" and first.steps[0].args[0] == "g1"
    learned = Learned(pick={("g1", "sgreen1"): {"sred1"}})
    d, p = abstract_problem(scene, task, learned)
    again = solve(d, p, encoding="strips")
    moved = [s.args[0] for s in again.steps]
    assert moved.index("r1") < moved.index("g1")     # now it moves the blocker first


def test_the_budget_binds_and_is_reported():
    sol = solve_agnostic(open_scene("green-blocks"), settings=Settings(rounds=2))
    assert not sol.solved and sol.status == "timeout"
    assert sol.stats["rounds"] == 2 and "round limit" in sol.stats["reason"]
    assert sol.stats["settings"]["rounds"] == 2


def test_the_cli_method_option(capsys):
    assert main(["solve", "non-monotonic:1", "--method", "agnostic", "--quiet"]) == 0
    assert "(pick-space g1 " in capsys.readouterr().out
    assert main(["simulate", "stack", "--method", "agnostic", "--disturb", "1"]) == 2
    assert "needs --method utamp" in capsys.readouterr().err


def test_agnostic_takes_no_continuation():
    with pytest.raises(ValueError, match="start only"):
        solve_scene(open_scene("stack"), method="agnostic", goal_atoms=("(oc in hand air)",))
    with pytest.raises(ValueError, match="unknown method"):
        solve_scene(open_scene("stack"), method="ffrob")


def test_the_cli_offers_exactly_the_registered_methods():
    from utamp.cli import METHOD_CHOICES
    from utamp.run import METHODS
    assert set(METHOD_CHOICES) == set(METHODS)
