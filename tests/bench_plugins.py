"""Contenders for the sweep tests, loaded as plug-ins (``tests.bench_plugins:NAME``): a slow
one (time to interrupt a sweep), one that kills its worker once, one that always does."""

from __future__ import annotations

import os
import time
from pathlib import Path

from utamp.bench.contenders import Contender
from utamp.bench.runner import run_utamp_inprocess, warm_in_process


def _slow(domain: str, problem: str, limit: float) -> dict:
    time.sleep(float(os.environ.get("UTAMP_TEST_SLEEP", "0.4")))
    return run_utamp_inprocess(domain, problem, limit)


def _crash_once(domain: str, problem: str, limit: float) -> dict:
    """The first run of each task ends its worker process; Dask must run it again."""
    marker = Path(os.environ["UTAMP_TEST_MARKERS"]) / Path(problem).name
    if not marker.exists():
        marker.touch()
        os._exit(3)
    return run_utamp_inprocess(domain, problem, limit)


def _always_crash(domain: str, problem: str, limit: float) -> dict:
    os._exit(3)


def _here() -> None:
    return None


SLOW = Contender("slow", "utamp after a sleep", _slow, _here, lambda: "test", warm_in_process)
CRASH_ONCE = Contender("crash-once", "kills its worker on a task's first run", _crash_once,
                       _here, lambda: "test", warm_in_process)
ALWAYS_CRASH = Contender("always-crash", "kills its worker every time", _always_crash, _here,
                         lambda: "test")
NOT_A_CONTENDER = object()
