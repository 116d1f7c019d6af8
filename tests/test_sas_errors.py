"""``--sas`` input: every index is range-checked before anything reaches compiled code.

Mutations of a real output.sas (one number line made negative, huge, or one past its
range): the reader either returns a task the search runs without fault, or raises a
PlanningError naming the file and the line; never anything else."""

from __future__ import annotations

import re

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from utamp.errors import PlanningError
from utamp.examples.classic import domain_text, gripper
from utamp.search.fdr import translate
from utamp.search.ground import ground_actions
from utamp.search.pddl import parse_domain, parse_problem
from utamp.search.sas import read_sas
from utamp.search.solve import solve_task

from .conftest import sized
from .fuzzkit import read_sas_plainly, replay_sas

_NUMBERS = re.compile(r"^-?\d+( -?\d+)*$")


@pytest.fixture(scope="module")
def sas_lines() -> list[str]:
    dom = parse_domain(domain_text("gripper"))
    task = translate(dom, ground_actions(dom, parse_problem(gripper(2), dom)))
    return task.sas_text().splitlines()


def _mutations(lines):
    idx = [i for i, x in enumerate(lines) if _NUMBERS.match(x.strip())]
    return st.tuples(st.sampled_from(idx), st.integers(min_value=0, max_value=3),
                     st.sampled_from([-7, -2, -1, 1, 2, 3, 50, 2**31, 10**12]))


@settings(max_examples=sized(200), deadline=None,
          suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(data=st.data())
def test_a_mutated_sas_file_is_read_or_refused_by_line(tmp_path, sas_lines, data):
    i, k, new = data.draw(_mutations(sas_lines))
    words = sas_lines[i].split()
    words[k % len(words)] = str(new)
    lines = [*sas_lines[:i], " ".join(words), *sas_lines[i + 1:]]
    path = tmp_path / "m.sas"
    path.write_text("\n".join(lines) + "\n")
    try:
        task = read_sas(path)
    except PlanningError as exc:
        assert exc.path == str(path) and 1 <= exc.line <= len(lines)
        return
    res = solve_task(task, time_limit=5)
    assert res.status in ("solved", "unsolvable", "timeout")
    if res.solved:       # the plan holds in the mutated file, read apart from utamp's reader
        assert replay_sas(read_sas_plainly(path.read_text()), res.plan) is None


def test_an_out_of_range_goal_value_names_its_line(tmp_path, sas_lines):
    i = sas_lines.index("begin_goal") + 2          # the first goal pair
    var, _ = sas_lines[i].split()
    lines = [*sas_lines[:i], f"{var} 99", *sas_lines[i + 1:]]
    path = tmp_path / "g.sas"
    path.write_text("\n".join(lines) + "\n")
    with pytest.raises(PlanningError, match="value 99 of variable") as exc:
        read_sas(path)
    assert exc.value.line == i + 1


@pytest.mark.parametrize("line", ["-1 0", "2147483648 0", "0 -1"])
def test_a_goal_outside_the_variables_names_its_line(tmp_path, sas_lines, line):
    """Found by the mutation test before the checks: a goal variable of 2^31 or -1 wrapped
    or overflowed on its way into the search."""
    i = sas_lines.index("begin_goal") + 2
    path = tmp_path / "v.sas"
    path.write_text("\n".join([*sas_lines[:i], line, *sas_lines[i + 1:]]) + "\n")
    with pytest.raises(PlanningError, match="out of range") as exc:
        read_sas(path)
    assert exc.value.line == i + 1


@pytest.mark.parametrize("name, line", [("sas-effect-twice.sas.gz", 459),
                                        ("sas-effect-twice-2.sas.gz", 1348)])
def test_an_operator_setting_a_variable_twice_is_refused(capsys, name, line):
    """Found by bench/fuzz.py: swapped effect lines gave an operator two effects on one
    variable; the old reader kept one, the plan it found was not the file's (an independent
    replay applying the effects in order refused it)."""
    from pathlib import Path

    from utamp.cli import main
    path = Path(__file__).parent / "data" / "regressions" / name
    assert main(["plan", "--sas", str(path), "--quiet"]) == 31
    err = capsys.readouterr().err
    assert f"{name}:{line}:1:" in err and "sets variable" in err and err.count("\n") == 1
