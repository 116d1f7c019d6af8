"""A sweep: every (task, planner, repeat) not yet in the store becomes one Dask task; each
result is stored the moment it arrives. A ``LocalCluster`` of one single-threaded worker per
core by default (runs never share a core), or the scheduler at ``--scheduler ADDRESS``."""

from __future__ import annotations

import contextlib
import functools
import importlib
import io
import os
import platform
import socket
import sys
import tempfile
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

from ..errors import EXIT_USAGE, PlanningError
from .contenders import CONTENDERS, Contender, measured, package_version, val_check, val_installed
from .store import Store, StoreError
from .suite import BenchTask

EXIT_NO_SCHEDULER = 40


class PlannerError(PlanningError):
    """A planner name that is not known, or one that is not installed here (exit 2)."""

    exit_code = EXIT_USAGE


class SchedulerError(PlanningError):
    """The Dask scheduler given did not answer (exit 40)."""

    exit_code = EXIT_NO_SCHEDULER


class SchedulerAddressError(PlanningError):
    """``--scheduler`` names no address Dask can read (a usage error, exit 2)."""

    exit_code = EXIT_USAGE


class SweepInterrupted(Exception):
    """Ctrl-C during a sweep: what was stored stays; the same command resumes."""

    def __init__(self, stored: int, total: int, store: str) -> None:
        self.stored, self.total, self.store = stored, total, store
        super().__init__(f"{stored} of {total} runs stored in {store}; the same command "
                         "resumes")


def contender(name: str) -> Contender:
    """A planner by name: one of :data:`CONTENDERS`, or ``module:attribute`` naming a
    :class:`Contender` (a plug-in; the module must import on the workers too)."""
    if name in CONTENDERS:
        return CONTENDERS[name]
    if ":" in name:
        mod, _, attr = name.partition(":")
        try:
            obj = getattr(importlib.import_module(mod), attr)
        except (ImportError, AttributeError) as exc:
            raise PlannerError(f"planner plug-in {name}: {exc}", "--planners") from None
        if not isinstance(obj, Contender):
            raise PlannerError(f"planner plug-in {name} is not a utamp.bench.Contender",
                               "--planners")
        return obj
    raise PlannerError(f"unknown planner {name!r}: known are {', '.join(CONTENDERS)} (or "
                       "module:attribute for a plug-in)", "--planners")


def planners(spec: str) -> list[str]:
    """``--planners a,b,c`` checked: known and installed, each once."""
    names = [n.strip() for n in spec.split(",") if n.strip()]
    if not names:
        raise PlannerError("no planner given", "--planners")
    stored = [contender(n).name for n in names]
    if len(set(stored)) != len(stored):
        raise PlannerError("a planner is named twice", "--planners")
    for n in names:
        why = contender(n).missing()
        if why:
            raise PlannerError(f"planner {n} is not installed here: {why}", "--planners")
    return names


@functools.cache
def _machine() -> str:
    model = platform.processor() or platform.machine()
    try:
        for ln in Path("/proc/cpuinfo").read_text().splitlines():
            if ln.startswith("model name"):
                model = ln.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    return f"{socket.gethostname()}: {model}, {os.cpu_count()} cores"


def _val(domain: Path, problem: Path, plan: list[str]) -> bool | None:
    """VAL's verdict, or None when VAL is not installed."""
    return val_check(str(domain), str(problem), plan) if val_installed() else None


def _lifted(domain: Path, problem: Path, plan: list[str]) -> bool | None:
    """utamp's lifted validator, or None when utamp cannot read the task."""
    from ..search.pddl import load
    from ..search.validate import validate_plan
    try:
        dom, prob = load(domain, problem)
        return validate_plan(dom, prob, plan).valid
    except PlanningError:
        return None


