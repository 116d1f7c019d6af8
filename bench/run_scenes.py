"""The shipped U-TAMP scenes: utamp in-process against Fast Downward on the exported PDDL.

    python3 bench/run_scenes.py [--repeats 5]        -> docs/benchmarks-scenes.md

For each scene: utamp's ``solve_scene`` (perception + PDDL + parse + ground + search +
motion parameters) and its planning part alone (parse + ground + search on the same PDDL),
in a warm process, against FD's whole process on the PDDL ``utamp export-pddl`` writes;
interleaved, medians, every plan checked by VAL.
"""

from __future__ import annotations

import argparse
import statistics
import sys
import tempfile
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent
sys.path.insert(0, str(HERE))

from utamp.bench import contenders as C  # noqa: E402
from utamp.execution import solve_scene  # noqa: E402
from utamp.scene import load_scene, scene_path, shipped_scenes  # noqa: E402
from utamp.search import solve  # noqa: E402
from utamp.search.lazy_search import warm_up  # noqa: E402

PAPER = {"green-blocks": (46, 0.31), "dinner-for-two": (57, 0.94)}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--repeats", type=int, default=5)
    args = ap.parse_args()
    warm_up()
    rows = []
    for name in shipped_scenes():
        scene = load_scene(scene_path(name))
        sol = solve_scene(scene)
        with tempfile.TemporaryDirectory() as tmp:
            d, p = Path(tmp) / "domain.pddl", Path(tmp) / "problem.pddl"
            d.write_text(sol.task.domain)
            p.write_text(sol.task.problem)
            full, plan_only, fd = [], [], []
            for _ in range(args.repeats):
                t0 = time.perf_counter()
                solve_scene(scene)
                full.append(time.perf_counter() - t0)
                t0 = time.perf_counter()
                res = solve(d, p)
                plan_only.append(time.perf_counter() - t0)
                f = C.run_fd(str(d), str(p), 600)
                fd.append(f["wall_s"])
            ok = C.val_check(str(d), str(p), res.plan)
            fd_ok = f["status"] == "solved" and C.val_check(str(d), str(p), f["plan"])
        row = dict(scene=name, mode=scene.task.mode, length=len(res.plan), valid=ok,
                   ground=res.stats["ground_actions"], expanded=res.stats["expanded"],
                   full=statistics.median(full), plan=statistics.median(plan_only),
                   fd=statistics.median(fd), fd_len=len(f["plan"]), fd_valid=fd_ok,
                   fd_ground=f.get("ground_actions"), fd_expanded=f.get("expanded"))
        rows.append(row)
        print(row, file=sys.stderr, flush=True)
    L = ["# Benchmarks: shipped scenes", "",
         "Regenerate with `python3 bench/run_scenes.py`. Medians of "
         f"{args.repeats} interleaved runs on {time.strftime('%Y-%m-%d')}; plans checked by "
         "VAL. *utamp scene* = `solve_scene` (perception, PDDL, parse, ground, search, TAMP "
         "actions and trajectories); *utamp plan* = parse + ground + search of the exported "
         "PDDL; *FD* = Fast Downward's whole process on the same PDDL.", "",
         "| scene | mode | plan length (utamp / FD / paper) | ground actions utamp / FD | "
         "expanded utamp / FD | utamp scene s | utamp plan s | FD s | FD ÷ utamp plan | "
         "paper s |", "|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        paper = PAPER.get(r["scene"])
        L.append(f"| {r['scene']} | {r['mode']} | {r['length']}{'' if r['valid'] else ' INVALID'}"
                 f" / {r['fd_len']}{'' if r['fd_valid'] else ' INVALID'} / "
                 f"{paper[0] if paper else '—'} | {r['ground']:,} / {r['fd_ground']:,} | "
                 f"{r['expanded']:,} / {r['fd_expanded']:,} | {r['full']:.3f} | "
                 f"{r['plan']:.3f} | {r['fd']:.3f} | {r['fd'] / r['plan']:.1f}× | "
                 f"{paper[1] if paper else '—'} |")
    L += ["", "Notes. The paper's figures (46 and 57 actions in 0.31 s and 0.94 s) are for its "
          "own, unpublished layouts, planned with FD; ours are the layouts of docs/scenes.md. "
          "Where utamp's search expands more states than FD's on the same PDDL, the cause is "
          "the tie-breaking of the encoding, not the search: on FD's own translation of the "
          "exported PDDL utamp expands exactly as many states as FD (`utamp export-pddl "
          "SCENE -o X && python3 bench/fd_sas.py X/domain.pddl X/problem.pddl`)."]
    out = ROOT / "docs" / "benchmarks-scenes.md"
    out.write_text("\n".join(L) + "\n")
    print(f"wrote {out}", file=sys.stderr)


if __name__ == "__main__":
    main()
