"""What ``utamp bench`` and the UP engine cost and deliver; writes docs/bench-measured.md.

    python3 bench/run_sweeps.py [--rounds 2] [--ipc DIR] [--up-repeats 3]

1. **Workers.** The same sweep (the reference and generated suites, utamp and FD, one
   repeat; with ``--ipc DIR`` the IPC suite too) on a LocalCluster of 1 worker and of 2,
   alternating 1, 2, 1, 2, ... for ``--rounds`` rounds, each into a fresh store. Target:
   2 workers take at most 0.6x the wall time of 1.
2. **Agreement.** Per task, FD ÷ utamp from the 1-worker sweeps against the same ratio in
   the docs/benchmarks.json this run starts from (``bench/run_bench.py``'s sweep, its
   repeats interleaved), and from a sweep in grouped order (``--order grouped``: each
   planner's repeats of a task back to back, medians of 3), with their geometric mean and
   spread.
3. **The UP engine's overhead.** ``OneshotPlanner(name="utamp").solve`` on problems read
   by UP's PDDL reader against ``utamp.search.solve`` on the same PDDL files, interleaved,
   medians of ``--up-repeats``.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import sys
import tempfile
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent
sys.path.insert(0, str(HERE))

from run_bench import display_name  # noqa: E402

from utamp.bench.report import gmean  # noqa: E402
from utamp.bench.store import Store  # noqa: E402
from utamp.bench.suite import read_suite  # noqa: E402
from utamp.bench.sweep import run_sweep  # noqa: E402

OUT = ROOT / "docs" / "bench-measured.md"


def suites(ipc: str | None) -> list[tuple[str, object]]:
    pairs = [("reference", t) for t in read_suite(HERE / "suites" / "reference.txt")]
    pairs += [("generated", t) for t in read_suite(HERE / "suites" / "generated.txt")]
    if ipc:
        os.environ["IPC"] = str(Path(ipc).resolve())
        pairs += [("ipc", t) for t in read_suite(HERE / "suites" / "ipc.txt")]
    return pairs


def workers_and_agreement(pairs, rounds: int, timeout: float) -> dict:
    tasks = [t for _, t in pairs]
    walls: dict[int, list[float]] = {1: [], 2: []}
    ratios: dict[str, list[float]] = {}
    for rnd in range(rounds):
        for n in (1, 2):
            with tempfile.TemporaryDirectory() as tmp:
                store = Store(Path(tmp) / "s.sqlite", "measure")
                t0 = time.perf_counter()
                res = run_sweep(tasks, ["utamp", "fd"], store, timeout=timeout, workers=n,
                                progress=False)
                wall = time.perf_counter() - t0
                rows = list(store.rows())
                store.close()
            walls[n].append(wall)
            print(f"round {rnd + 1}, {n} worker(s): {wall:.1f} s for {res.ran} runs "
                  f"({res.statuses})", file=sys.stderr, flush=True)
            if n == 1:
                cell = {(r["task"], r["planner"]): r for r in rows}
                for suite, t in pairs:
                    u, f = cell.get((t.name, "utamp")), cell.get((t.name, "fd"))
                    if u and f and u["status"] == f["status"] == "solved":
                        ratios.setdefault(display_name(suite, t.name)[0], []).append(
                            f["wall_s"] / u["wall_s"])
    print("a grouped sweep, 3 repeats, 1 worker", file=sys.stderr, flush=True)
    grouped: dict[str, float] = {}
    with tempfile.TemporaryDirectory() as tmp:
        store = Store(Path(tmp) / "s.sqlite", "measure")
        run_sweep(tasks, ["utamp", "fd"], store, repeats=3, timeout=timeout, workers=1,
                  order="grouped", progress=False)
        rows = list(store.rows())
        store.close()
    for suite, t in pairs:
        med = {}
        for planner in ("utamp", "fd"):
            ws = [r["wall_s"] for r in rows if r["task"] == t.name
                  and r["planner"] == planner and r["status"] == "solved"]
            med[planner] = statistics.median(ws) if len(ws) == 3 else None
        if med["utamp"] and med["fd"]:
            grouped[display_name(suite, t.name)[0]] = med["fd"] / med["utamp"]
    old = json.loads((ROOT / "docs" / "benchmarks.json").read_text())
    then = {r["task"]: r["fd"]["wall_s"] / r["utamp"]["wall_s"] for r in old["results"]
            if r["fd"]["status"] == r["utamp"]["status"] == "solved"}
    both = sorted(set(ratios) & set(then) & set(grouped))
    per = [(t, statistics.median(ratios[t]), grouped[t], then[t]) for t in both]
    return dict(walls=walls, tasks=len(tasks), per_task=per,
                then_date=old["machine"]["date"])


def up_overhead(pairs, repeats: int) -> list[tuple[str, float, float]]:
    import warnings

    from unified_planning.io import PDDLReader
    from unified_planning.shortcuts import OneshotPlanner, get_environment

    import utamp.up  # noqa: F401
    from utamp.bench.runner import warm_in_process
    from utamp.search import solve
    get_environment().credits_stream = None
    warnings.simplefilter("ignore")
    warm_in_process()
    out = []
    for suite, t in pairs:
        name = display_name(suite, t.name)[0]
        try:
            problem = PDDLReader().parse_problem(t.domain, t.problem)
        except Exception as exc:  # noqa: BLE001 - UP's reader refuses some PDDL: say so
            print(f"{name}: UP's reader refused it: {type(exc).__name__}", file=sys.stderr)
            continue
        direct, via = [], []
        for _ in range(repeats):
            t0 = time.perf_counter()
            res = solve(Path(t.domain), Path(t.problem))
            direct.append(time.perf_counter() - t0)
            with OneshotPlanner(name="utamp") as planner:
                t0 = time.perf_counter()
                got = planner.solve(problem)
                via.append(time.perf_counter() - t0)
        if res.status != "solved" or got.plan is None:
            continue
        out.append((name, statistics.median(direct), statistics.median(via)))
        print(f"{name}: direct {out[-1][1]:.3f} s, through UP {out[-1][2]:.3f} s",
              file=sys.stderr, flush=True)
    return out


def report(w: dict, up: list, args) -> str:
    one, two = statistics.median(w["walls"][1]), statistics.median(w["walls"][2])
    per = w["per_task"]
    agree = [now / then for _, now, _, then in per]
    agree_g = [g / then for _, _, g, then in per]
    L = ["# utamp bench and the UP engine, measured", "",
         f"Written by `python3 bench/run_sweeps.py --rounds {args.rounds}"
         + (" --ipc DIR" if args.ipc else "") + f" --up-repeats {args.up_repeats}` on "
         f"{time.strftime('%Y-%m-%d')} ({os.cpu_count()} cores).", "",
         "## Workers", "",
         f"The sweep of {w['tasks']} tasks × utamp and FD, one repeat, on a LocalCluster, "
         f"alternating 1 and 2 workers for {args.rounds} rounds (each into a fresh store):",
         "", "| workers | wall s (each round) | median |", "|---|---|---|",
         f"| 1 | {', '.join(f'{x:.1f}' for x in w['walls'][1])} | {one:.1f} |",
         f"| 2 | {', '.join(f'{x:.1f}' for x in w['walls'][2])} | {two:.1f} |", "",
         f"2 workers ÷ 1 worker: **{two / one:.2f}×** (target ≤ 0.6×).", "",
         "## Agreement with docs/benchmarks.md", "",
         "FD ÷ utamp per task against the ratio `bench/run_bench.py`'s sweep wrote into "
         f"docs/benchmarks.json (measured {w['then_date']}; FD and utamp medians of its "
         "repeats, interleaved), on the "
         f"{len(per)} tasks all solved:", "",
         f"- the interleaved 1-worker sweeps above (median of {args.rounds}): sweep ÷ docs "
         f"geometric mean **{gmean(agree):.2f}×** (range {min(agree):.2f}×–"
         f"{max(agree):.2f}×);",
         "- a sweep in grouped order (`--order grouped`, 3 repeats, 1 worker): "
         f"**{gmean(agree_g):.2f}×** (range {min(agree_g):.2f}×–{max(agree_g):.2f}×).",
         "",
         "| task | FD ÷ utamp, interleaved sweep | grouped sweep | docs/benchmarks.md "
         "(run_bench.py's sweep) | interleaved ÷ docs | grouped ÷ docs |",
         "|---|---|---|---|---|---|"]
    for t, now, g, then in per:
        L.append(f"| {t} | {now:.1f}× | {g:.1f}× | {then:.1f}× | {now / then:.2f} | "
                 f"{g / then:.2f} |")
    if up:
        over = [v / d for _, d, v in up]
        L += ["", "## The unified-planning engine's overhead", "",
              "`OneshotPlanner(name=\"utamp\").solve(problem)` on the problem UP's PDDL "
              "reader made, against `utamp.search.solve(domain, problem)` on the files, in "
              f"one warm process, interleaved, medians of {args.up_repeats}. The difference "
              "is UP's PDDL writer and the plan's conversion back.", "",
              f"Through UP ÷ direct: geometric mean **{gmean(over):.2f}×** (range "
              f"{min(over):.2f}×–{max(over):.2f}×); added seconds: median "
              f"{statistics.median([v - d for _, d, v in up]):.3f} s.", "",
              "| task | direct s | through UP s | ratio |", "|---|---|---|---|"]
        for t, d, v in up:
            L.append(f"| {t} | {d:.3f} | {v:.3f} | {v / d:.2f}× |")
    return "\n".join(L) + "\n"


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--rounds", type=int, default=2)
    ap.add_argument("--ipc", metavar="DIR")
    ap.add_argument("--timeout", type=float, default=120.0)
    ap.add_argument("--up-repeats", type=int, default=3)
    ap.add_argument("--out", default=str(OUT))
    ap.add_argument("--up-only", action="store_true",
                    help="measure the UP engine again; keep the sweeps of the last run "
                         "(the .json beside --out)")
    args = ap.parse_args()
    pairs = suites(args.ipc)
    raw = Path(args.out).with_suffix(".json")
    if args.up_only:
        w = json.loads(raw.read_text())["workers"]
        w["walls"] = {int(k): v for k, v in w["walls"].items()}
        args.rounds = len(w["walls"][1])
    else:
        w = workers_and_agreement(pairs, args.rounds, args.timeout)
    up = up_overhead(pairs, args.up_repeats) if args.up_repeats else []
    raw.write_text(json.dumps(dict(workers=w, up=up), indent=1))
    Path(args.out).write_text(report(w, up, args))
    print(f"wrote {args.out}", file=sys.stderr)


if __name__ == "__main__":
    main()