def run_one(task: BenchTask, planner: str, repeat: int, timeout: float) -> dict:
    """One run, on a worker: the task's files written afresh, the planner run and timed,
    its plan judged by VAL and by utamp's lifted validator. Never raises for a planner's
    failure: that is the row's status."""
    c = contender(planner)
    with tempfile.TemporaryDirectory(prefix="utamp-bench-") as tmp:
        d = Path(tmp) / "d" / Path(task.domain).name
        p = Path(tmp) / "p" / Path(task.problem).name
        for f, text in ((d, task.domain_text), (p, task.problem_text)):
            f.parent.mkdir()
            f.write_text(text)
        said = io.StringIO()   # the parser's warnings: kept with the run, not on stderr
        with contextlib.redirect_stderr(said):
            try:
                out = measured(c, str(d), str(p), timeout)
            except Exception as exc:  # a contender's bug is this run's result
                out = dict(status="error", wall_s=None, plan=[],
                           error=f"{type(exc).__name__}: {exc}"[:300])
            plan = out.pop("plan", None) or []
            val = lifted = None
            if out["status"] == "solved":
                val, lifted = _val(d, p, plan), _lifted(d, p, plan)
                if val is False or lifted is False:
                    out["status"] = "invalid plan"
        if said.getvalue().strip():
            out["warnings"] = said.getvalue().replace(tmp, "")[:500]
    stats = {k: v for k, v in out.items()
             if k not in ("status", "wall_s", "cpu_s", "expanded")
             and isinstance(v, (int, float, str)) and not isinstance(v, bool)}
    versions = {"planner": c.version(), "utamp": package_version("utamp"),
                "python": platform.python_version(), "numba": package_version("numba")}
    return dict(task=task.name, planner=c.name, repeat=repeat, task_sha=task.sha,
                domain=task.domain, problem=task.problem, status=out["status"],
                wall_s=out.get("wall_s"), cpu_s=out.get("cpu_s"),
                plan_length=len(plan) if out["status"] == "solved" else None,
                val=val, lifted=lifted, expanded=out.get("expanded"), timeout_s=timeout,
                worker=f"{socket.gethostname()}:{os.getpid()}", machine=_machine(),
                versions=versions, stats=stats,
                finished_at=time.strftime("%Y-%m-%dT%H:%M:%S"))


def _crashed_row(task: BenchTask, planner: str, repeat: int, timeout: float,
                 exc: BaseException) -> dict:
    """A run Dask gave up on (its workers died each time it was tried): stored as such, so
    nothing is dropped silently; a rerun tries it again."""
    return dict(task=task.name, planner=contender(planner).name, repeat=repeat,
                task_sha=task.sha, domain=task.domain, problem=task.problem,
                status="crashed", wall_s=None,
                cpu_s=None, plan_length=None, val=None, lifted=None, expanded=None,
                timeout_s=timeout, worker=None, machine=None, versions={},
                stats={"error": f"{type(exc).__name__}: {exc}"[:300]},
                finished_at=time.strftime("%Y-%m-%dT%H:%M:%S"))


@dataclass
class SweepResult:
    total: int                  # runs the sweep asks for
    skipped: int                # already in the store
    ran: int = 0
    crashed: int = 0
    workers: int = 0
    wall_s: float = 0.0
    statuses: dict[str, int] = field(default_factory=dict)


ORDERS = ("interleaved", "grouped")


def _order(tasks, names, repeats, order):
    if order == "grouped":       # a planner's repeats back to back, as run_bench once did
        return [(t, n, r) for t in tasks for n in names for r in range(repeats)]
    return [(t, n, r) for r in range(repeats) for t in tasks for n in names]


def pending_runs(tasks: list[BenchTask], names: list[str], repeats: int,
                 store: Store, order: str = "interleaved"
                 ) -> tuple[list[tuple[BenchTask, str, int]], int]:
    """The runs not yet stored, ``interleaved`` (repeat by repeat, task by task, every
    planner on a task before the next task) or ``grouped`` (each planner's repeats of a
    task back to back). Refuses a store whose task of that name differs."""
    done = store.done(retry=("crashed",))
    todo = []
    for t, n, r in _order(tasks, names, repeats, order):
        sha = done.get((t.name, contender(n).name, r))
        if sha is None:
            todo.append((t, n, r))
        elif sha != t.sha:
            raise StoreError(f"task {t.name} in the store is not the task of that name now "
                             "(its files changed): give a new --store", store.path)
    return todo, repeats * len(tasks) * len(names) - len(todo)


def _probe(scheduler: str) -> None:
    """A ``tcp://host:port`` that refuses connections is said at once: Dask's client would
    retry it for its whole 10 s timeout first."""
    import socket
    from urllib.parse import urlsplit
    try:
        u = urlsplit(scheduler)
        host, port = u.hostname, u.port
    except ValueError:
        return                            # the client's own message says what is wrong
    if u.scheme != "tcp" or not host or port is None:
        return
    try:
        socket.create_connection((host, port), timeout=5).close()
    except ConnectionRefusedError as exc:
        raise SchedulerError(f"the Dask scheduler did not answer: {exc}", scheduler) from None
    except OSError:
        return                            # unreachable or slow: the client decides


