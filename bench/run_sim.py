"""The simulator on the paper's two tasks: checking speed against planning, and recovery
from disturbances.

    python3 bench/run_sim.py [--repeats 5] [--seeds 20] [--disturb 3]
        -> docs/benchmarks-sim.md, docs/benchmarks-sim.json, and the "Simulator" section of
           docs/benchmarks.md

Speed: in one warm process, interleaved, ``solve_scene`` (perceive + plan + motion
parameters) and ``execute`` (every check at 4 mm steps) on the same scene; medians, and the
first ``execute`` of the process reported apart (imports, first allocations). Disturbances:
``execute(..., disturb=N, seed=s)`` for each seed, each replan a search of at most 10 s.
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import time
from collections import Counter
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent

from utamp.execution import solve_scene  # noqa: E402
from utamp.scene import load_scene, scene_path  # noqa: E402
from utamp.search.lazy_search import warm_up  # noqa: E402

TASKS = ["green-blocks", "dinner-for-two"]
BEGIN, END = "<!-- simulator:begin -->", "<!-- simulator:end -->"


def speed(name: str, repeats: int) -> dict:
    t0 = time.perf_counter()
    from utamp.run import execute
    scene = load_scene(scene_path(name))
    sol = solve_scene(scene)
    t1 = time.perf_counter()
    first = execute(scene, sol)
    first_s = time.perf_counter() - t1
    plan_s, check_s = [], []
    for _ in range(repeats):
        t = time.perf_counter()
        sol = solve_scene(scene)
        plan_s.append(time.perf_counter() - t)
        t = time.perf_counter()
        rep = execute(scene, sol)
        check_s.append(time.perf_counter() - t)
        assert rep.ok, f"{name}: {rep.failure}"
    p, c = statistics.median(plan_s), statistics.median(check_s)
    return {"task": name, "plan_length": len(sol.plan), "actions": len(sol.actions),
            "samples": rep.samples, "plan_s": p, "check_s": c, "first_check_s": first_s,
            "first_ok": first.ok, "samples_per_s": rep.samples / c, "check_over_plan": c / p,
            "setup_s": t1 - t0}


def disturbances(name: str, seeds: int, n: int, limit: float) -> dict:
    from utamp.run import execute
    scene = load_scene(scene_path(name))
    sol = solve_scene(scene)
    runs = []
    for seed in range(seeds):
        t = time.perf_counter()
        rep = execute(scene, sol, disturb=n, seed=seed, time_limit=limit)
        wall = time.perf_counter() - t
        f = rep.failure
        kind = "ok" if rep.ok else (f"replan {rep.replans[-1].status}" if f.check == "replan"
                                    else f.check)
        runs.append({"seed": seed, "outcome": kind, "goal_reached": rep.goal_reached,
                     "disturbances": len(rep.disturbances),
                     "replan_s": [r.seconds for r in rep.replans],
                     "replan_lengths": [r.length for r in rep.replans],
                     "kept_previous": sum(r.source != "search" for r in rep.replans),
                     "hand_full": sum(bool(d.holding) for d in rep.disturbances),
                     "failure": str(f) if f else "", "wall_s": wall})
        print(f"  {name} seed {seed}: {kind} ({len(rep.disturbances)} disturbances, "
              f"{wall:.2f}s)", file=sys.stderr, flush=True)
    return {"task": name, "runs": runs}


def report(data: dict) -> str:
    sp, di = data["speed"], data["disturb"]
    n, seeds = data["disturb_n"], data["seeds"]
    lines = [BEGIN, "## Simulator", "",
             "From `python3 bench/run_sim.py` (" + data["when"] + "; "
             f"{data['repeats']} interleaved repeats, medians). Checking = `utamp.run.execute`"
             ": every sample at 4 mm steps, grasps, placements, falls, processes, the goal "
             "perceived again. Planning = `solve_scene`: perception, PDDL, plan, motion "
             "parameters.", "",
             "| task | plan | TAMP actions | samples checked | planning | checking | "
             "checking ÷ planning | samples/s | first check in the process |",
             "|---|---|---|---|---|---|---|---|---|"]
    for r in sp:
        lines.append(f"| {r['task']} | {r['plan_length']} | {r['actions']} | "
                     f"{r['samples']:,} | {r['plan_s']:.3f} s | {r['check_s']:.3f} s | "
                     f"{r['check_over_plan']:.2f} | {r['samples_per_s']:,.0f} | "
                     f"{r['first_check_s']:.3f} s |")
    met = all(r["check_over_plan"] < 1 for r in sp)
    lines += ["", f"Target (checking a whole paper task takes less time than planning it): "
              f"{'met' if met else 'not met'} on this run.", "",
              f"### Disturbances: `--disturb {n}` over {seeds} seeds", "",
              "Each disturbance pushes an object not in the hand (shift ≤ 5 cm, yaw ≤ 30°) "
              "after a release (the hand empty) or a grasp (the hand holding an object); the "
              "scene is perceived again and a plan made to the same goal atoms, from the "
              "grasp when the hand is full (search limit 10 s).", "",
              "| task | goal reached | outcomes | disturbances (the hand full) | replans: "
              "median / max time | kept the previous plan |", "|---|---|---|---|---|---|"]
    for d in di:
        runs = d["runs"]
        ok = sum(r["goal_reached"] for r in runs)
        outcomes = Counter(r["outcome"] for r in runs)
        times = [t for r in runs for t in r["replan_s"]]
        lines.append(f"| {d['task']} | {ok} / {len(runs)} | "
                     + ", ".join(f"{k}: {v}" for k, v in sorted(outcomes.items())) + " | "
                     f"{sum(r['disturbances'] for r in runs)} "
                     f"({sum(r.get('hand_full', 0) for r in runs)}) | "
                     + (f"{statistics.median(times):.3f} s / {max(times):.3f} s" if times
                        else "—") + f" | {sum(r['kept_previous'] for r in runs)} |")
    lines.append("")
    for d in di:
        runs = d["runs"]
        proved = sum(r["outcome"] == "replan unsolvable" for r in runs)
        ok = sum(r["goal_reached"] for r in runs)
        lines.append(f"- {d['task']}: {ok} of the {len(runs) - proved} runs not proved "
                     f"unsolvable after a push reach the goal (target: all).")
    lines += ["", "How pushes are perceived (docs/sim.md, \"Disturbances\"): resting contact "
              "is mutual (a yawed object on a glass is still on it); an object pushed "
              "partly over a support set into the table rests on it by footprint, askew, "
              "and blocks it; an object pushed into a hand-room cell can be picked from it.",
              "",
              "Runs that did not reach the goal:", ""]
    for d in di:
        for r in d["runs"]:
            if not r["goal_reached"]:
                lines.append(f"- {d['task']} seed {r['seed']}: {r['failure']}")
    lines += ["", END]
    return "\n".join(lines) + "\n"


def splice(path: Path, section: str) -> None:
    """Put ``section`` into docs/benchmarks.md, replacing an earlier one."""
    text = path.read_text() if path.exists() else ""
    if BEGIN in text and END in text:
        a, b = text.index(BEGIN), text.index(END) + len(END)
        text = text[:a] + section.rstrip("\n") + text[b:]
    else:
        text = text.rstrip("\n") + "\n\n" + section
    path.write_text(text)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--seeds", type=int, default=20)
    ap.add_argument("--disturb", type=int, default=3)
    ap.add_argument("--replan-limit", type=float, default=10.0)
    ap.add_argument("--out", default=str(ROOT / "docs" / "benchmarks-sim.md"))
    ap.add_argument("--report-only", action="store_true",
                    help="rewrite the tables from the .json of an earlier run")
    args = ap.parse_args()
    out = Path(args.out)
    if args.report_only:
        data = json.loads(out.with_suffix(".json").read_text())
    else:
        warm_up()
        data = {"when": time.strftime("%Y-%m-%d"), "repeats": args.repeats,
                "seeds": args.seeds, "disturb_n": args.disturb,
                "speed": [speed(t, args.repeats) for t in TASKS],
                "disturb": [disturbances(t, args.seeds, args.disturb, args.replan_limit)
                            for t in TASKS]}
        out.with_suffix(".json").write_text(json.dumps(data, indent=1))
    section = report(data)
    out.write_text("# Simulator benchmarks\n\n" + section.replace(BEGIN + "\n", "")
                   .replace(END + "\n", ""))
    splice(ROOT / "docs" / "benchmarks.md", section)
    print(section)


if __name__ == "__main__":
    main()
