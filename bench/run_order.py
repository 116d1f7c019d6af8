"""The scenes' operator order (utamp.search.order.clobbers_last) on and off, interleaved
in one warm process: `solve_scene`'s status, plan steps and time on the shipped scenes,
the benchmark families and random tables, each plan of the order's executed in the
simulator.

    python3 bench/run_order.py [--tasks 100] [--shelves 40] [--panda 40] [--limit 30]
        -> docs/benchmarks-order.md, .json

Each scene is planned four times, off/on then on/off; the times are the medians of the
two. "Off" is the same search with the operators in the grounder's order (what
``search_options(...)["clobbers_last"] = False`` gives); both use the rest of the scenes'
defaults (the lookahead, the stages per object, the plain search first).
"""

from __future__ import annotations

import argparse
import json
import platform
import statistics
import sys
import time
from datetime import date
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent
sys.path.insert(0, str(ROOT))

import utamp.execution.solve  # noqa: E402,F401
from tests.scene_gen import random_default_scene, random_shelf_scene  # noqa: E402
from utamp.run import execute  # noqa: E402
from utamp.scene import load_scene, open_scene  # noqa: E402

ES = sys.modules["utamp.execution.solve"]        # the module (the package binds the function)
SHIPPED = ["green-blocks", "dinner-for-two", "green-blocks-panda", "dinner-for-two-panda",
           "kitchen", "kitchen-panda", "mixed", "shelf", "non-monotonic",
           "non-monotonic-panda", "sort-clutter", "sort-clutter-panda", "hanoi",
           "hanoi-panda", "blocks-world", "blocks-world-panda"]
FAMILIES = ["kitchen:4", "kitchen:8", "kitchen:12", "kitchen:16", "kitchen:25",
            "sort-clutter:4", "sort-clutter:8", "sort-clutter:12", "sort-clutter:16",
            "sort-clutter:24", "non-monotonic:8", "non-monotonic:16", "non-monotonic:32",
            "hanoi:8", "blocks-world:10"]
_ORDER = {"on": True}
_search_options = ES.search_options


def _options(*args, **kwargs) -> dict:
    got = _search_options(*args, **kwargs)
    got["clobbers_last"] = got["clobbers_last"] and _ORDER["on"]
    return got


def one(name: str, scene, limit: float) -> dict:
    row: dict = {"name": name}
    for first in ("off", "on"):
        for mode in ((first, "on" if first == "off" else "off")):
            _ORDER["on"] = mode == "on"
            t0 = time.perf_counter()
            sol = ES.solve_scene(scene, time_limit=limit)
            row.setdefault(mode, []).append(time.perf_counter() - t0)
            row[f"{mode}_status"], row[f"{mode}_steps"] = sol.status, len(sol.plan)
            if mode == "on" and first == "off" and sol.solved:
                rep = execute(scene, sol, time_limit=limit)
                row["executed"] = bool(rep.ok and rep.goal_reached)
                row["replans"] = len(rep.arm_replans)
    for mode in ("off", "on"):
        row[mode] = statistics.median(row[mode])
    return row


def _cell(r: dict, mode: str) -> str:
    st = r[f"{mode}_status"]
    return f"{r[f'{mode}_steps']} steps, {r[mode]:.3f} s" if st == "solved" else \
        f"{st}, {r[mode]:.3f} s"


def write(rows: list[dict], args, out: Path) -> None:
    groups = {"shipped": [r for r in rows if r["group"] == "shipped"],
              "families": [r for r in rows if r["group"] == "families"],
              "random": [r for r in rows if r["group"] == "random"]}
    L = ["# Benchmarks: the scenes' operator order",
         "",
         f"`python3 bench/run_order.py --tasks {args.tasks} --shelves {args.shelves} "
         f"--panda {args.panda} --limit {args.limit}` ({date.today()}, "
         f"{platform.processor() or platform.machine()}, one warm process). *off*: the "
         "operators in the grounder's order; *on*: the "
         "operators that take away a precondition of a goal's operator last "
         "(utamp.search.order, the scenes' default). Each scene planned off/on, then "
         "on/off; times are the medians of the two; the order's plan executed by "
         "`utamp.run.execute` (floating hand or the scene's arm).", ""]
    rnd = groups["random"]
    same = sum(r["on_status"] == r["off_status"] and r["on_steps"] == r["off_steps"]
               for r in rnd)
    if rnd:
        ratios = [r["on"] / r["off"] for r in rnd if r["off"] > 0]
        L += [f"Random tables ({len(rnd)}: tests/scene_gen.random_default_scene seeds "
              f"0-{args.tasks - 1} with the floating hand and 0-{args.panda - 1} with the "
              f"Panda, random_shelf_scene seeds 0-{args.shelves - 1}): the "
              f"same status and plan length on {same}; time on / off "
              f"{statistics.median(ratios):.2f}x in median "
              f"({min(ratios):.2f}-{max(ratios):.2f}x); the order's plans executed to the "
              f"goal: {sum(r.get('executed', False) for r in rnd)} of "
              f"{sum(r['on_status'] == 'solved' for r in rnd)} solved.", ""]
    for key, title in (("shipped", "Shipped scenes"), ("families", "Benchmark families")):
        L += [f"## {title}", "", "| scene | off | on | on ÷ off | executed |",
              "|---|---|---|---|---|"]
        for r in groups[key]:
            ex = "yes" if r.get("executed") else ("—" if r["on_status"] != "solved" else "NO")
            L.append(f"| {r['name']} | {_cell(r, 'off')} | {_cell(r, 'on')} | "
                     f"{r['on'] / r['off']:.2f}x | {ex} |")
        L.append("")
    out.write_text("\n".join(L))
    out.with_suffix(".json").write_text(json.dumps(rows, indent=1) + "\n")


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--tasks", type=int, default=100)
    ap.add_argument("--shelves", type=int, default=40)
    ap.add_argument("--panda", type=int, default=40,
                    help="random default tables with no [robot] section (the Panda)")
    ap.add_argument("--limit", type=float, default=30.0)
    args = ap.parse_args()
    ES.search_options = _options
    ES.solve_scene(open_scene("green-blocks"))            # numba's first load, not counted
    jobs = ([(n, "shipped", lambda n=n: open_scene(n)) for n in SHIPPED]
            + [(n, "families", lambda n=n: open_scene(n)) for n in FAMILIES]
            + [(f"random {s}", "random", lambda s=s: load_scene(random_default_scene(s)))
               for s in range(args.tasks)]
            + [(f"shelf {s}", "random", lambda s=s: load_scene(random_shelf_scene(s)))
               for s in range(args.shelves)]
            + [(f"panda {s}", "random",
                lambda s=s: load_scene(random_default_scene(s, robot=None)))
               for s in range(args.panda)])
    rows = []
    for name, group, make in jobs:
        row = one(name, make(), args.limit)
        row["group"] = group
        rows.append(row)
        print(f"  {name}: off {_cell(row, 'off')}; on {_cell(row, 'on')}"
              + ("" if "executed" not in row else f"; executed {row['executed']}"),
              file=sys.stderr, flush=True)
    write(rows, args, ROOT / "docs" / "benchmarks-order.md")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
