"""utamp bench: suites, the store, sweeps on Dask (resume, retries, interrupts), the report,
and the one-line errors of bad input."""

from __future__ import annotations

import os
import signal
import sqlite3
import subprocess
import sys
import time
from pathlib import Path

import pytest

pytest.importorskip("distributed",
                    reason="UNTESTED: utamp bench sweeps (dask.distributed is not installed)")

from utamp.bench.report import markdown, summarise  # noqa: E402
from utamp.bench.store import Store, StoreError  # noqa: E402
from utamp.bench.suite import SuiteError, read_suite  # noqa: E402
from utamp.bench.sweep import run_sweep  # noqa: E402
from utamp.examples import classic  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent
UTAMP = [sys.executable, "-m", "utamp.cli"]


def _suite(tmp: Path, sizes=(3, 4, 5, 6)) -> Path:
    d = tmp / "gripper"
    d.mkdir(exist_ok=True)
    (d / "domain.pddl").write_text(classic.domain_text("gripper"))
    for n in sizes:
        (d / f"g{n}.pddl").write_text(classic.gripper(n))
    lines = ["# gripper, the domain beside the problems"]
    lines += [f"gripper/g{n}.pddl" for n in sizes]
    s = tmp / "suite.txt"
    s.write_text("\n".join(lines) + "\n")
    return s


def _bench(*args, cwd: Path, env_extra: dict | None = None, timeout: float = 240):
    env = {**os.environ, "PYTHONPATH": str(ROOT), **(env_extra or {})}
    return subprocess.run([*UTAMP, "bench", *args], cwd=cwd, capture_output=True, text=True,
                          timeout=timeout, env=env)


def _one_line_error(out, code: int, *needles: str) -> None:
    assert out.returncode == code, (out.returncode, out.stderr)
    lines = out.stderr.strip().splitlines()
    assert len(lines) == 1, out.stderr
    assert "Traceback" not in out.stderr
    for n in needles:
        assert n in lines[0], lines[0]


# ---- suites -------------------------------------------------------------------------------


def test_a_suite_reads_both_line_forms_comments_and_variables(tmp_path, monkeypatch):
    _suite(tmp_path)
    monkeypatch.setenv("GRIPPER_DIR", str(tmp_path / "gripper"))
    s = tmp_path / "mixed.txt"
    s.write_text("gripper/domain.pddl gripper/g3.pddl   # explicit domain\n\n"
                 "   # only a comment\n${GRIPPER_DIR}/g4.pddl\n")
    tasks = read_suite(s)
    assert [t.name for t in tasks] == ["gripper/g3", "gripper/g4"]
    assert tasks[0].problem_text == classic.gripper(3)
    assert tasks[0].sha != tasks[1].sha


@pytest.mark.parametrize("text,line,what", [
    ("gripper/g3.pddl\ngripper/nope.pddl\n", 2, "does not exist"),
    ("a b c\n", 1, "found 3 words"),
    ("$UTAMP_NOT_SET_ANYWHERE/g3.pddl\n", 1, "is not set"),
    ("gripper/g3.pddl\ngripper/g3.pddl\n", 2, "again (line 1"),
    ("lonely/p.pddl\n", 1, "no domain.pddl beside"),
])
def test_bad_suite_lines_are_named_by_line(tmp_path, text, line, what):
    _suite(tmp_path)
    (tmp_path / "lonely").mkdir()
    (tmp_path / "lonely" / "p.pddl").write_text(classic.gripper(2))
    s = tmp_path / "bad.txt"
    s.write_text(text)
    with pytest.raises(SuiteError) as err:
        read_suite(s)
    assert err.value.line == line and what in err.value.format()
    out = _bench("run", str(s), "--store", str(tmp_path / "s.sqlite"), cwd=tmp_path)
    _one_line_error(out, 31, f"bad.txt:{line}:1", what)
    assert not (tmp_path / "s.sqlite").exists() or not list(Store(tmp_path / "s.sqlite",
                                                                   "x", writing=False).rows())


