"""The ``utamp`` command line: verbs, output formats, exit codes, atomic plan files."""

from __future__ import annotations

import json
import subprocess
import sys

import pytest

from utamp.cli import main
from utamp.examples.classic import blocksworld, domain_text

from .conftest import REFERENCE, assert_plan_valid


def _files(tmp_path, n=5, seed=3):
    d, p = tmp_path / "domain.pddl", tmp_path / "problem.pddl"
    d.write_text(domain_text("blocksworld"))
    p.write_text(blocksworld(n, seed))
    return d, p


def test_plan_prints_ipc_plan_and_writes_plan_file(tmp_path, capsys):
    d, p = _files(tmp_path)
    out_file = tmp_path / "sol.plan"
    assert main(["plan", str(d), str(p), "--plan-file", str(out_file)]) == 0
    cap = capsys.readouterr()
    lines = cap.out.strip().splitlines()
    assert lines[-1].startswith("; cost = ") and lines[-1].endswith("(unit cost)")
    assert out_file.read_text() == cap.out
    assert "status: solved" in cap.err and "expanded" in cap.err
    assert_plan_valid(tmp_path, d, p, lines[:-1])
    assert main(["validate", str(d), str(p), str(out_file)]) == 0


def test_json_output(tmp_path, capsys):
    d, p = _files(tmp_path)
    assert main(["plan", str(d), str(p), "--json", "--quiet"]) == 0
    obj = json.loads(capsys.readouterr().out)
    assert obj["status"] == "solved" and obj["plan_length"] == len(obj["plan"])
    assert_plan_valid(tmp_path, d, p, obj["plan"])
    for key in ("expanded", "evaluated", "ground_actions", "search_s", "parse_s", "ground_s"):
        assert key in obj["stats"]


def test_lookahead_option_plans_and_refuses_bad_values(tmp_path, capsys):
    """``--lookahead K``: a valid plan with lookahead states on a 12-block task; a value
    not a whole number from 0 to 100 is a usage error (exit 2) naming the option."""
    d, p = _files(tmp_path, n=12)
    assert main(["plan", str(d), str(p), "--json", "--quiet", "--lookahead", "2"]) == 0
    obj = json.loads(capsys.readouterr().out)
    assert obj["status"] == "solved" and obj["stats"]["lookaheads"] > 0
    assert obj["stats"]["plan_found"] >= obj["plan_length"]
    assert_plan_valid(tmp_path, d, p, obj["plan"])
    for bad in ("x", "-1", "101", "1.5"):
        with pytest.raises(SystemExit) as exc:       # argparse's usage error
            main(["plan", str(d), str(p), "--lookahead", bad])
        assert exc.value.code == 2
        assert "argument --lookahead" in capsys.readouterr().err


def test_quiet_prints_no_progress(tmp_path, capsys):
    d, p = _files(tmp_path)
    assert main(["plan", str(d), str(p), "--quiet"]) == 0
    cap = capsys.readouterr()
    assert cap.err == ""
    assert_plan_valid(tmp_path, d, p, cap.out.strip().splitlines()[:-1])


def test_unsolvable_exit_11(capsys):
    code = main(["plan", str(REFERENCE / "reference-domain.pddl"),
                 str(REFERENCE / "container_blocked.pddl")])
    assert code == 11
    assert "unsolvable" in capsys.readouterr().err


def test_validate_reports_first_failing_step(tmp_path, capsys):
    d, p = _files(tmp_path, n=3, seed=1)
    bad = tmp_path / "bad.plan"
    bad.write_text("(pick-up b1)\n(pick-up b2)\n")
    code = main(["validate", str(d), str(p), str(bad)])
    out = capsys.readouterr().out
    assert code == 1
    assert "Plan invalid" in out and "step " in out and "does not hold" in out


def test_time_limit_exit_23(tmp_path, capsys):
    from utamp.examples.classic import visitall
    d, p = tmp_path / "d.pddl", tmp_path / "p.pddl"
    d.write_text(domain_text("visitall"))
    p.write_text(visitall(9, 9, 1, 0.0, 0))
    code = main(["plan", str(d), str(p), "--heuristic", "blind", "--time-limit", "0.2",
                 "--quiet", "--plan-file", str(tmp_path / "x.plan")])
    assert code == 23
    assert not (tmp_path / "x.plan").exists()


