"""``utamp bench run`` and ``utamp bench report`` (docs/bench.md)."""

from __future__ import annotations

import argparse
import math
import os
import sys
from pathlib import Path

from ..errors import PlanningError

DEFAULT_STORE = "utamp-bench.sqlite"


class BenchUsage(PlanningError):
    """Options of ``utamp bench`` that cannot work together (exit 2)."""

    exit_code = 2


# each worker is a process with its own semaphores; beyond a few a core they only queue
MAX_WORKERS = 4 * (os.cpu_count() or 1)

def _utamp_version() -> str:
    from .. import __version__
    from .contenders import package_version
    return package_version("utamp") or __version__


def _need_dask() -> None:
    import importlib.util
    for mod, pkg in (("distributed", "dask[distributed]"), ("tqdm", "tqdm")):
        if importlib.util.find_spec(mod) is None:
            raise BenchUsage(f"utamp bench needs {pkg}: pip install 'utamp[sweep]'",
                             "utamp bench")


def cmd_run(args) -> int:
    from .store import Store
    from .suite import read_suites
    from .sweep import SweepInterrupted, planners, run_sweep
    _need_dask()
    names = planners(args.planners)
    if args.repeats < 1:
        raise BenchUsage("--repeats must be at least 1", "--repeats")
    if not math.isfinite(args.timeout) or args.timeout <= 0:
        raise BenchUsage(f"--timeout must be a positive, finite number of seconds, got "
                         f"{args.timeout}", "--timeout")
    if args.scheduler is not None and not args.scheduler.strip():
        raise BenchUsage("--scheduler needs an address (tcp://HOST:PORT); leave it out for "
                         "a local cluster", "--scheduler")
    if args.workers is not None and (not 1 <= args.workers <= MAX_WORKERS
                                     or args.scheduler):
        raise BenchUsage(f"--workers must be from 1 to {MAX_WORKERS} (4 a core of this "
                         "machine), and is for the local cluster only (not with "
                         "--scheduler)", "--workers")
    tasks = read_suites(args.suite)
    store = Store(args.store, _utamp_version())
    try:
        res = run_sweep(tasks, names, store, repeats=args.repeats, timeout=args.timeout,
                        order=args.order,
                        scheduler=args.scheduler, workers=args.workers,
                        progress=not args.quiet and not args.verbose_only,
                        verbose=args.verbose)
    except SweepInterrupted as exc:
        print(f"utamp: interrupted: {exc}", file=sys.stderr)
        return 130
    finally:
        store.close()
    if not args.quiet:
        where = "" if not res.ran else f" in {res.wall_s:.1f} s on {res.workers} workers"
        counts = ", ".join(f"{k} {v}" for k, v in sorted(res.statuses.items()))
        print(f"utamp bench: {res.ran} runs done{where}, {res.skipped} were already stored"
              + (f" ({counts})" if counts else "")
              + f"; results in {args.store}: utamp bench report {args.store}",
              file=sys.stderr)
    return 0


def cmd_report(args) -> int:
    from .report import markdown, plot
    from .store import Store
    store = Store(args.store, _utamp_version(), writing=False)
    try:
        rows = list(store.rows())
    finally:
        store.close()
    if args.reference is not None:
        known = sorted({r["planner"] for r in rows})
        if args.reference not in known:
            raise BenchUsage(f"no runs of {args.reference!r} in the store; its planners: "
                             f"{', '.join(known) or 'none'}", "--reference")
    damaged = [r for r in rows if r.get("damaged")]
    if damaged:
        rows = [r for r in rows if not r.get("damaged")]
        names = "; ".join(f"{r['task']} {r['planner']} #{r['repeat']} ({r['damaged']})"
                          for r in damaged[:5])
        print(f"utamp bench: {len(damaged)} damaged row(s) left out of the report: {names}"
              + (" ..." if len(damaged) > 5 else ""), file=sys.stderr)
    ref = args.reference or "utamp"     # given: it is in the store; else utamp, or the first
    plots: list[str] = []
    if args.output:
        out = Path(args.output)
        try:
            out.mkdir(parents=True, exist_ok=True)
        except OSError as exc:
            raise BenchUsage(f"cannot make the folder: {exc.strerror}", args.output) from None
        try:
            plots = plot(rows, out, ref)
        except ImportError:
            print("utamp bench: matplotlib is not installed, no plots (pip install "
                  "'utamp[sweep]')", file=sys.stderr)
    text = markdown(rows, os.path.basename(args.store), ref, plots)
    if args.output:
        tmp = Path(args.output) / ".report.md.tmp"
        tmp.write_text(text)
        tmp.replace(Path(args.output) / "report.md")
    sys.stdout.write(text)
    return 0


def add_parser(sub, full: bool = True) -> None:
    """Add ``bench`` with its verbs to the main parser's subcommands; only its name and
    help when another verb runs (``full=False``: its options import the contenders)."""
    help_ = "planner-comparison sweeps on Dask, into a resumable results store"
    if not full:
        sub.add_parser("bench", help=help_)
        return
    from .contenders import CONTENDERS
    b = sub.add_parser("bench", help=help_)
    verbs = b.add_subparsers(dest="bench_verb", required=True)
    r = verbs.add_parser("run", help="run every (task, planner, repeat) the store lacks",
                         formatter_class=argparse.ArgumentDefaultsHelpFormatter)
    r.add_argument("suite", nargs="+", help="suite files: one task a line, 'DOMAIN PROBLEM' "
                   "or 'PROBLEM' with domain.pddl beside it")
    r.add_argument("--planners", default="utamp,fd",
                   help="comma-separated: " + ", ".join(CONTENDERS)
                   + ", or module:attribute for a plug-in Contender")
    r.add_argument("--repeats", type=int, default=1, help="runs per task and planner")
    r.add_argument("--timeout", type=float, default=300.0, help="seconds per run")
    r.add_argument("--order", choices=["interleaved", "grouped"], default="interleaved",
                   help="interleaved: each task's planners, repeat by repeat; grouped: a "
                        "planner's repeats of a task back to back (warm caches favour "
                        "in-process runs: docs/bench-measured.md)")
    r.add_argument("--scheduler", metavar="ADDRESS",
                   help="a running Dask scheduler (tcp://host:8786); default: a local "
                        "cluster of one single-threaded worker per core")
    r.add_argument("--workers", type=int,
                   help=f"1 to {MAX_WORKERS} (4 a core): workers of the local cluster "
                        f"(default: {os.cpu_count()}, the cores)")
    r.add_argument("--store", default=DEFAULT_STORE, help="the SQLite results store")
    r.add_argument("--verbose", action="store_true", help="a line per finished run")
    r.add_argument("--quiet", action="store_true", help="no progress bar and no summary")
    r.set_defaults(func=cmd_run, verbose_only=False)
    p = verbs.add_parser("report", help="markdown tables, headline ratios and plots of a "
                         "store")
    p.add_argument("store", help="a store written by utamp bench run")
    p.add_argument("-o", "--output", metavar="DIR", help="also write DIR/report.md and the "
                   "plots (times.png, coverage.png)")
    p.add_argument("--reference", default=None, help="the planner the ratios divide by "
                   "(default utamp, else the first in the store)")
    p.set_defaults(func=cmd_report)
