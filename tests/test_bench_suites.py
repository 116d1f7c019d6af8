"""The shipped suites read, name every task once, and match what their generators write."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

from utamp.bench.suite import read_suite, read_suites

BENCH = Path(__file__).resolve().parent.parent / "bench"


def test_the_shipped_suites_are_current():
    out = subprocess.run([sys.executable, str(BENCH / "make_suites.py"), "--check"],
                         capture_output=True, text=True, timeout=300)
    assert out.returncode == 0, out.stderr


def test_reference_and_generated_suites_read_as_one_sweep():
    tasks = read_suites([str(BENCH / "suites" / "reference.txt"),
                         str(BENCH / "suites" / "generated.txt")])
    names = [t.name for t in tasks]
    assert len(names) == len(set(names)) == 8 + 20
    assert "green-blocks/problem" in names and "reference/support" in names
    assert all(t.domain_text.lstrip().startswith(("(define", ";")) for t in tasks)


def test_the_ipc_suite_lists_every_task_of_ipc_tasks_txt(tmp_path, monkeypatch):
    listed = [ln.split()[0] for ln in (BENCH / "ipc-tasks.txt").read_text().splitlines()
              if ln.strip() and not ln.startswith("#")]
    lines = [ln for ln in (BENCH / "suites" / "ipc.txt").read_text().splitlines()
             if ln.strip() and not ln.startswith("#")]
    assert [ln.split()[1].removeprefix("$IPC/") for ln in lines] == listed
    # Under a stand-in $IPC holding just the files it names, the suite reads.
    for ln in lines:
        for word in ln.split():
            f = tmp_path / word.removeprefix("$IPC/")
            f.parent.mkdir(parents=True, exist_ok=True)
            f.write_text("(define)\n")
    monkeypatch.setenv("IPC", str(tmp_path))
    assert len(read_suite(BENCH / "suites" / "ipc.txt")) == len(listed)