def test_memory_limit_exit_22(tmp_path, capsys):
    from utamp.examples.classic import visitall
    d, p = tmp_path / "d.pddl", tmp_path / "p.pddl"
    d.write_text(domain_text("visitall"))
    p.write_text(visitall(9, 9, 1, 0.0, 0))
    assert main(["plan", str(d), str(p), "--heuristic", "blind", "--memory-limit", "2",
                 "--quiet"]) == 22


def test_usage_errors_exit_2(capsys):
    assert main(["plan"]) == 2
    assert main(["plan", "--example", "nosuchdomain"]) == 2


def test_example_runs_as_a_process(tmp_path):
    from utamp.examples.classic import gripper
    out = subprocess.run([sys.executable, "-m", "utamp.cli", "plan", "--example",
                          "gripper:4", "--quiet"], capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
    assert "(drop " in out.stdout
    assert_plan_valid(tmp_path, domain_text("gripper"), gripper(4, 0),
                      out.stdout.strip().splitlines()[:-1])


def test_translate_writes_output_sas_the_search_reads(tmp_path, capsys):
    """utamp translate: FD's output.sas format; utamp plan --sas plans on it, and the plan
    is a plan of the PDDL task."""
    d, p = _files(tmp_path, n=6)
    sas = tmp_path / "output.sas"
    assert main(["translate", str(d), str(p), "-o", str(sas)]) == 0
    assert "variables" in capsys.readouterr().err
    assert sas.read_text().startswith("begin_version\n3\nend_version\n")
    assert main(["plan", "--sas", str(sas), "--quiet"]) == 0
    plan = capsys.readouterr().out.strip().splitlines()[:-1]
    assert_plan_valid(tmp_path, d, p, plan)


def test_encoding_option_picks_the_task_searched(tmp_path, capsys):
    d, p = _files(tmp_path)
    for enc in ("fdr", "strips"):
        assert main(["plan", str(d), str(p), "--encoding", enc, "--json", "--quiet"]) == 0
        obj = json.loads(capsys.readouterr().out)
        assert obj["stats"]["encoding"] == enc
        assert_plan_valid(tmp_path, d, p, obj["plan"])


def test_in_process_main_leaves_scipy_importable():
    """The scipy import hook is for the command's own process only (run())."""
    assert main(["plan", "--example", "gripper:2", "--quiet"]) == 0
    import importlib
    import sys as _sys

    from utamp import cli
    assert not any(isinstance(f, cli._NoScipy) for f in _sys.meta_path)
    importlib.import_module("scipy.linalg")


def test_scenes_lists_what_a_user_can_name(capsys):
    from utamp.scene import shipped_scenes
    from utamp.scene.benchmarks import BENCHMARKS
    from utamp.scene.robots import arm_names
    assert main(["scenes"]) == 0
    out = capsys.readouterr().out
    names = {line.split()[0] for line in out.splitlines() if line.startswith("  ")}
    assert set(shipped_scenes()) | set(BENCHMARKS) | set(arm_names()) <= names


def test_output_closed_early_ends_quietly_with_141():
    """`utamp scenes | head -1`: the reader leaves; no internal error, no traceback, the
    code a shell gives a tool ended by SIGPIPE."""
    import os
    import subprocess
    import sys
    # the reader gone before the first write, every time (reading a line and then closing
    # raced the writer: the whole listing fits in the pipe, and once it had all been written
    # before the close the run ended 0, correctly)
    read_end, write_end = os.pipe()
    os.close(read_end)
    try:
        p = subprocess.run([sys.executable, "-m", "utamp.cli", "scenes"], stdout=write_end,
                           stderr=subprocess.PIPE, timeout=60)
    finally:
        os.close(write_end)
    err = p.stderr.decode()
    assert p.returncode == 141, err
    assert err == ""
