"""Rounds of objects and stages over fewer operators: ``solve_scene`` as it plans (the
round of objects first, each agenda stage over the moves it needs) and with both off,
interleaved, in one warm process.

    python3 bench/run_rounds.py [--tables 100] [--limit 30] [--repeats 2] [--no-execute]
        -> docs/benchmarks-rounds.md, .json

The scenes: the shipped ones, the benchmark families at several sizes, a random table of
100 boxes with free tabletop parts (bench/run_scaling.py's tables:100), and random tables
(``tests/scene_gen.random_default_scene`` and ``random_shelf_scene``, seeds 0 to
``--tables`` - 1, the floating hand). For each, the better of ``--repeats`` times of each
setting (they alternate, which goes first too), the status and plan steps of each, how
many objects the plan was found moving, and for every plan found with the rounds: executed
in the simulator (unless ``--no-execute``), the goal holding by the boxes' final poses.
"Off" replaces ``utamp.execution.solve``'s ``movable_objects`` and ``stage_ops`` with
functions that restrict nothing: the planner as it was before them.
"""

from __future__ import annotations

import argparse
import importlib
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
sys.path.insert(0, str(HERE))

from tests.scene_gen import random_default_scene, random_shelf_scene  # noqa: E402
from utamp.execution import solve_scene  # noqa: E402
from utamp.run import execute  # noqa: E402
from utamp.scene import load_scene, open_scene, shipped_scenes  # noqa: E402

SOLVE = importlib.import_module("utamp.execution.solve")   # where solve_scene reads them
ON = (SOLVE.movable_objects, SOLVE.stage_ops)
FAMILIES = ["kitchen:6", "kitchen:12", "kitchen:25", "sort-clutter:12", "sort-clutter:24",
            "non-monotonic:8", "non-monotonic:16", "non-monotonic:32", "hanoi:8",
            "blocks-world:10"]
FREE = 'model = "none"'


def _set(on: bool) -> None:
    SOLVE.movable_objects = ON[0] if on else (lambda *a, **k: None)
    SOLVE.stage_ops = ON[1] if on else (lambda *a, **k: None)


def measure(group: str, name: str, scene, limit: float, repeats: int, k: int,
            run: bool) -> dict:
    row: dict = {"group": group, "scene": name}
    times: dict[str, list[float]] = {"on": [], "off": []}
    for r in range(repeats):
        for mode in (("on", "off") if (k + r) % 2 == 0 else ("off", "on")):
            _set(mode == "on")
            t0 = time.perf_counter()
            sol = solve_scene(scene, time_limit=limit)
            times[mode].append(time.perf_counter() - t0)
            row[mode] = {"status": sol.status, "steps": len(sol.plan),
                         "objects_round": sol.stats.get("objects_round"),
                         "stages_on_fewer_ops": sol.stats.get("stages_on_fewer_ops"),
                         "stages_again": sol.stats.get("stages_again")}
            if mode == "on":
                kept = sol
    _set(True)
    for mode in times:
        row[mode]["s"] = min(times[mode])
    if run and kept.solved:
        rep = execute(scene, kept, time_limit=limit)
        row["on"].update(executed=bool(rep.ok), goal=bool(rep.goal_reached))
    return row


def scenes(tables: int):
    for name in shipped_scenes():
        yield "shipped", name, open_scene(name)
    for name in FAMILIES:
        yield "families", name, open_scene(name)
    from run_scaling import tables as big_table
    scene, seed = big_table(100)
    yield "families", f"tables:100:{seed} (free parts)", scene
    for seed in range(tables):
        yield "random tables", f"default {seed}", load_scene(random_default_scene(seed))
    for seed in range(tables):
        yield "random shelves", f"shelf {seed}", load_scene(random_shelf_scene(seed,
                                                                               robot=FREE))


