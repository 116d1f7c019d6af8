"""The TAMP benchmark problems (utamp.scene.benchmarks): U-TAMP against Fast Downward on the
same PDDL, and against the constraint-agnostic baseline (utamp.baselines.agnostic).

    python3 bench/run_tamp.py [--repeats 5] [--sizes ref|all] [--no-pictures]
        -> docs/benchmarks-tamp.json, the tables of docs/benchmarks-tamp.md (between its
           markers), and docs/img/tamp-NAME.png (start and end, from above)

For each problem and size, in one warm process and interleaved: utamp's ``solve_scene``
(perception, PDDL, parse, ground, search, TAMP actions and trajectories), utamp's planning
alone (parse, ground, search of the exported PDDL) and FD's whole process on that PDDL
(lazy GBFS, h_FF, preferred operators: the same search); medians. Every plan is checked by
VAL, and utamp's is executed in the simulator (``utamp.run.execute``). The agnostic
baseline (``solve_scene(method="agnostic")``, 120 s limit) runs interleaved with them; its
plans are executed in the simulator too. Problems with random layouts (sort-clutter,
blocks-world) are also run over ``--seeds`` layouts with both methods.
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent
sys.path.insert(0, str(HERE))

from utamp.baselines.agnostic import solve_agnostic  # noqa: E402
from utamp.bench import contenders as C  # noqa: E402
from utamp.execution import plan_solution, solve_scene  # noqa: E402
from utamp.run import execute  # noqa: E402
from utamp.scene import open_scene  # noqa: E402
from utamp.scene.benchmarks import BENCHMARKS  # noqa: E402
from utamp.search import solve  # noqa: E402
from utamp.search.lazy_search import warm_up  # noqa: E402

ALL_SIZES = {"hanoi": [3, 4, 5, 6, 7], "blocks-world": [4, 6, 8, 10],
             "sort-clutter": [1, 3, 5, 7], "non-monotonic": [1, 3, 5], "kitchen": [1, 2, 3]}
BEGIN, END = "<!-- tamp:begin -->", "<!-- tamp:end -->"
AGNOSTIC_LIMIT = 120.0
SEEDED = ["blocks-world:8", "sort-clutter:5", "kitchen:2"]   # support, container, hybrid


def measure(spec: str, repeats: int, fd_limit: float) -> dict:
    scene = open_scene(spec)
    sol = solve_scene(scene)
    row = {"problem": spec, "mode": scene.task.mode, "status": sol.status}
    if not sol.solved:
        return row
    report = execute(scene, sol)
    full, plan_only, fdr, fd, agn = [], [], [], [], []
    agn_sol = None
    with tempfile.TemporaryDirectory() as tmp:
        d, p = Path(tmp) / "domain.pddl", Path(tmp) / "problem.pddl"
        d.write_text(sol.task.domain)
        p.write_text(sol.task.problem)
        for _ in range(repeats):
            t0 = time.perf_counter()
            solve_scene(scene)
            full.append(time.perf_counter() - t0)
            t0 = time.perf_counter()
            res = solve(d, p, encoding=sol.stats.get("encoding", "strips"))
            plan_only.append(time.perf_counter() - t0)
            t0 = time.perf_counter()
            res_fdr = solve(d, p, encoding="fdr")
            fdr.append(time.perf_counter() - t0)
            f = C.run_fd(str(d), str(p), fd_limit)
            fd.append(f["wall_s"])
            if not agn or agn[-1] < 5.0:         # a slow baseline is timed once
                t0 = time.perf_counter()
                agn_sol = solve_agnostic(scene, time_limit=AGNOSTIC_LIMIT)
                agn.append(time.perf_counter() - t0)
        valid = C.val_check(str(d), str(p), res.plan)
        fdr_valid = res_fdr.solved and C.val_check(str(d), str(p), res_fdr.plan)
        fd_valid = f["status"] == "solved" and C.val_check(str(d), str(p), f["plan"])
    fdr_sim = fdr_valid and execute(scene, plan_solution(scene, sol.task, res_fdr.steps)).ok
    row.update(agn_status=agn_sol.status, agn_s=statistics.median(agn),
               agn_length=len(agn_sol.steps),
               agn_sim=agn_sol.solved and execute(scene, agn_sol).ok,
               agn_rounds=agn_sol.stats["rounds"], agn_candidates=agn_sol.stats["candidates"],
               agn_learned=agn_sol.stats["learned"])
    row.update(length=len(sol.plan), valid=valid, sim=report.ok,
               sim_detail="" if report.ok else str(report.failure),
               ground=res.stats["ground_actions"], expanded=res.stats["expanded"],
               full_s=statistics.median(full), plan_s=statistics.median(plan_only),
               fdr_s=statistics.median(fdr), fdr_length=len(res_fdr.plan),
               fdr_valid=fdr_valid, fdr_sim=fdr_sim,
               fdr_expanded=res_fdr.stats.get("expanded"),
               fd_s=statistics.median(fd), fd_status=f["status"], fd_length=len(f["plan"]),
               fd_valid=fd_valid, fd_ground=f.get("ground_actions"),
               fd_expanded=f.get("expanded"))
    print(f"  {spec}: {row['length']} steps, utamp {row['full_s']:.3f} s "
          f"(plan {row['plan_s']:.3f} s), FD {row['fd_s']:.3f} s, simulator "
          f"{'ok' if report.ok else 'FAILED'}", file=sys.stderr, flush=True)
    return row


def table(rows: list[dict]) -> list[str]:
    L = ["| problem | mode | plan steps utamp / fdr / FD | simulator utamp / fdr | ground "
         "actions utamp / FD | expanded utamp / fdr / FD | utamp scene s | utamp plan s | "
         "fdr plan s | FD s | FD ÷ utamp plan | FD ÷ fdr plan |",
         "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        if r["status"] != "solved":
            L.append(f"| {r['problem']} | {r['mode']} | {r['status']} | | | | | | | | | |")
            continue
        L.append(f"| {r['problem']} | {r['mode']} | {r['length']}"
                 f"{'' if r['valid'] else ' INVALID'} / {r['fdr_length']}"
                 f"{'' if r['fdr_valid'] else ' INVALID'} / {r['fd_length']}"
                 f"{'' if r['fd_valid'] else ' ' + r['fd_status']} | "
                 f"{'ok' if r['sim'] else 'FAILED'} / {'ok' if r['fdr_sim'] else 'FAILED'} | "
                 f"{r['ground']:,} / {r['fd_ground'] or 0:,} | {r['expanded']:,} / "
                 f"{r['fdr_expanded'] or 0:,} / {r['fd_expanded'] or 0:,} | "
                 f"{r['full_s']:.3f} | {r['plan_s']:.3f} | {r['fdr_s']:.3f} | "
                 f"{r['fd_s']:.3f} | {r['fd_s'] / r['plan_s']:.1f}× | "
                 f"{r['fd_s'] / r['fdr_s']:.1f}× |")
    return L


def comparison(rows: list[dict]) -> list[str]:
    L = ["| problem | U-TAMP s (scene) | agnostic s | agnostic ÷ U-TAMP | plan steps U-TAMP / "
         "agnostic | simulator U-TAMP / agnostic | agnostic rounds / candidates / learned |",
         "|---|---|---|---|---|---|---|"]
    for r in rows:
        if r["status"] != "solved":
            continue
        ok = r["agn_status"] == "solved"
        L.append(f"| {r['problem']} | {r['full_s']:.3f} | {r['agn_s']:.3f}"
                 f"{'' if ok else ' (' + r['agn_status'] + ')'} | "
                 f"{r['agn_s'] / r['full_s']:.1f}× | {r['length']} / "
                 f"{r['agn_length'] if ok else '—'} | {'ok' if r['sim'] else 'FAILED'} / "
                 f"{('ok' if r['agn_sim'] else 'FAILED') if ok else '—'} | "
                 f"{r['agn_rounds']} / {r['agn_candidates']} / {r['agn_learned']} |")
    return L


def seeded(specs: list[str], seeds: int) -> list[dict]:
    """Both methods over ``seeds`` random layouts of each problem."""
    out = []
    for spec in specs:
        for k in range(seeds):
            scene = open_scene(f"{spec}:{k}")
            t0 = time.perf_counter()
            u = solve_scene(scene)
            tu = time.perf_counter() - t0
            t0 = time.perf_counter()
            a = solve_agnostic(scene, time_limit=AGNOSTIC_LIMIT)
            ta = time.perf_counter() - t0
            out.append({"problem": spec, "seed": k, "utamp_s": tu, "agn_s": ta,
                        "utamp_ok": u.solved and execute(scene, u).ok,
                        "agn_ok": a.solved and execute(scene, a).ok,
                        "utamp_length": len(u.steps), "agn_length": len(a.steps)})
            print(f"  {spec}:{k}: U-TAMP {tu:.3f} s, agnostic {ta:.3f} s", file=sys.stderr,
                  flush=True)
    return out


def seeded_table(runs: list[dict]) -> list[str]:
    L = ["| problem | layouts | U-TAMP: verified / median s | agnostic: verified / median s "
         "| agnostic ÷ U-TAMP, median |", "|---|---|---|---|---|"]
    for spec in dict.fromkeys(r["problem"] for r in runs):
        rs = [r for r in runs if r["problem"] == spec]
        L.append(f"| {spec} | {len(rs)} | {sum(r['utamp_ok'] for r in rs)} / "
                 f"{statistics.median(r['utamp_s'] for r in rs):.3f} | "
                 f"{sum(r['agn_ok'] for r in rs)} / "
                 f"{statistics.median(r['agn_s'] for r in rs):.3f} | "
                 f"{statistics.median(r['agn_s'] / r['utamp_s'] for r in rs):.1f}× |")
    return L


def hanoi_gap(rows: list[dict]) -> list[str]:
    out = []
    for r in rows:
        name, _, size = r["problem"].partition(":")
        if name == "hanoi" and r["status"] == "solved":
            n = int(size or BENCHMARKS["hanoi"].default)
            moves = r["length"] // 2                 # a move is a Pick and a Place
            out.append(f"{n} discs: {moves} moves, optimum {2 ** n - 1}"
                       + ("" if moves == 2 ** n - 1 else f" (gap {moves - 2 ** n + 1})"))
    return out


def claim(rows: list[dict]) -> str:
    """The paper's claim against what was measured: the geometric mean of the ratios."""
    ratios = [r["agn_s"] / r["full_s"] for r in rows
              if r["status"] == "solved" and r["agn_status"] == "solved"]
    if not ratios:
        return "- No problem was solved by both methods."
    gm = float(np.exp(np.mean(np.log(ratios))))
    return (f"- The agnostic baseline took {gm:.1f}× as long as U-TAMP (geometric mean over "
            f"the {len(ratios)} problems both solved; {min(ratios):.1f}× to "
            f"{max(ratios):.1f}×). The paper reports about two orders of magnitude against "
            "FFRob (135 s against 0.31 s on Task 1, 44 s against 0.94 s on Task 2)"
            + ("; the ratio measured here is smaller." if gm < 50 else "."))


