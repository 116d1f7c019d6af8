"""Random tabletop tasks with the default arm: do plans execute as they stand?

    python3 bench/run_arm_tasks.py [--tasks 100] [--seed 0] [--limit 60] [--robot xarm6]
        -> docs/arm-tasks.md, docs/arm-tasks.json (docs/arm-tasks-xarm6.* with --robot)

Each task is ``tests/scene_gen.random_stack_scene(seed)`` (its docstring states the
distribution: 3-7 cubes of 4-6 cm within a fixed Panda's reach, no ``[robot]`` section,
default grasps and placements, a tower of 2-3 as the goal; ``--robot`` names another arm
in a ``[robot]`` section). Each is planned and executed
twice, interleaved: with the arm test (``kin = "arm"``, the default with an arm: the arm's
feasibility as static facts) and with the paper's Kin test (``kin = "paper"``, the arm
refusing at execution and the closed loop planning around it). Counted: tasks executed
with zero arm replans, tasks reaching the goal, tasks refused before planning with a
reason, the arm replans, the time of the arm facts and of planning (medians).
"""

from __future__ import annotations

import argparse
import json
import platform
import statistics
import sys
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent
sys.path.insert(0, str(ROOT))

from tests.scene_gen import random_stack_scene  # noqa: E402
from utamp.execution import solve_scene  # noqa: E402
from utamp.run import execute  # noqa: E402
from utamp.scene import load_scene  # noqa: E402


def one(seed: int, kin: str, limit: float, robot: str | None = None) -> dict:
    scene = load_scene(random_stack_scene(
        seed, kin=kin, robot=None if robot is None else f'model = "{robot}"'))
    return {"seed": seed, "kin": kin, **plan_and_execute(scene, limit)}


def plan_and_execute(scene, limit: float, run: bool = True) -> dict:
    """One scene planned (timed) and, when solved and ``run``, executed with its arm: the
    row's data (bench/run_arm_scenes.py, run_defaults.py and run_agenda.py take it too)."""
    t0 = time.perf_counter()
    sol = solve_scene(scene, time_limit=limit)
    plan_s = time.perf_counter() - t0
    row = {"objects": sum(i.kind == "object" for i in scene.items),
           "status": sol.status, "plan_s": plan_s, "plan_length": len(sol.steps),
           "search_s": sol.stats.get("search_s"), "arm_facts": sol.stats.get("arm_facts"),
           "arm_facts_s": sol.stats.get("arm_facts_s"),
           "ground_actions": sol.stats.get("ground_actions"),
           "expanded": sol.stats.get("expanded"),
           "agenda_stages": sol.stats.get("agenda_stages"),
           "reductions": list(sol.task.symmetry),
           "reason": sol.stats.get("reason", "")}
    if not (sol.solved and run):
        return row
    r = execute(scene, sol, time_limit=limit)
    row.update(ok=r.ok, goal=r.goal_reached, replans=len(r.arm_replans),
               checks=[x.check for x in r.arm_replans],
               failure=str(r.failure) if r.failure else "")
    return row


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--tasks", type=int, default=100)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--limit", type=float, default=60.0)
    ap.add_argument("--out", type=Path, default=ROOT / "docs")
    ap.add_argument("--robot", default=None, help="an arm of utamp/scene/robots/ (default: "
                    "no [robot] section, the Panda)")
    args = ap.parse_args()
    one(10_000, "arm", args.limit, args.robot)        # kernels and caches warm, untimed
    rows = []
    for k in range(args.tasks):
        for kin in ("arm", "paper"):
            rows.append(one(args.seed + k, kin, args.limit, args.robot))
            r = rows[-1]
            print(f"task {k + 1}/{args.tasks} {kin}: {r['status']} replans "
                  f"{r.get('replans', '-')} goal {r.get('goal', '-')} plan {r['plan_s']:.2f}s",
                  file=sys.stderr, flush=True)
    summary = {}
    for kin in ("arm", "paper"):
        rs = [r for r in rows if r["kin"] == kin]
        solved = [r for r in rs if r["status"] == "solved"]
        summary[kin] = {
            "tasks": len(rs), "solved": len(solved),
            "zero_replans": sum(r.get("replans") == 0 and r.get("ok") for r in solved),
            "goal": sum(bool(r.get("goal")) for r in solved),
            "refused": sum(r["status"] == "unsolvable" and "arm cannot" in r["reason"]
                           for r in rs),
            "other": [f"{r['seed']}: {r['status']} {r['reason'] or r.get('failure', '')}"
                      for r in rs if not r.get("goal") and "arm cannot" not in r["reason"]],
            "replans": sum(r.get("replans", 0) for r in solved),
            "plan_s_median": statistics.median(r["plan_s"] for r in rs),
            "arm_facts_s_median": (statistics.median(r["arm_facts_s"] for r in rs
                                                     if r["arm_facts_s"] is not None)
                                   if kin == "arm" else None),
            "arm_facts_s_max": (max(r["arm_facts_s"] for r in rs
                                    if r["arm_facts_s"] is not None)
                                if kin == "arm" else None)}
    data = {"command": "python3 bench/run_arm_tasks.py " + " ".join(sys.argv[1:]),
            "machine": f"{platform.machine()}, Python {platform.python_version()}",
            "date": time.strftime("%Y-%m-%d"), "summary": summary, "rows": rows}
    stem = "arm-tasks" + (f"-{args.robot}" if args.robot else "")
    data["robot"] = args.robot or "panda (no [robot] section)"
    (args.out / f"{stem}.json").write_text(json.dumps(data, indent=1, default=str) + "\n")
    a, p = summary["arm"], summary["paper"]
    lines = ["# Random tasks with the default arm" if not args.robot else
             f"# Random tasks with the {args.robot}", "",
             f"Generated by `{data['command']}` on {data['date']} ({data['machine']}). "
             "bench/run_arm_tasks.py says how; tests/scene_gen.py states the distribution.",
             "", "| kinematic test | tasks | solved | executed with 0 arm replans | goal "
             "reached | refused before planning | arm replans | planning s (median) | "
             "arm facts s (median, max) |", "|---|---|---|---|---|---|---|---|---|"]
    for name, s in (("arm (the default)", a), ("paper", p)):
        facts = (f"{s['arm_facts_s_median']:.2f}, {s['arm_facts_s_max']:.2f}"
                 if s["arm_facts_s_median"] is not None else "—")
        lines.append(f"| {name} | {s['tasks']} | {s['solved']} | {s['zero_replans']} | "
                     f"{s['goal']} | {s['refused']} | {s['replans']} | "
                     f"{s['plan_s_median']:.2f} | {facts} |")
    for name, s in (("arm", a), ("paper", p)):
        if s["other"]:
            lines += ["", f"Not reaching the goal and not refused ({name}):", ""]
            lines += [f"- {x}" for x in s["other"]]
    (args.out / f"{stem}.md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