def test_a_missing_or_empty_suite_is_one_line(tmp_path):
    _one_line_error(_bench("run", "nowhere.txt", cwd=tmp_path), 31, "nowhere.txt",
                    "no such suite")
    (tmp_path / "empty.txt").write_text("# nothing\n")
    _one_line_error(_bench("run", "empty.txt", cwd=tmp_path), 31, "lists no task")


# ---- planners, stores, schedulers ---------------------------------------------------------


def test_unknown_and_bad_plugin_planners_are_usage_errors(tmp_path):
    s = _suite(tmp_path)
    _one_line_error(_bench("run", str(s), "--planners", "utamp,lama", cwd=tmp_path), 2,
                    "unknown planner 'lama'")
    _one_line_error(_bench("run", str(s), "--planners", "tests.bench_plugins:NOT_A_CONTENDER",
                           cwd=tmp_path), 2, "is not a utamp.bench.Contender")
    _one_line_error(_bench("run", str(s), "--planners", "no_such_module_x:C", cwd=tmp_path),
                    2, "planner plug-in")


def test_a_store_of_another_version_or_no_store_at_all_is_refused(tmp_path):
    s = _suite(tmp_path)
    st = Store(tmp_path / "old.sqlite", "0.0.1")
    st.close()
    _one_line_error(_bench("run", str(s), "--store", "old.sqlite", cwd=tmp_path), 31,
                    "old.sqlite", "written by utamp 0.0.1")
    (tmp_path / "junk.sqlite").write_text("this is not a database\n" * 50)
    _one_line_error(_bench("run", str(s), "--store", "junk.sqlite", cwd=tmp_path), 31,
                    "junk.sqlite", "not a utamp results store")
    _one_line_error(_bench("report", "absent.sqlite", cwd=tmp_path), 31, "absent.sqlite",
                    "no such store")


def test_a_scheduler_that_does_not_answer_is_one_line(tmp_path):
    s = _suite(tmp_path)
    t0 = time.monotonic()
    out = _bench("run", str(s), "--scheduler", "tcp://127.0.0.1:9", cwd=tmp_path)
    _one_line_error(out, 40, "tcp://127.0.0.1:9", "did not answer")
    assert time.monotonic() - t0 < 60


# ---- sweeps -------------------------------------------------------------------------------


def test_a_sweep_stores_every_run_with_plans_checked(tmp_path):
    tasks = read_suite(_suite(tmp_path))
    st = Store(tmp_path / "s.sqlite", "test")
    res = run_sweep(tasks, ["utamp", "utamp-strips"], st, repeats=2, timeout=60, workers=1,
                    progress=False)
    assert (res.ran, res.skipped, res.crashed) == (16, 0, 0)
    rows = list(st.rows())
    assert len(rows) == 16 and {r["status"] for r in rows} == {"solved"}
    assert all(r["val"] == 1 and r["lifted"] == 1 for r in rows)
    assert all(r["plan_length"] > 0 and r["wall_s"] > 0 and r["cpu_s"] >= 0 for r in rows)
    again = run_sweep(tasks, ["utamp", "utamp-strips"], st, repeats=2, timeout=60,
                      workers=1, progress=False)
    assert (again.ran, again.skipped) == (0, 16)
    st.close()


def test_a_changed_task_under_a_stored_name_is_refused(tmp_path):
    s = _suite(tmp_path, sizes=(3,))
    st = Store(tmp_path / "s.sqlite", "test")
    run_sweep(read_suite(s), ["utamp"], st, timeout=60, workers=1, progress=False)
    (tmp_path / "gripper" / "g3.pddl").write_text(classic.gripper(4))
    with pytest.raises(StoreError, match="files changed"):
        run_sweep(read_suite(s), ["utamp"], st, timeout=60, workers=1, progress=False)
    st.close()