def _client(scheduler: str | None, workers: int | None):
    import logging

    import dask
    from dask.distributed import Client, LocalCluster
    # The scheduler's own complaints (a worker died, a task failed) become rows and the
    # summary line; they are not printed as log lines.
    logging.getLogger("distributed").setLevel(logging.CRITICAL)
    if scheduler:
        _probe(scheduler)
        try:
            client = Client(scheduler, timeout="10s")
        except (OSError, TimeoutError) as exc:
            raise SchedulerError(f"the Dask scheduler did not answer: {exc}",
                                 scheduler) from None
        except ValueError as exc:
            raise SchedulerAddressError(f"not a scheduler address: {exc}",
                                        scheduler) from None
        wait = float(os.environ.get("UTAMP_BENCH_WORKER_WAIT", "60"))
        try:
            client.wait_for_workers(1, timeout=wait)
        except (TimeoutError, OSError):
            client.close()
            raise SchedulerError(f"the scheduler has no workers (waited {wait:g} s): start "
                                 "some with `dask worker ADDRESS --nthreads 1`",
                                 scheduler) from None
        return client, None
    # One run at a time on a worker: with Dask's default saturation a second run waits in a
    # worker's queue, and is blamed (and given up on) when the first one kills the worker.
    dask.config.set({"distributed.scheduler.worker-saturation": 1.0})
    cluster = LocalCluster(n_workers=workers or os.cpu_count() or 1, threads_per_worker=1,
                           processes=True, dashboard_address=None,
                           silence_logs=logging.CRITICAL)
    return Client(cluster), cluster


def run_sweep(tasks: list[BenchTask], names: list[str], store: Store, *, repeats: int = 1,
              timeout: float = 300.0, order: str = "interleaved",
              scheduler: str | None = None,
              workers: int | None = None, progress: bool = True,
              verbose: bool = False,
              on_row: Callable[[dict], None] | None = None) -> SweepResult:
    """Run what the store lacks; every row is in the store before the next is awaited."""
    todo, skipped = pending_runs(tasks, names, repeats, store, order)
    res = SweepResult(total=len(todo) + skipped, skipped=skipped)
    if not todo:
        return res
    from dask.distributed import as_completed
    t0 = time.perf_counter()
    client, cluster = _client(scheduler, workers)
    bar = None
    try:
        res.workers = len(client.scheduler_info().get("workers", {}))
        futures = {}
        for t, n, r in todo:
            f = client.submit(run_one, t, n, r, timeout, pure=False,
                              key=f"run-{t.sha}-{n}-{r}-{time.time_ns()}")
            futures[f] = (t, n, r)
        if progress:
            from tqdm import tqdm
            bar = tqdm(total=len(todo), unit="run", file=sys.stderr, dynamic_ncols=True,
                       desc=f"{len(todo)} runs on {res.workers} workers", mininterval=0.5)
        for fut in as_completed(list(futures)):
            t, n, r = futures.pop(fut)
            if fut.status == "finished":
                row = fut.result()
            else:
                row = _crashed_row(t, n, r, timeout, fut.exception())
                res.crashed += 1
            store.add(row)
            res.ran += 1
            res.statuses[row["status"]] = res.statuses.get(row["status"], 0) + 1
            if on_row:
                on_row(row)
            line = (f"{row['task']} {row['planner']} #{row['repeat']}: {row['status']}"
                    + (f" {row['wall_s']:.3f} s" if row.get("wall_s") is not None else ""))
            if bar is not None:
                bar.set_postfix_str(line[-60:], refresh=False)
                bar.update(1)
                if verbose:
                    bar.write(line, file=sys.stderr)
            elif verbose:
                print(line, file=sys.stderr, flush=True)
    except KeyboardInterrupt:
        raise SweepInterrupted(skipped + res.ran, res.total, store.path) from None
    finally:
        if bar is not None:
            bar.close()
        _close(client, cluster)
        res.wall_s = time.perf_counter() - t0
    return res


def _close(client, cluster) -> None:
    """Shut the cluster down without its shutdown noise reaching the user."""
    import contextlib
    import io
    with contextlib.redirect_stderr(io.StringIO()):
        try:
            client.close(timeout=10)
            if cluster is not None:
                cluster.close(timeout=10)
        except Exception:  # noqa: BLE001 - closing a dying cluster may fail; results are stored
            pass
