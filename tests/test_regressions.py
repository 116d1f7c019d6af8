"""Every input kept in tests/data/regressions/ gives its documented outcome: an exit code
and a one-line message naming the file and the position, or a valid plan; no traceback."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from utamp.cli import main

from .conftest import assert_plan_valid

DIR = Path(__file__).parent / "data" / "regressions"
CASES = json.loads((DIR / "cases.json").read_text())


@pytest.mark.parametrize("case", CASES, ids=[c["problem"] + "+" + c["domain"] for c in CASES])
def test_regression_input(tmp_path, capsys, case):
    d, p = DIR / case["domain"], DIR / case["problem"]
    plan = tmp_path / "out.plan"
    code = main(["plan", str(d), str(p), "--quiet", "--plan-file", str(plan)])
    err = capsys.readouterr().err
    assert code == case["exit"], err
    if code == 0:
        assert_plan_valid(tmp_path, d, p, [x for x in plan.read_text().splitlines()
                                           if not x.startswith(";")])
        return
    assert err.count("\n") == 1 and "Traceback" not in err
    assert f"{case['file']}:{case['where']}:" in err
    assert case["says"] in err
    assert not plan.exists()


PLANS = [("plan-non-utf8-in-comment.plan", 0, None), ("plan-tab-in-step.plan", 0, None),
         ("plan-non-utf8-in-step.plan", 31, "1:3"), ("plan-binary.plan", 31, "1:1")]


@pytest.mark.parametrize("name, code, where", PLANS)
def test_plan_file_regressions(capsys, name, code, where):
    """Plans for domain.pddl/plain.pddl (one step, ``(a)``): bytes that are not UTF-8 are
    fine in a comment and named by position in a step; a tab is whitespace."""
    plan = DIR / name
    assert main(["validate", str(DIR / "domain.pddl"), str(DIR / "plain.pddl"),
                 str(plan)]) == code
    cap = capsys.readouterr()
    if code == 0:
        assert "Plan valid" in cap.out
    else:
        assert cap.err.count("\n") == 1 and f"{name}:{where}:" in cap.err
