"""The paper's two tasks against Fast Downward's process, interleaved repeat by repeat.

    python3 bench/run_paper.py [--repeats 7] -> docs/benchmarks-paper.md, .json

For green-blocks and dinner-for-two (hand-only and -panda), each repeat runs, in turn:
Fast Downward's whole process on the scene's exported PDDL (lazy GBFS, h_FF, preferred
operators; ``utamp.bench.contenders.run_fd``), lama-first likewise, and in this warm
process utamp on the same PDDL as PDDL input (``utamp.search.solve``: Fast Downward's
search exactly, the same expansions), utamp on it as a scene searches it (``solve`` with
``search_options``: the operator order, the plain search first, the lookahead), and the
whole ``solve_scene`` (perception, the PDDL, the search, the trajectories). Medians of
the repeats; every plan checked by VAL.
"""

from __future__ import annotations

import argparse
import json
import platform
import statistics
import sys
import tempfile
import time
from datetime import date
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent
sys.path.insert(0, str(ROOT))

from utamp.bench import contenders as C  # noqa: E402
from utamp.execution.problem import utamp_task  # noqa: E402
from utamp.execution.solve import search_options, solve_scene  # noqa: E402
from utamp.scene import open_scene  # noqa: E402
from utamp.search import solve  # noqa: E402

TASKS = ["green-blocks", "dinner-for-two", "green-blocks-panda", "dinner-for-two-panda"]
COLUMNS = ("fd", "lama", "pddl", "scene", "solve_scene")


def measure(name: str, repeats: int, limit: float) -> dict:
    scene = open_scene(name)
    task = utamp_task(scene)
    times: dict[str, list[float]] = {k: [] for k in COLUMNS}
    steps: dict[str, int] = {}
    valid: dict[str, bool] = {}
    with tempfile.TemporaryDirectory() as tmp:
        d, p = Path(tmp) / "domain.pddl", Path(tmp) / "problem.pddl"
        d.write_text(task.domain)
        p.write_text(task.problem)
        solve(d, p)                                     # this task's first load, untimed
        for _ in range(repeats):
            for col in COLUMNS:
                t0 = time.perf_counter()
                if col in ("fd", "lama"):
                    got = C.run_fd(str(d), str(p), limit,
                                   alias="lama-first" if col == "lama" else None)
                    times[col].append(got["wall_s"])
                    plan = got["plan"]
                elif col == "pddl":
                    plan = solve(d, p, time_limit=limit).plan
                elif col == "scene":
                    plan = solve(d, p, time_limit=limit,
                                 **search_options(scene, task.goal_atoms,
                                                  percept=task.percept)).plan
                else:
                    plan = solve_scene(scene, time_limit=limit).plan
                if col not in ("fd", "lama"):
                    times[col].append(time.perf_counter() - t0)
                steps[col] = len(plan)
                if col not in valid:
                    valid[col] = bool(plan) and C.val_check(str(d), str(p), plan)
    return {"task": name, "s": {k: statistics.median(v) for k, v in times.items()},
            "steps": steps, "valid": valid}


def write(rows: list[dict], args) -> None:
    out = ROOT / "docs" / "benchmarks-paper.md"
    L = ["# Benchmarks: the paper's tasks against Fast Downward", "",
         f"`python3 bench/run_paper.py --repeats {args.repeats}` ({date.today()}, "
         f"{platform.processor() or platform.machine()}, Python {platform.python_version()};"
         " medians of the repeats, the five interleaved in each). *FD*, *lama*: Fast "
         "Downward's whole process on the scene's exported PDDL (lazy GBFS with h_FF and "
         "preferred operators; `--alias lama-first`). *utamp PDDL*: `utamp.search.solve` on "
         "the same files in a warm process, Fast Downward's search exactly. *utamp scene*: "
         "the same files searched as a scene is (the operator order, the plain search "
         "first, the lookahead; docs/search.md). *solve_scene*: the whole pipeline from the "
         "scene (perception, the PDDL, the search, the trajectories). Every plan checked "
         "by VAL.", "",
         "| task | FD s | lama s | utamp PDDL s | utamp scene s | solve_scene s | "
         "FD ÷ PDDL | FD ÷ scene | FD ÷ solve_scene | plan steps FD / lama / PDDL / scene / "
         "solve_scene | all valid |",
         "|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        s = r["s"]
        L.append(f"| {r['task']} | {s['fd']:.3f} | {s['lama']:.3f} | {s['pddl']:.3f} | "
                 f"{s['scene']:.3f} | {s['solve_scene']:.3f} | {s['fd'] / s['pddl']:.1f}× | "
                 f"{s['fd'] / s['scene']:.1f}× | {s['fd'] / s['solve_scene']:.1f}× | "
                 + " / ".join(str(r["steps"][k]) for k in COLUMNS)
                 + f" | {'yes' if all(r['valid'].values()) else 'NO'} |")
    out.write_text("\n".join(L) + "\n")
    out.with_suffix(".json").write_text(json.dumps(rows, indent=1) + "\n")
    print(f"wrote {out.relative_to(ROOT)}, .json", file=sys.stderr)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--repeats", type=int, default=7)
    ap.add_argument("--limit", type=float, default=60.0)
    args = ap.parse_args()
    if C.fd_driver() is None:
        print("Fast Downward is not installed: pip install up-fast-downward",
              file=sys.stderr)
        return 2
    solve_scene(open_scene("green-blocks"))              # numba's first load, untimed
    rows = []
    for name in TASKS:
        rows.append(measure(name, args.repeats, args.limit))
        print(f"  {name}: " + ", ".join(f"{k} {v:.3f}s" for k, v in rows[-1]["s"].items()),
              file=sys.stderr, flush=True)
    write(rows, args)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