def summary(rows: list[dict]) -> dict:
    out = {}
    for g in dict.fromkeys(r["group"] for r in rows):
        rs = [r for r in rows if r["group"] == g]
        both = [r for r in rs if r["on"]["status"] == r["off"]["status"] == "solved"]
        out[g] = {
            "scenes": len(rs),
            "solved_on": sum(r["on"]["status"] == "solved" for r in rs),
            "solved_off": sum(r["off"]["status"] == "solved" for r in rs),
            "same_status": sum(r["on"]["status"] == r["off"]["status"] for r in rs),
            "shorter": sum(r["on"]["steps"] < r["off"]["steps"] for r in both),
            "longer": sum(r["on"]["steps"] > r["off"]["steps"] for r in both),
            "steps_on": sum(r["on"]["steps"] for r in both),
            "steps_off": sum(r["off"]["steps"] for r in both),
            "fewer_objects": sum(_fewer(r["on"]["objects_round"]) for r in rs
                                 if r["on"]["status"] == "solved"),
            "median_on_s": statistics.median(r["on"]["s"] for r in rs),
            "median_off_s": statistics.median(r["off"]["s"] for r in rs),
            "max_on_s": max(r["on"]["s"] for r in rs),
            "max_off_s": max(r["off"]["s"] for r in rs),
            "executed": sum(bool(r["on"].get("goal")) for r in rs),
            "not_executed": [r["scene"] for r in rs if r["on"]["status"] == "solved"
                             and "goal" in r["on"] and not r["on"]["goal"]]}
    return out


def _fewer(rounds: str | None) -> bool:
    if not rounds:
        return False
    moved, total = rounds.split(" of ")
    return moved != total


def write(rows: list[dict], args) -> None:
    sums = summary(rows)
    out = ROOT / "docs" / "benchmarks-rounds.md"
    L = ["# Benchmarks: the round of objects and the stages over fewer operators", "",
         f"`python3 bench/run_rounds.py --tables {args.tables} --limit {args.limit:g} "
         f"--repeats {args.repeats}` ({date.today()}, "
         f"{platform.processor() or platform.machine()}, Python "
         f"{platform.python_version()}; one warm process, the two settings interleaved, "
         "the better of the repeats). *on*: `solve_scene` as it plans (docs/search.md, "
         "\"A round of objects\", \"Each stage over the moves it needs\"); *off*: both "
         "restrictions replaced by none. *objects*: how many objects the plan was found "
         "moving (`stats.objects_round`); *executed*: the plan found *on* run in the "
         "simulator with the goal holding by the boxes' poses.", "",
         "| group | scenes | solved on / off | same verdict | plans shorter / longer on | "
         "steps on / off (both solved) | planned moving fewer objects | median s on / off "
         "| max s on / off | executed to the goal |",
         "|---|---|---|---|---|---|---|---|---|---|"]
    for g, s in sums.items():
        L.append(f"| {g} | {s['scenes']} | {s['solved_on']} / {s['solved_off']} | "
                 f"{s['same_status']} | {s['shorter']} / {s['longer']} | "
                 f"{s['steps_on']} / {s['steps_off']} | {s['fewer_objects']} | "
                 f"{s['median_on_s']:.3f} / {s['median_off_s']:.3f} | "
                 f"{s['max_on_s']:.2f} / {s['max_off_s']:.2f} | {s['executed']}"
                 + (f" (not: {', '.join(s['not_executed'])})" if s["not_executed"] else "")
                 + " |")
    L += ["", "## Shipped scenes and families", "",
          "| scene | s on / off | steps on / off | objects | stages on fewer operators "
          "(again on all) | executed |", "|---|---|---|---|---|---|"]
    for r in rows:
        if r["group"] not in ("shipped", "families"):
            continue
        on, off = r["on"], r["off"]
        st = (f"{on['stages_on_fewer_ops']} ({on.get('stages_again') or 0})"
              if on.get("stages_on_fewer_ops") else "—")
        L.append(f"| {r['scene']} | {on['s']:.3f} / {off['s']:.3f} | {on['steps']} / "
                 f"{off['steps']} | {on['objects_round'] or 'all'} | {st} | "
                 f"{on.get('goal', '—')} |")
    out.write_text("\n".join(L) + "\n")
    out.with_suffix(".json").write_text(json.dumps({"summary": sums, "rows": rows},
                                                   indent=1) + "\n")
    print(f"wrote {out}")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--tables", type=int, default=100)
    ap.add_argument("--limit", type=float, default=30.0)
    ap.add_argument("--repeats", type=int, default=2)
    ap.add_argument("--no-execute", action="store_true")
    args = ap.parse_args()
    solve_scene(open_scene("green-blocks"))              # numba's first load, untimed
    rows = []
    for k, (group, name, scene) in enumerate(scenes(args.tables)):
        rows.append(measure(group, name, scene, args.limit, args.repeats, k,
                            not args.no_execute))
        r = rows[-1]
        print(f"{group} {name}: on {r['on']['status']} {r['on']['steps']} "
              f"{r['on']['s']:.3f}s, off {r['off']['status']} {r['off']['steps']} "
              f"{r['off']['s']:.3f}s", flush=True)
    write(rows, args)


if __name__ == "__main__":
    main()