def _stored(path: Path) -> list[tuple]:
    if not path.exists():
        return []
    try:
        with sqlite3.connect(path) as db:
            return db.execute("select task, planner, repeat, finished_at, worker from runs "
                              "order by task, repeat").fetchall()
    except sqlite3.OperationalError:   # the table is not there yet
        return []


def test_a_killed_sweep_resumes_and_loses_no_finished_run(tmp_path):
    s = _suite(tmp_path, sizes=(3, 4, 5, 6, 7, 8))
    store = tmp_path / "s.sqlite"
    env = {**os.environ, "PYTHONPATH": str(ROOT), "UTAMP_TEST_SLEEP": "0.6"}
    proc = subprocess.Popen([*UTAMP, "bench", "run", str(s), "--planners",
                             "tests.bench_plugins:SLOW", "--repeats", "2", "--workers", "1",
                             "--store", str(store), "--quiet"], cwd=tmp_path, env=env,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            start_new_session=True)
    deadline = time.monotonic() + 120
    while len(_stored(store)) < 3 and time.monotonic() < deadline and proc.poll() is None:
        time.sleep(0.1)
    os.killpg(proc.pid, signal.SIGKILL)        # a crash: no chance to tidy up
    proc.communicate()
    before = _stored(store)
    assert 3 <= len(before) < 12, before
    out = _bench("run", str(s), "--planners", "tests.bench_plugins:SLOW", "--repeats", "2",
                 "--workers", "1", "--store", str(store), cwd=tmp_path,
                 env_extra={"UTAMP_TEST_SLEEP": "0"})
    assert out.returncode == 0, out.stderr
    assert f"{12 - len(before)} runs done" in out.stderr
    assert f"{len(before)} were already stored" in out.stderr
    after = _stored(store)
    assert len(after) == 12
    assert set(before) <= set(after)           # the same rows, untouched


def test_a_run_whose_worker_dies_is_run_again_elsewhere(tmp_path):
    s = _suite(tmp_path, sizes=(3, 4))
    markers = tmp_path / "markers"
    markers.mkdir()
    out = _bench("run", str(s), "--planners", "tests.bench_plugins:CRASH_ONCE",
                 "--workers", "2", "--store", "s.sqlite", "--quiet", cwd=tmp_path,
                 env_extra={"UTAMP_TEST_MARKERS": str(markers)})
    assert out.returncode == 0, out.stderr
    assert sorted(p.name for p in markers.iterdir()) == ["g3.pddl", "g4.pddl"]
    rows = list(Store(tmp_path / "s.sqlite", "x", writing=False).rows())
    assert sorted((r["task"], r["status"]) for r in rows) == [("gripper/g3", "solved"),
                                                             ("gripper/g4", "solved")]


def test_a_run_that_always_kills_its_worker_is_stored_as_crashed(tmp_path):
    s = _suite(tmp_path, sizes=(3,))
    out = _bench("run", str(s), "--planners", "tests.bench_plugins:ALWAYS_CRASH,utamp",
                 "--workers", "2", "--store", "s.sqlite", cwd=tmp_path,
                 env_extra={"DASK_DISTRIBUTED__SCHEDULER__ALLOWED_FAILURES": "1"})
    assert out.returncode == 0, out.stderr
    rows = {r["planner"]: r for r in Store(tmp_path / "s.sqlite", "x", writing=False).rows()}
    assert rows["always-crash"]["status"] == "crashed"
    assert "KilledWorker" in rows["always-crash"]["stats"]["error"]
    assert rows["utamp"]["status"] == "solved"
    assert "crashed 1" in out.stderr
    again = _bench("run", str(s), "--planners", "tests.bench_plugins:ALWAYS_CRASH,utamp",
                   "--workers", "2", "--store", "s.sqlite", cwd=tmp_path,
                   env_extra={"DASK_DISTRIBUTED__SCHEDULER__ALLOWED_FAILURES": "1"})
    assert "1 runs done" in again.stderr and "1 were already stored" in again.stderr


