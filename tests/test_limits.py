"""Limits that bind the whole run (utamp.limits): the console script's parent process ends a
child that passes --time-limit or --memory-limit, with the documented exit code, one line,
and no output left behind. How soon it ends them is measured in bench/limits.py."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time

from utamp import errors as E
from utamp import limits
from utamp.cli import main

CLI = [sys.executable, "-m", "utamp.cli"]


def _run(args: list[str], **kw) -> subprocess.CompletedProcess:
    return subprocess.run(CLI + args, capture_output=True, text=True, timeout=120, **kw)


def test_time_limit_ends_a_run_the_planner_cannot_stop(tmp_path):
    # blind search on a large task: the watch, or the search's own check, ends it
    out = tmp_path / "p.plan"
    r = _run(["plan", "--example", "visitall:120", "--heuristic", "blind", "--quiet",
              "--time-limit", "1", "--plan-file", str(out)])
    assert r.returncode == E.EXIT_OUT_OF_TIME, r.stderr
    assert "Traceback" not in r.stderr
    assert "out of time: --time-limit 1 s reached" in r.stderr
    assert not out.exists() and not list(tmp_path.iterdir())


def test_memory_limit_is_the_whole_process(tmp_path):
    # start-up alone holds more than 20 MiB (numpy; 35 MiB in all with the kernels built
    # ahead of time, 157 MiB on numba's JIT): the watch ends the run
    out = tmp_path / "p.plan"
    r = _run(["plan", "--example", "blocksworld:6", "--quiet", "--memory-limit", "20",
              "--plan-file", str(out)])
    assert r.returncode == E.EXIT_OUT_OF_MEMORY, r.stderr
    assert "past --memory-limit 20 MB" in r.stderr and "Traceback" not in r.stderr
    assert not list(tmp_path.iterdir())


def test_generous_limits_leave_the_run_alone(tmp_path):
    out = tmp_path / "p.plan"
    r = _run(["plan", "--example", "blocksworld:6", "--quiet", "--time-limit", "100",
              "--memory-limit", "4000", "--plan-file", str(out)])
    assert r.returncode == 0, r.stderr
    assert out.read_text().strip().endswith("(unit cost)")
    assert r.stdout == out.read_text()


def test_scene_run_ended_leaves_no_report(tmp_path):
    report = tmp_path / "r.json"
    r = _run(["simulate", "dinner-for-two", "--quiet", "--time-limit", "0.5", "--json",
              str(report)])
    assert r.returncode == E.EXIT_OUT_OF_TIME, r.stderr
    assert not list(tmp_path.iterdir())


def test_interrupt_reaches_the_watched_child(tmp_path):
    p = subprocess.Popen(CLI + ["plan", "--example", "blocksworld:40", "--heuristic", "blind",
                                "--time-limit", "60"],
                         stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    line = p.stderr.readline()             # the search's first progress line: it is running
    assert "new best" in line or "h=" in line, line
    p.send_signal(signal.SIGINT)           # to the parent alone, as `kill -INT` would
    err = line + p.stderr.read()
    assert p.wait(timeout=30) == 130, err
    assert "utamp: interrupted" in err and "Traceback" not in err


def test_a_child_killed_by_a_signal_is_an_internal_error(capsys):
    code = limits.supervised(lambda: os.kill(os.getpid(), signal.SIGKILL) or 0,
                             started=time.perf_counter(), time_limit=30.0, memory_mb=None,
                             outputs=[])
    assert code == E.EXIT_CRITICAL
    assert "ended with signal SIGKILL" in capsys.readouterr().err


def test_the_child_exit_code_is_passed_on():
    code = limits.supervised(lambda: 11, started=time.perf_counter(), time_limit=30.0,
                             memory_mb=None, outputs=[])
    assert code == 11


def test_a_bug_is_one_line_and_exit_35(monkeypatch, capsys):
    from utamp import cli

    def broken(args):
        raise ZeroDivisionError("division by zero")
    monkeypatch.setattr(cli, "cmd_plan", broken)
    monkeypatch.delenv("UTAMP_TRACEBACK", raising=False)
    # the parser holds the function: rebuild it after the patch
    assert main(["plan", "--example", "gripper:2"]) == E.EXIT_CRITICAL
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("utamp: internal error: ZeroDivisionError")
    assert "test_limits.py" in err[0]


def test_process_start_is_before_now():
    start = limits.process_start()
    # at most a minute back (a process older than that counts from now: the guard against
    # a clock that /proc and this one disagree on)
    assert 0.0 <= time.perf_counter() - start <= 60.0 + 1.0


def test_scene_time_limit_covers_perception_in_process(capsys):
    # called from Python there is no watch: the limit is solve_scene's own, and a run
    # stopped before grounding still prints its summary (a KeyError here once)
    assert main(["solve", "dinner-for-two", "--time-limit", "0.001"]) == E.EXIT_OUT_OF_TIME
    err = capsys.readouterr().err
    assert "status: timeout (the time limit was reached while perceiving)" in err
    assert "internal error" not in err