def pictures(specs: list[str]) -> None:
    from utamp.sim import render
    (ROOT / "docs" / "img").mkdir(exist_ok=True)
    for spec in specs:
        scene = open_scene(spec)
        sol = solve_scene(scene)
        if sol.solved:
            out = ROOT / "docs" / "img" / f"tamp-{spec.split(':')[0]}.png"
            render.draw_png(scene, execute(scene, sol), str(out))
            print(f"wrote {out}", file=sys.stderr)


def splice(path: Path, section: str) -> None:
    text = path.read_text()
    a, b = text.index(BEGIN), text.index(END) + len(END)
    path.write_text(text[:a] + section + text[b:])


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--sizes", choices=["ref", "all"], default="all")
    ap.add_argument("--fd-limit", type=float, default=300.0)
    ap.add_argument("--no-pictures", action="store_true")
    ap.add_argument("--seeds", type=int, default=10)
    args = ap.parse_args()
    warm_up()
    hand = {n: b for n, b in BENCHMARKS.items() if not b.panda}   # run_arm_scenes: -panda
    specs = [f"{n}:{s}" for n in hand for s in
             (ALL_SIZES[n] if args.sizes == "all" else [hand[n].default])]
    specs += ["green-blocks", "dinner-for-two"]
    solve_agnostic(open_scene("stack"))          # the baseline's code warm too
    rows = [measure(s, args.repeats, args.fd_limit) for s in specs]
    runs = seeded(SEEDED, args.seeds)
    data = {"when": time.strftime("%Y-%m-%d"), "repeats": args.repeats, "rows": rows,
            "seeded": runs}
    (ROOT / "docs" / "benchmarks-tamp.json").write_text(json.dumps(data, indent=1) + "\n")
    ref = {f"{n}:{b.default}" for n, b in hand.items()}
    ref_rows = [r for r in rows if r["problem"] in ref and r["status"] == "solved"]
    fast = [r for r in ref_rows if r["full_s"] <= 1.0]
    x20 = [r for r in ref_rows if r["fd_s"] / r["plan_s"] >= 20]
    x20f = [r for r in ref_rows if r["fd_s"] / r["fdr_s"] >= 20]
    lines = [BEGIN, "", f"Measured {data['when']} by `python3 bench/run_tamp.py` "
             f"({args.repeats} interleaved repeats, medians; numba warm).", "",
             *table(rows), "",
             f"- Reference sizes solved and executed `ok` in the simulator: "
             f"{sum(r['sim'] for r in ref_rows)} of {len(ref)}.",
             f"- At most 1 s in-process (scene to trajectories, warm): {len(fast)} of "
             f"{len(ref_rows)} ("
             + (", ".join(r["problem"] for r in ref_rows if r not in fast) or "none")
             + " over).",
             f"- At least 20× faster than FD on the same PDDL (planning alone): {len(x20)} "
             f"of {len(ref_rows)} with the scene pipeline's STRIPS encoding, {len(x20f)} of "
             f"{len(ref_rows)} with the finite-domain one (the last two columns).",
             "- Towers of Hanoi, plan length against the optimum: "
             + "; ".join(hanoi_gap(rows)) + ".", "",
             "### U-TAMP against the constraint-agnostic baseline", "",
             *comparison(rows), "", f"Random layouts, {args.seeds} seeds each "
             f"(`NAME:SIZE:SEED`), both methods, every plan executed in the simulator:", "",
             *seeded_table(runs), "", claim(rows), "", END]
    splice(ROOT / "docs" / "benchmarks-tamp.md", "\n".join(lines))
    print("\n".join(lines))
    if not args.no_pictures:
        pictures([f"{n}:{b.default}" for n, b in hand.items()])


if __name__ == "__main__":
    main()
