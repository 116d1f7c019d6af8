"""Plan improvement on scenes: ``solve_scene`` with the plan neighbourhood search (the
default, ``IMPROVE_SHARE``) and without it, interleaved, in one warm process.

    python3 bench/run_improve.py [--tables 30] [--repeats 3] [--no-execute]
        -> docs/benchmarks-improve.md, .json

The scenes: the shipped ones, the benchmark families at several sizes, and random
default tables (``tests/scene_gen.random_default_scene``, seeds 0 to ``--tables`` - 1,
the floating hand). For each, the better of ``--repeats`` times of each setting (they
alternate, which goes first too), the plan steps with and without, the improvement's own
time and the last depth it searched; every improved plan checked by VAL on the exported
PDDL and executed in the simulator (unless ``--no-execute``): the goal must hold by the
boxes' final poses.
"""

from __future__ import annotations

import argparse
import importlib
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

from tests.conftest import assert_plan_valid  # noqa: E402
from tests.scene_gen import random_default_scene  # noqa: E402
from utamp.execution import solve_scene  # noqa: E402
from utamp.run import execute  # noqa: E402
from utamp.scene import load_scene, open_scene, shipped_scenes  # noqa: E402

SOLVE = importlib.import_module("utamp.execution.solve")   # where search_options reads it
FAMILIES = ["kitchen:2", "kitchen:3", "kitchen:4", "kitchen:6", "kitchen:8", "kitchen:12",
            "non-monotonic:4", "non-monotonic:8", "non-monotonic:12", "non-monotonic:16",
            "sort-clutter:4", "sort-clutter:8", "sort-clutter:12", "hanoi:6", "hanoi:8",
            "blocks-world:8"]


def _scene(name: str):
    if name.startswith("table:"):
        return load_scene(random_default_scene(int(name[6:])), name)
    return open_scene(name)


def _timed(scene, share: float):
    SOLVE.IMPROVE_SHARE = share
    t = time.perf_counter()
    sol = solve_scene(scene)
    return sol, time.perf_counter() - t


def one(name: str, repeats: int, share: float, run: bool) -> dict:
    scene = _scene(name)
    times: dict[str, list[float]] = {"on": [], "off": []}
    sols = {}
    for r in range(repeats):
        for key in (("on", "off") if r % 2 == 0 else ("off", "on")):
            sol, dt = _timed(scene, share if key == "on" else 0.0)
            times[key].append(dt)
            sols[key] = sol
    on, off = sols["on"], sols["off"]
    row = {"scene": name, "status": on.status, "on_s": min(times["on"]),
           "off_s": min(times["off"])}
    if not on.solved:
        return row
    st = on.stats
    row.update(steps_off=len(off.plan) if off.solved else None, steps_on=len(on.plan),
               found=st.get("improved_from"), improve_s=st.get("improve_s", 0.0),
               depth=st.get("improve_depth", 0))
    with tempfile.TemporaryDirectory() as tmp:
        assert_plan_valid(Path(tmp), on.task.domain, on.task.problem, on.plan)
    row["valid"] = True
    if run:
        rep = execute(on.scene, on)
        row.update(executed=rep.ok, goal=rep.goal_reached)
    return row


def write(rows: list[dict], args, out: Path) -> None:
    solved = [r for r in rows if r.get("steps_on") is not None and r.get("steps_off")]
    shorter = [r for r in solved if r["steps_on"] < r["steps_off"]]
    saved = sum(r["steps_off"] - r["steps_on"] for r in solved)
    ratio = [r["on_s"] / r["off_s"] for r in solved if r["off_s"] > 0]
    data = {"command": f"python3 bench/run_improve.py --tables {args.tables} --repeats "
                       f"{args.repeats}" + (" --no-execute" if args.no_execute else ""),
            "date": date.today().isoformat(), "machine": platform.machine(),
            "python": platform.python_version(), "share": args.share,
            "summary": {"scenes": len(rows), "solved": len(solved),
                        "shorter": len(shorter), "steps_saved": saved,
                        "time_ratio_median": statistics.median(ratio) if ratio else None,
                        "time_ratio_max": max(ratio) if ratio else None,
                        "executed": sum(bool(r.get("goal")) for r in solved)},
            "rows": rows}
    out.with_suffix(".json").write_text(json.dumps(data, indent=1) + "\n")
    s = data["summary"]
    lines = [
        "# Benchmarks: plan improvement on scenes", "",
        f"Measured ({data['date']}, {data['machine']}, Python {data['python']}) by "
        f"`{data['command']}`: `solve_scene` with the plan neighbourhood search "
        f"(`IMPROVE_SHARE` = {args.share:g} states a depth per evaluated state; "
        "docs/search.md, \"Plan improvement\") and without it (0), interleaved in one "
        "warm process, the better of the repeats of each. *found*: the search's plan "
        "before any improvement; *depth*: the last neighbourhood depth searched; "
        "*improve s*: its time, within *on s*. Every improved plan valid (VAL)"
        + ("" if args.no_execute else " and executed in the simulator, the goal holding "
           "by the boxes' final poses") + ".", "",
        f"{s['solved']} solved scenes: {s['shorter']} planned shorter, "
        f"{s['steps_saved']} steps fewer in all; time with ÷ without: median "
        f"{s['time_ratio_median']:.2f}, at most {s['time_ratio_max']:.2f}"
        + ("" if args.no_execute else f"; {s['executed']} of {s['solved']} executed with "
           "the goal holding") + ".", "",
        "| scene | steps without | found | steps with | depth | off s | on s | improve s |"
        + ("" if args.no_execute else " executed |"),
        "|---|---|---|---|---|---|---|---|" + ("" if args.no_execute else "---|")]
    for r in rows:
        if r.get("steps_on") is None:
            lines.append(f"| {r['scene']} | {r['status']} | | | | {r['off_s']:.3f} | "
                         f"{r['on_s']:.3f} | |" + ("" if args.no_execute else " |"))
            continue
        ex = "" if args.no_execute else (" yes |" if r.get("goal") else " **no** |")
        lines.append(f"| {r['scene']} | {r['steps_off']} | {r['found']} | {r['steps_on']} "
                     f"| {r['depth']} | {r['off_s']:.3f} | {r['on_s']:.3f} | "
                     f"{r['improve_s']:.3f} |{ex}")
    out.with_suffix(".md").write_text("\n".join(lines) + "\n")


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--tables", type=int, default=30)
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--no-execute", action="store_true")
    args = ap.parse_args()
    args.share = SOLVE.IMPROVE_SHARE
    solve_scene(open_scene("green-blocks"))             # kernels loaded, untimed
    names = shipped_scenes() + FAMILIES + [f"table:{k}" for k in range(args.tables)]
    rows = []
    for name in names:
        row = one(name, args.repeats, args.share, not args.no_execute)
        rows.append(row)
        print(name, row.get("steps_off"), "->", row.get("steps_on"),
              f"{row['off_s']:.3f} -> {row['on_s']:.3f} s", row.get("goal", ""), flush=True)
    SOLVE.IMPROVE_SHARE = args.share
    write(rows, args, ROOT / "docs" / "benchmarks-improve")
    print("wrote docs/benchmarks-improve.md, .json")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
