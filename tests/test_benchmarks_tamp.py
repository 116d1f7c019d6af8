"""The TAMP benchmark problems (utamp.scene.benchmarks): generated scenes that load, plan,
pass VAL and the lifted validator, and execute in the simulator."""

from __future__ import annotations

from importlib import resources

import pytest

from utamp.cli import main
from utamp.execution import solve_scene
from utamp.geometry import perceive
from utamp.run import execute
from utamp.scene import SceneError, load_scene, open_scene
from utamp.scene.benchmarks import BENCHMARKS, benchmark_scene

from .conftest import assert_plan_valid

SMALL = ["hanoi:3", "blocks-world:4", "sort-clutter:2", "non-monotonic:1", "kitchen:1"]


@pytest.mark.parametrize("name", list(BENCHMARKS))
def test_the_shipped_file_is_the_generator_at_the_reference_size(name):
    shipped = resources.files("utamp.scene").joinpath("scenes", f"{name}.toml").read_text()
    assert shipped == benchmark_scene(name) == BENCHMARKS[name].make(BENCHMARKS[name].default)


@pytest.mark.parametrize("spec", SMALL + ["hanoi", "kitchen"])
def test_a_benchmark_plans_valid_and_executes(tmp_path, spec):
    scene = open_scene(spec)
    sol = solve_scene(scene)
    assert sol.solved, sol.status
    assert_plan_valid(tmp_path, sol.task.domain, sol.task.problem, sol.plan)
    report = execute(scene, sol)
    assert report.ok, str(report.failure)


def test_a_disc_rests_only_on_a_larger_one():
    facts = set(perceive(open_scene("hanoi:3")).pddl())
    assert "(can-support d2 d1)" in facts and "(can-support d3 d1)" in facts
    assert "(can-support d1 d2)" not in facts and "(can-support d2 d3)" not in facts
    assert {f"(can-support pad{k} d3)" for k in (1, 2, 3)} <= facts


def test_hanoi_is_not_solved_by_a_plan_that_breaks_the_size_rule(tmp_path):
    """Without the size facts, moving d1 then d2 onto it would be a shorter way to clear
    pad1; the planner's plan never puts a disc on a smaller one."""
    sol = solve_scene(open_scene("hanoi:4"))
    assert sol.solved
    assert_plan_valid(tmp_path, sol.task.domain, sol.task.problem, sol.plan)
    width = {i.name: float(i.size[0]) for i in sol.scene.items}
    on_discs = [s for s in sol.steps if s.name == "place" and s.args[1].startswith("d")]
    assert on_discs        # 4 discs cannot move without one going onto another
    for step in on_discs:
        assert width[step.args[1]] > width[step.args[0]], step


@pytest.mark.parametrize("spec, says", [("hanoi:0", "takes 1 to 12 discs"),
                                        ("hanoi:x", "whole number"),
                                        ("kitchen:99", "takes 1 to 30")])
def test_a_size_out_of_range_is_a_scene_error(spec, says):
    with pytest.raises(SceneError, match=says):
        open_scene(spec)


def test_the_cli_takes_name_and_size(capsys):
    assert main(["solve", "non-monotonic:1", "--quiet"]) == 0
    assert "(pick-space g1 " in capsys.readouterr().out
    assert main(["solve", "hanoi:0", "--quiet"]) == 31
    assert "hanoi:0: hanoi takes 1 to 12 discs" in capsys.readouterr().err


def test_tabletop_margin_is_checked(tmp_path):
    text = benchmark_scene("blocks-world:4")
    assert "tabletop_margin = 0.03" in text
    bad = tmp_path / "b.toml"
    bad.write_text(text.replace("tabletop_margin = 0.03", 'tabletop_margin = "wide"'))
    with pytest.raises(SceneError, match="scene.tabletop_margin"):
        load_scene(bad)