def test_ctrl_c_keeps_what_was_stored_and_says_so(tmp_path):
    s = _suite(tmp_path, sizes=(3, 4, 5, 6, 7, 8))
    store = tmp_path / "s.sqlite"
    env = {**os.environ, "PYTHONPATH": str(ROOT), "UTAMP_TEST_SLEEP": "0.6"}
    proc = subprocess.Popen([*UTAMP, "bench", "run", str(s), "--planners",
                             "tests.bench_plugins:SLOW", "--workers", "1", "--store",
                             str(store), "--quiet"], cwd=tmp_path, env=env,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    deadline = time.monotonic() + 120
    while len(_stored(store)) < 2 and time.monotonic() < deadline and proc.poll() is None:
        time.sleep(0.1)
    proc.send_signal(signal.SIGINT)
    _, err = proc.communicate(timeout=60)
    assert proc.returncode == 130, err
    assert "Traceback" not in err
    n = len(_stored(store))
    assert f"interrupted: {n} of 6 runs stored" in err, err


# ---- report -------------------------------------------------------------------------------


def _row(task, planner, rep, status, wall, **kw):
    return dict(task=task, planner=planner, repeat=rep, task_sha="x", domain="d", problem="p",
                status=status, wall_s=wall, cpu_s=wall, plan_length=kw.get("length", 5),
                val=1, lifted=1, expanded=kw.get("expanded"), timeout_s=10.0, worker="w",
                machine="m", versions={"planner": "1"}, stats=kw.get("stats", {}),
                finished_at="now")


def test_the_report_computes_medians_coverage_and_geometric_means(tmp_path):
    st = Store(tmp_path / "s.sqlite", "test")
    # fd takes 2x utamp on t1 and 8x on t2 (medians of three repeats): geometric mean 4x.
    for rep, (u1, f1, u2, f2) in enumerate([(1.0, 2.0, 0.5, 4.0), (3.0, 6.0, 0.1, 0.8),
                                            (2.0, 4.0, 0.2, 1.6)]):
        st.add(_row("t1", "utamp", rep, "solved", u1, expanded=10))
        st.add(_row("t1", "fd", rep, "solved", f1, expanded=12))
        st.add(_row("t2", "utamp", rep, "solved", u2))
        st.add(_row("t2", "fd", rep, "solved", f2))
    st.add(_row("t3", "utamp", 0, "solved", 1.0))
    st.add(_row("t3", "fd", 0, "timeout", 10.0, stats={"error": "slow"}))
    rows = list(st.rows())
    tasks, names, cells = summarise(rows)
    assert cells[("t1", "utamp")]["wall_s"] == 2.0 and cells[("t2", "fd")]["wall_s"] == 1.6
    text = markdown(rows, "s.sqlite")
    assert "fd ÷ utamp, wall time, geometric mean over the 2 tasks both finished: 4.00×" in text
    assert "of 3 tasks: utamp 3, fd 2" in text
    assert "| t3 | fd | 0 | timeout | slow |" in text
    out = _bench("report", "s.sqlite", "-o", "rep", cwd=tmp_path)
    assert out.returncode == 0, out.stderr
    assert (tmp_path / "rep" / "report.md").read_text() == out.stdout
    for png in ("times.png", "coverage.png"):
        assert (tmp_path / "rep" / png).read_bytes()[:4] == b"\x89PNG"


def test_a_task_utamp_does_not_support_is_that_runs_status(tmp_path):
    d = tmp_path / "cond"
    d.mkdir()
    (d / "domain.pddl").write_text(
        "(define (domain c) (:requirements :strips :conditional-effects)\n"
        " (:predicates (a) (b))\n"
        " (:action go :parameters () :precondition (a) :effect (when (a) (b))))\n")
    (d / "p.pddl").write_text("(define (problem p) (:domain c) (:init (a)) (:goal (b)))\n")
    (tmp_path / "s.txt").write_text("cond/p.pddl\n")
    st = Store(tmp_path / "s.sqlite", "test")
    run_sweep(read_suite(tmp_path / "s.txt"), ["utamp", "utamp-cli"], st, timeout=60,
              workers=1, progress=False)
    rows = {r["planner"]: r for r in st.rows()}
    assert rows["utamp"]["status"] == rows["utamp-cli"]["status"] == "unsupported"
    assert "conditional-effects" in rows["utamp"]["stats"]["error"]
    st.close()


def test_a_sweep_on_a_running_scheduler_and_its_workers(tmp_path):
    """--scheduler ADDRESS: a real `dask scheduler` and `dask worker` on this machine."""
    dask_cli = Path(sys.executable).parent / "dask"
    if not dask_cli.exists():
        pytest.skip("UNTESTED: a sweep on a separate dask scheduler and workers (--scheduler "
                    "ADDRESS): the dask command is not installed beside this Python")
    info = tmp_path / "scheduler.json"
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    procs = [subprocess.Popen([str(dask_cli), "scheduler", "--port", "0",
                               "--dashboard-address", ":0", "--scheduler-file", str(info)],
                              stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, env=env,
                              start_new_session=True)]
    try:
        deadline = time.monotonic() + 60
        while not info.exists() and time.monotonic() < deadline:
            time.sleep(0.2)
        import json
        time.sleep(0.5)
        address = json.loads(info.read_text())["address"]
        s = _suite(tmp_path, sizes=(3, 4))
        lonely = _bench("run", str(s), "--scheduler", address, "--store", "s.sqlite",
                        cwd=tmp_path, env_extra={"UTAMP_BENCH_WORKER_WAIT": "2"})
        _one_line_error(lonely, 40, address, "has no workers (waited 2 s)")
        procs.append(subprocess.Popen([str(dask_cli), "worker", address, "--nthreads", "1",
                                       "--no-dashboard"], stdout=subprocess.DEVNULL,
                                      stderr=subprocess.DEVNULL, env=env,
                                      start_new_session=True))
        out = _bench("run", str(s), "--planners", "utamp,utamp-strips", "--scheduler",
                     address, "--store", "s.sqlite", cwd=tmp_path)
        assert out.returncode == 0, out.stderr
        assert "4 runs done" in out.stderr and "on 1 workers" in out.stderr
        rows = list(Store(tmp_path / "s.sqlite", "x", writing=False).rows())
        assert {r["status"] for r in rows} == {"solved"} and len(rows) == 4
    finally:
        for p in procs:
            os.killpg(p.pid, signal.SIGKILL)
            p.wait()


def test_a_foreign_sqlite_file_is_refused_and_left_as_it_was(tmp_path):
    path = tmp_path / "notes.sqlite"
    db = sqlite3.connect(path)
    db.execute("create table notes (x)")
    db.commit()
    db.close()
    before = path.read_bytes()
    s = _suite(tmp_path)
    out = _bench("run", str(s), "--planners", "utamp", "--store", str(path), cwd=tmp_path)
    _one_line_error(out, 31, "not a utamp results store", "left as it was")
    assert path.read_bytes() == before


def test_damaged_rows_are_named_and_left_out_and_an_unknown_reference_is_refused(tmp_path):
    st = Store(tmp_path / "s.sqlite", "test")
    st.add(_row("t1", "utamp", 0, "solved", 1.0))
    st.add(_row("t1", "fd", 0, "solved", 2.0))
    st.db.execute("update runs set stats = '{not json' where planner = 'fd'")
    st.db.commit()
    st.close()
    out = _bench("report", str(tmp_path / "s.sqlite"), cwd=tmp_path)
    assert out.returncode == 0, out.stderr
    assert "1 damaged row(s) left out of the report: t1 fd #0 (stats)" in out.stderr
    assert "| t1 |" in out.stdout
    out = _bench("report", str(tmp_path / "s.sqlite"), "--reference", "lama", cwd=tmp_path)
    _one_line_error(out, 2, "no runs of 'lama' in the store; its planners: fd, utamp")
