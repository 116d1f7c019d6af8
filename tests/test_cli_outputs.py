"""Outputs that cannot mislead: paths checked before any work, no stale file left by a
failed run, modes kept; limits and generated sizes that make no sense refused up front."""

from __future__ import annotations

import os
import stat
from pathlib import Path

import pytest

from utamp.cli import main
from utamp.examples.classic import domain_text, visitall


def _task(tmp_path, size=9):
    d, p = tmp_path / "domain.pddl", tmp_path / "problem.pddl"
    d.write_text(domain_text("visitall"))
    p.write_text(visitall(size, size, 2, 0.1, 4))
    return str(d), str(p)


@pytest.mark.parametrize("where", ["missing/out.plan", "."])
def test_a_bad_plan_file_is_refused_before_planning(tmp_path, capsys, where, monkeypatch):
    d, p = _task(tmp_path)
    monkeypatch.chdir(tmp_path)
    assert main(["plan", d, p, "--quiet", "--plan-file", where]) == 2
    cap = capsys.readouterr()
    assert cap.out == "", "no plan was made: the path is checked first"
    assert cap.err.count("\n") == 1 and f"--plan-file {where}" in cap.err


def test_a_failed_run_leaves_no_stale_plan_file(tmp_path, capsys):
    d, p = _task(tmp_path, 12)
    old = tmp_path / "sol.plan"
    old.write_text("(an old plan)\n")
    assert main(["plan", d, p, "--quiet", "--plan-file", str(old),
                 "--time-limit", "0.001"]) == 23
    assert not old.exists()


def test_a_replaced_plan_file_keeps_its_mode(tmp_path, capsys):
    d, p = _task(tmp_path, 5)
    out = tmp_path / "sol.plan"
    out.write_text("(an old plan)\n")
    os.chmod(out, 0o640)
    assert main(["plan", d, p, "--quiet", "--plan-file", str(out)]) == 0
    assert stat.S_IMODE(out.stat().st_mode) == 0o640
    assert out.read_text().startswith("(") and "(an old plan)" not in out.read_text()


def _plan_under_umask_022(d, p, out) -> int:
    umask = os.umask(0o022)
    try:
        return main(["plan", d, p, "--quiet", "--plan-file", str(out)])
    finally:
        os.umask(umask)


def test_a_new_file_gets_the_umask_mode(tmp_path, capsys):
    d, p = _task(tmp_path, 5)
    out = tmp_path / "new.plan"
    assert _plan_under_umask_022(d, p, out) == 0
    assert stat.S_IMODE(out.stat().st_mode) == 0o644


@pytest.mark.parametrize("argv", [
    ["translate", "D", "P", "-o", "{tmp}"],
    ["simulate", "stack", "--json", "{tmp}"],
    ["simulate", "stack", "--png", "{tmp}/no/such/pic.png"],
    ["solve", "stack", "--json", "{tmp}/none/x.json"],
])
def test_other_outputs_are_checked_first(tmp_path, capsys, argv):
    args = [a.replace("{tmp}", str(tmp_path)) for a in argv]
    assert main(args) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "directory" in err


@pytest.mark.parametrize("value", ["nan", "inf", "0", "-1", "soon"])
def test_limits_must_be_positive_finite_numbers(tmp_path, capsys, value):
    d, p = _task(tmp_path, 5)
    for opt in ("--time-limit", "--memory-limit"):
        with pytest.raises(SystemExit) as exc:
            main(["plan", d, p, opt, value])
        assert exc.value.code == 2
        assert f"argument {opt}" in capsys.readouterr().err


@pytest.mark.parametrize("spec, why", [("blocksworld:0", "size must be from 1"),
                                       ("gripper:-4", "size must be from 1"),
                                       ("logistics:x", "size must be a whole number"),
                                       ("visitall:3:-1", "seed must be from 0"),
                                       ("gripper:3:1:2", "NAME[:SIZE[:SEED]]")])
def test_generated_examples_need_a_sensible_size(capsys, spec, why):
    assert main(["plan", "--example", spec, "--quiet"]) == 2
    err = capsys.readouterr().err
    assert why in err and err.count("\n") == 1


def test_the_time_limit_binds_the_grounding_too(tmp_path, capsys):
    """support.pddl grounds 138,720 actions: a 10 ms limit ends the run there, exit 23,
    one line saying where, no plan file."""
    from .conftest import REFERENCE
    plan = tmp_path / "p.plan"
    code = main(["plan", str(REFERENCE / "reference-domain.pddl"),
                 str(REFERENCE / "support.pddl"), "--quiet", "--time-limit", "0.01",
                 "--plan-file", str(plan)])
    err = capsys.readouterr().err
    assert code == 23 and not plan.exists()
    assert err.count("\n") == 1 and ("while grounding" in err or "while translating" in err)


def test_a_mode_is_not_carried_to_a_later_run(tmp_path, capsys):
    """The mode noted for a replaced file belongs to that run: a later run in the same
    process writing a new file of that name gives it the umask's mode."""
    d, p = _task(tmp_path, 5)
    out = tmp_path / "sol.plan"
    out.write_text("(old)\n")
    os.chmod(out, 0o600)
    assert main(["plan", d, p, "--quiet", "--plan-file", str(out)]) == 0
    out.unlink()
    assert _plan_under_umask_022(d, p, out) == 0
    assert stat.S_IMODE(out.stat().st_mode) == 0o644


def test_an_output_onto_a_device_is_written_through_never_removed(tmp_path):
    """Found by the fuzzer, as root: --plan-file /dev/null removed /dev/null as a stale
    output and left a regular file in its place. A device or a pipe is written through."""
    null = Path("/dev/null")
    if not stat.S_ISCHR(null.stat().st_mode):
        pytest.skip("UNTESTED: outputs written through a device (--plan-file /dev/null): "
                    "/dev/null is not a character device here")
    link = tmp_path / "devnull"
    link.symlink_to(null)
    d, p = _task(tmp_path)
    for target in (str(null), str(link)):
        assert main(["plan", d, p, "--quiet", "--plan-file", target]) == 0
        assert stat.S_ISCHR(null.stat().st_mode)
    assert link.is_symlink()
