"""What the arm costs in ``utamp simulate`` on the paper's tasks laid out for the Panda.

    python3 bench/run_arm.py [--repeats 7] [--ik 2000] -> docs/arm-measured.md, .json

In one process, interleaved per repeat: ``solve_scene`` (perceive, plan, motion
parameters), ``execute`` with the arm (its IK, routes and collision queries, and every
check of the floating hand along the arm's path) and ``execute`` without it (the floating
hand on the plan's own trajectories). Medians; the first ``execute`` with the arm in the
process is reported apart (numba's cache load, pybullet's URDF load). The target (issue 14):
the arm adds at most the planning time again, (arm - no arm) / plan <= 1.

``--ik N``: inverse kinematics on N random reachable poses (a configuration drawn uniformly
within the joint limits, kept where the hand is at least 10 cm above the floor; its hand
pose is the target), solved by utamp's IK (``Panda.ik``: seed, ready pose, 64 restarts) and
by pybullet's ``calculateInverseKinematics`` from the ready pose: misses at 1 mm and 1
degree, and the median time of each per pose.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import platform
import statistics
import sys
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent
sys.path.insert(0, str(ROOT))

from utamp.execution import solve_scene  # noqa: E402
from utamp.run import execute  # noqa: E402
from utamp.scene import load_scene, scene_path  # noqa: E402

TASKS = ["green-blocks-panda", "dinner-for-two-panda"]


def measure(name: str, repeats: int) -> dict:
    scene = load_scene(scene_path(name))
    paper = dataclasses.replace(scene, task=dataclasses.replace(scene.task, kin="paper"))
    t = time.perf_counter()
    sol = solve_scene(scene)
    first_plan_s = time.perf_counter() - t
    first_facts_s = sol.stats.get("arm_facts_s")
    t = time.perf_counter()
    first = execute(scene, sol)
    first_s = time.perf_counter() - t
    plan, arm, bare, plan_paper = [], [], [], []
    for _ in range(repeats):
        t = time.perf_counter()
        sol = solve_scene(scene)
        plan.append(time.perf_counter() - t)
        t = time.perf_counter()
        solve_scene(paper)
        plan_paper.append(time.perf_counter() - t)
        t = time.perf_counter()
        r = execute(scene, sol)
        arm.append(time.perf_counter() - t)
        assert r.ok, f"{name}: {r.failure}"
        t = time.perf_counter()
        b = execute(scene, sol, arm=False)
        bare.append(time.perf_counter() - t)
        assert b.ok
    p, a, n, pp = (statistics.median(x) for x in (plan, arm, bare, plan_paper))
    return {"task": name, "kin": sol.task.kin, "plan_paper_s": pp, "plan_over_paper": p / pp,
            "first_plan_s": first_plan_s, "arm_facts_s": first_facts_s,
            "arm_ms_per_sample": 1e3 * (r.arm["ik_s"] + r.arm["collision_s"]) /
            max(1, r.arm["samples"]),
            "plan_length": len(sol.plan), "motions": len(r.joint_paths),
            "plan_s": p, "check_arm_s": a, "check_no_arm_s": n, "first_check_arm_s": first_s,
            "first_ok": first.ok, "samples_arm": r.samples, "samples_no_arm": b.samples,
            "ik_s": r.arm["ik_s"], "collision_s": r.arm["collision_s"],
            "collision_queries": r.arm["collision_queries"], "detours": r.arm["detours"],
            "arm_replans": len(r.arm_replans), "check_over_plan": a / p,
            "arm_over_plan": (a - n) / p}


def measure_ik(n: int, seed: int = 0) -> dict:
    import numpy as np

    from utamp.arm.panda import (
        ANGLE_TOL,
        HAND_TO_TARGET,
        POSITION_TOL,
        REST,
        Panda,
        _quat_xyzw,
        angle_between,
    )
    arm = Panda(np.array([0.0, 0.0, 0.0]), yaw=0.0)
    rng = np.random.default_rng(seed)
    pb = arm.pb
    ours, theirs, miss_ours, miss_theirs, poses = [], [], 0, 0, 0
    arm.ik(arm.hand_pose(REST))                        # compiled kernels loaded, outside
    while poses < n:
        q = rng.uniform(arm.lower, arm.upper)
        target = arm.hand_pose(q)
        if target.position[2] < 0.1:
            continue
        poses += 1
        t = time.perf_counter()
        res = arm.ik(target)
        ours.append(time.perf_counter() - t)
        miss_ours += not res.reached
        goal = target @ HAND_TO_TARGET                  # pybullet solves for its tool link
        arm.set_q(REST)
        t = time.perf_counter()
        sol = pb.calculateInverseKinematics(
            arm.robot, arm.target, goal.position.tolist(), _quat_xyzw(goal.rotation),
            lowerLimits=arm.lower.tolist(), upperLimits=arm.upper.tolist(),
            jointRanges=(arm.upper - arm.lower).tolist(), restPoses=REST.tolist(),
            maxNumIterations=200, residualThreshold=1e-6, physicsClientId=arm.client)
        theirs.append(time.perf_counter() - t)
        qb = np.clip(np.array(sol[:len(REST)]), arm.lower, arm.upper)
        got = arm.hand_pose(qb)
        miss_theirs += not (np.linalg.norm(got.position - target.position) <= POSITION_TOL and
                            angle_between(got.rotation, target.rotation) <= ANGLE_TOL)
    arm.close()
    return {"poses": n, "seed": seed, "utamp_misses": miss_ours,
            "pybullet_misses": miss_theirs, "utamp_ms": 1e3 * statistics.median(ours),
            "pybullet_ms": 1e3 * statistics.median(theirs)}


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--repeats", type=int, default=7)
    ap.add_argument("--ik", type=int, default=2000, metavar="N",
                    help="random reachable poses for the IK measurement (0: none)")
    ap.add_argument("--out", type=Path, default=ROOT / "docs")
    args = ap.parse_args()
    rows = [measure(n, args.repeats) for n in TASKS]
    ik = measure_ik(args.ik) if args.ik > 0 else None
    data = {"command": "python3 bench/run_arm.py " + " ".join(sys.argv[1:]),
            "machine": f"{platform.machine()}, Python {platform.python_version()}",
            "repeats": args.repeats, "rows": rows, "ik": ik}
    (args.out / "arm-measured.json").write_text(json.dumps(data, indent=1) + "\n")
    lines = ["# The arm's cost in `utamp simulate`", "",
             f"Generated by `{data['command']}` on {data['machine']}; medians of "
             f"{args.repeats} interleaved repeats (bench/run_arm.py says how).", "",
             "| task | plan | motions | planning s | check with arm s | without s | "
             "(with - without) / planning | with / planning | IK s | collision s | "
             "queries | detours | first run with arm s |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        lines.append(f"| {r['task']} | {r['plan_length']} | {r['motions']} | "
                     f"{r['plan_s']:.3f} | {r['check_arm_s']:.3f} | {r['check_no_arm_s']:.3f} "
                     f"| {r['arm_over_plan']:.2f} | {r['check_over_plan']:.2f} | "
                     f"{r['ik_s']:.3f} | {r['collision_s']:.3f} | {r['collision_queries']} | "
                     f"{r['detours']} | {r['first_check_arm_s']:.2f} |")
    lines += ["", "## Planning with the arm test against the paper's", "",
              "The same scene planned with `kin = \"arm\"` (the default with an arm: the arm's "
              "feasibility facts, computed once a process and kept) and with `kin = \"paper\"`, "
              "interleaved; the first planning of the process (the facts computed) apart.", "",
              "| task | arm test s | paper's s | arm ÷ paper | first planning s (facts s) | "
              "IK + arm collision ms a sample |", "|---|---|---|---|---|---|"]
    for r in rows:
        lines.append(f"| {r['task']} | {r['plan_s']:.3f} | {r['plan_paper_s']:.3f} | "
                     f"{r['plan_over_paper']:.2f} | {r['first_plan_s']:.3f} "
                     f"({r['arm_facts_s'] or 0:.3f}) | {r['arm_ms_per_sample']:.3f} |")
    if ik is not None:
        lines += ["", "## Inverse kinematics on random reachable poses", "",
                  f"{ik['poses']} poses (seed {ik['seed']}; bench/run_arm.py says how they "
                  "are drawn), a pose reached within 1 mm and 1 degree:", "",
                  "| solver | misses | median time a pose |", "|---|---|---|",
                  f"| utamp (`Panda.ik`, numba, 64 restarts) | {ik['utamp_misses']} | "
                  f"{ik['utamp_ms']:.2f} ms |",
                  f"| pybullet `calculateInverseKinematics` (from the ready pose, 200 "
                  f"iterations) | {ik['pybullet_misses']} | {ik['pybullet_ms']:.2f} ms |"]
    (args.out / "arm-measured.md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
