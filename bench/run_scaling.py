"""How time grows with the number of objects: the benchmark families, utamp beside FD.

    python3 bench/run_scaling.py [--limit 60] [--repeats 1] [--families F ...]
        [--only PLANNER ...] -> docs/benchmarks-scaling.md, .json and .png (log-log)

Each family is a generator of utamp.scene.benchmarks grown by its size: non-monotonic (the
paper's Task 1 with k green blocks and 2k blockers), kitchen (dinner for k: k glasses, k
cabbages, 2k radishes), sort-clutter (4N sticks, random colours and yaws) and Towers of
Hanoi. For every size: utamp's planning (parse, ground, search of the exported PDDL, in
this warm process) with the finite-domain encoding and with the STRIPS encoding the scene
pipeline uses, the scene search (lookahead) and the whole ``solve_scene``; Fast Downward's
whole process (lazy GBFS h_FF, and lama-first) and LAPKT's BFWS on the same PDDL; ground
actions and expansions; a planner stops at its first miss, a family when all have. The
exponent is the slope of log time against log objects, least squares over the sizes where
the time was at least 0.5 s (above FD's start-up of about 0.25 s, which would flatten its
slope, and above utamp's millisecond noise).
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
sys.path.insert(0, str(ROOT))

from utamp.bench import contenders as C  # noqa: E402
from utamp.execution.problem import utamp_task  # noqa: E402
from utamp.execution.solve import search_options, solve_scene  # noqa: E402
from utamp.scene import open_scene  # noqa: E402
from utamp.search import solve  # noqa: E402
from utamp.search.lazy_search import warm_up  # noqa: E402

FIT_FLOOR_S = 0.5
KEYS = ("pipeline", "scene", "fdr", "strips", "fd", "lama", "bfws")   # as the page orders
FAMILIES = {"tables": [5, 10, 20, 30, 50, 70, 100],
            "non-monotonic": [1, 2, 4, 8, 12, 16, 24, 32],
            "kitchen": [1, 2, 4, 6, 8, 12, 16, 20, 25],
            "sort-clutter": [1, 2, 4, 8, 12, 16, 24],
            "hanoi": [3, 4, 5, 6, 7, 8, 9, 10]}


def objects(scene) -> int:
    return sum(i.kind == "object" for i in scene.items)


def tables(n: int):
    """A random table of ``n`` boxes with the default grasps and placements
    (tests/scene_gen.random_default_scene, its area grown with ``n``, the floating hand):
    the first seed whose goal can hold, and that seed."""
    from tests.scene_gen import random_default_scene
    from utamp.execution.explain import goal_conflict
    from utamp.geometry import perceive
    from utamp.scene import load_scene
    for seed in range(100 * n, 100 * n + 100):
        scene = load_scene(random_default_scene(seed, n, n, grow=True))
        if not goal_conflict(scene, perceive(scene)):
            return scene, seed
    raise RuntimeError(f"no table of {n} boxes with a goal that can hold")


def point(spec: str, limit: float, repeats: int, run_fd: dict, run_utamp: dict) -> dict:
    if spec.startswith("tables:"):
        scene, seed = tables(int(spec.split(":")[1]))
        spec = f"{spec}:{seed}"
    else:
        scene = open_scene(spec)
    task = utamp_task(scene)
    row = {"spec": spec, "objects": objects(scene)}
    if scene.free_tabletop_parts:
        row["free_parts"] = True
    with tempfile.TemporaryDirectory() as tmp:
        d, p = Path(tmp) / "domain.pddl", Path(tmp) / "problem.pddl"
        d.write_text(task.domain)
        p.write_text(task.problem)
        for enc in ("fdr", "strips"):
            if not run_utamp[enc]:
                continue
            times = []
            for _ in range(repeats):
                t0 = time.perf_counter()
                res = solve(d, p, encoding=enc, time_limit=limit)
                times.append(time.perf_counter() - t0)
            row[enc] = {"status": res.status, "s": statistics.median(times),
                        "ground": res.stats.get("ground_actions"),
                        "expanded": res.stats.get("expanded"), "length": len(res.plan),
                        "valid": res.solved and C.val_check(str(d), str(p), res.plan)}
        if run_utamp.get("scene"):
            times = []
            for _ in range(repeats):
                t0 = time.perf_counter()
                res = solve(d, p, time_limit=limit,
                            **search_options(scene, task.goal_atoms, percept=task.percept))
                times.append(time.perf_counter() - t0)
            row["scene"] = {"status": res.status, "s": statistics.median(times),
                            "ground": res.stats.get("ground_actions"),
                            "expanded": res.stats.get("expanded"), "length": len(res.plan),
                            "valid": res.solved and C.val_check(str(d), str(p), res.plan)}
        if run_utamp.get("pipeline"):
            # the whole of solve_scene: perception, the places in rounds, the search and
            # the trajectories; its plan checked on the whole scene's PDDL
            times = []
            for _ in range(repeats):
                t0 = time.perf_counter()
                sol = solve_scene(scene, time_limit=limit)
                times.append(time.perf_counter() - t0)
            row["pipeline"] = {"status": sol.status, "s": statistics.median(times),
                               "ground": sol.stats.get("ground_actions"),
                               "expanded": sol.stats.get("expanded"),
                               "length": len(sol.plan),
                               "places": sol.stats.get("table_places"),
                               "valid": sol.solved and C.val_check(str(d), str(p), sol.plan)}
        for key, alias in (("fd", None), ("lama", "lama-first"), ("bfws", None)):
            if not run_fd.get(key):
                continue
            f = (C.run_lapkt(str(d), str(p), limit) if key == "bfws" else
                 C.run_fd(str(d), str(p), limit, alias=alias))
            row[key] = {"status": f["status"], "s": f["wall_s"],
                        "ground": f.get("ground_actions"), "expanded": f.get("expanded"),
                        "length": len(f["plan"]),
                        "valid": bool(f["plan"]) and C.val_check(str(d), str(p), f["plan"])}
    print(f"  {spec} ({row['objects']} objects): "
          + ", ".join(f"{k} {v['status']} {v['s']:.2f}s" for k, v in row.items()
                      if isinstance(v, dict)), file=sys.stderr, flush=True)
    return row


def _fit_points(rows: list[dict], key: str) -> list[tuple[int, float]]:
    return [(r["objects"], r[key]["s"]) for r in rows
            if key in r and r[key]["status"] == "solved" and r[key]["s"] >= FIT_FLOOR_S]


def exponent(rows: list[dict], key: str) -> float | None:
    pts = _fit_points(rows, key)
    if len(pts) < 2:
        return None
    x, y = np.log([p[0] for p in pts]), np.log([p[1] for p in pts])
    return float(np.polyfit(x, y, 1)[0])


def _exponent_cell(rows: list[dict], key: str) -> str:
    e, pts = exponent(rows, key), _fit_points(rows, key)
    if e is None:
        return "—"
    return f"{e:.2f} ({len(pts)} sizes, {pts[0][0]}–{pts[-1][0]} objects)"


def plot(data: dict, path: Path) -> None:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fams = list(data["families"])
    fig, axes = plt.subplots(1, len(fams), figsize=(4.2 * len(fams), 4), squeeze=False)
    style = {"pipeline": ("utamp solve_scene (places in rounds)", "tab:purple", "P-"),
             "scene": ("utamp as scenes search (lookahead)", "tab:green", "D-"),
             "fdr": ("utamp (finite-domain, FD's search)", "tab:blue", "o-"),
             "strips": ("utamp (STRIPS, FD's search)", "tab:cyan", "s--"),
             "fd": ("Fast Downward (whole process)", "tab:red", "^-"),
             "lama": ("FD lama-first (whole process)", "tab:orange", "v:"),
             "bfws": ("LAPKT BFWS (whole process)", "tab:brown", "x-.")}
    for ax, fam in zip(axes[0], fams, strict=True):
        rows = data["families"][fam]
        for key, (label, colour, mark) in style.items():
            pts = [(r["objects"], r[key]["s"]) for r in rows
                   if key in r and r[key]["status"] == "solved"]
            if pts:
                e = exponent(rows, key)
                ax.plot(*zip(*pts, strict=True), mark, color=colour,
                        label=label + (f", slope {e:.1f}" if e is not None else ""))
        ax.set_xscale("log")
        ax.set_yscale("log")
        from matplotlib.ticker import NullFormatter, ScalarFormatter
        ax.xaxis.set_major_formatter(ScalarFormatter())
        ax.xaxis.set_minor_formatter(NullFormatter())
        ax.set_title(fam)
        ax.set_xlabel("objects")
        ax.set_ylabel("seconds to a plan")
        ax.axhline(data["limit"], color="grey", lw=0.8, ls=":")
        ax.grid(True, which="both", lw=0.3)
        ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=110)


PLANNERS = ("pipeline", "scene", "fdr", "strips", "fd", "lama", "bfws")


def measured(data: dict) -> dict[str, dict[str, str]]:
    """Family -> planner -> the date its column was last measured (kept in the JSON)."""
    return data.setdefault("measured", {})


def _when(data: dict) -> str:
    """The dates of the columns, grouped: one date when all agree."""
    by_date: dict[str, list[str]] = {}
    for fam, cols in measured(data).items():
        for planner, d in cols.items():
            by_date.setdefault(d, []).append(f"{fam} {planner}")
    if len(by_date) <= 1:
        return next(iter(by_date), data["when"])
    return "; ".join(f"{d}: {', '.join(v)}" for d, v in sorted(by_date.items()))


def report(data: dict) -> str:
    when = _when(data)
    L = ["# Benchmarks: scaling with the number of objects", "",
         f"Measured ({when}) by `python3 bench/run_scaling.py --limit {data['limit']:g}`"
         " (numba warm, one run per point; `--families F ...` measures those again and keeps "
         "the others, `--only P ...` those planners' columns; each column's figures are "
         "from the run that last measured it, on the date given). *tables*: random tables "
         "of N boxes with the default grasps and "
         "placements, as planned up to the boxes' symmetry (`tests/scene_gen."
         "random_default_scene` grown with N, the first seed whose goal can hold; "
         "docs/scenes.md); the other families are utamp.scene.benchmarks'. "
         "*solve_scene*: the whole scene pipeline (perception, the places and objects in "
         "rounds, the search, the trajectories; docs/search.md, \"Places and objects in "
         "rounds\"), its plan checked by VAL on the whole exported PDDL; "
         "*utamp scene*: parse, ground and search of the exported PDDL in utamp's process "
         "as `solve_scene` searches it (STRIPS, lookahead states, the plan shortened, the "
         "scene's goal agenda; `utamp.execution.solve.search_options`, docs/search.md, "
         "\"Lookahead\"); *utamp fdr* / *utamp strips*: the same with Fast Downward's "
         "search, finite-domain and STRIPS encodings; *FD*: Fast Downward's whole process "
         "on the same PDDL (lazy GBFS, h_FF, preferred operators); *lama*: FD's "
         "`--alias lama-first`; *BFWS*: LAPKT's best-first width search, its default "
         "variant (`lapkt_cmd.py BFWS --grounder Tarski`; Lipovetzky & Geffner, AAAI "
         "2017). Plans checked by VAL.", "",
         "![time against objects, log-log](benchmarks-scaling.png)", "",
         "| family | exponent solve_scene | exponent utamp scene | exponent utamp fdr | "
         "exponent utamp strips | exponent FD | exponent lama | exponent BFWS |",
         "|---|---|---|---|---|---|---|---|"]
    for fam, rows in data["families"].items():
        L.append(f"| {fam} | " + " | ".join(_exponent_cell(rows, k) for k in KEYS) + " |")
    L += ["", "The exponent is the slope of log time against log objects (least squares over "
          f"the sizes that took at least {FIT_FLOOR_S:g} s, above FD's start-up of about 0.25 s"
          "): time grows about as objects^slope. Hanoi's objects grow by one a disc while its "
          "plans double, so its slopes are steep. The fits cover different sizes where one "
          "planner stopped at the limit before the other (the ranges are given): a slope "
          "fitted to larger sizes comes out steeper, so compare the curves in the plot, not "
          "the slopes alone. Where FD and utamp's finite-domain search both solved, they "
          "expanded exactly the same states (the last-but-one column): the difference in "
          "time is per state and in grounding and translation, not in the search. *utamp "
          "scene* puts the operators that clobber a goal's operators last "
          "(docs/search.md, \"Operator order\"), runs the plain STRIPS search for 0.5 s "
          "unless the initial h_FF is 40 or more, then the lookahead, one stage per goal "
          "object: where the plain search ends in that time the plan is its plan; beyond, "
          "the stages buy their time with plans longer than FD's on kitchen (1.2-1.6x its "
          "steps) and shorter on sort-clutter; on Towers of Hanoi, whose plans have no "
          "detours to skip, the lookahead is slower than the plain search "
          "(docs/search.md, \"Lookahead\").", ""]
    for fam, rows in data["families"].items():
        L += [f"## {fam}", "", "| size | objects | solve_scene s | utamp scene s | utamp fdr "
              "s | utamp strips s | FD s | lama s | BFWS s | ground actions utamp / FD | "
              "expanded scene / fdr / strips / FD | plan steps solve_scene / scene / fdr / "
              "strips / FD / lama / BFWS |", "|---|---|---|---|---|---|---|---|---|---|---|---|"]
        for r in rows:
            def cell(k, f, r=r):
                v = r.get(k)
                if v is None:
                    return "—"
                if v["status"] != "solved":
                    return v["status"]
                return f.format(v=v)
            name = r["spec"] + (" (free parts)" if r.get("free_parts") else "")
            secs = " | ".join(cell(k, "{v[s]:.3f}") for k in KEYS)
            expanded = " / ".join(cell(k, "{v[expanded]}") for k in ("scene", "fdr", "strips",
                                                                    "fd"))
            steps = " / ".join(cell(k, "{v[length]}") for k in KEYS)
            L.append(f"| {name} | {r['objects']} | {secs} | "
                     f"{cell('fdr', '{v[ground]}')} / {cell('fd', '{v[ground]}')} | "
                     f"{expanded} | {steps} |")
        if fam == "tables":
            L += ["", "One random table a size, so the curve is not smooth: what a size costs "
                  "depends on its goal and its places. A table marked *free parts* "
                  "(`free_tabletop_parts = true`) covers its free room with places, each a "
                  "place for every box: its actions grow with boxes x places, and grounding "
                  "them is most of the time; on the others a box's places are the spots "
                  "where boxes stood. *solve_scene* plans a free-parts table first on the "
                  "free parts nearest its objects (its places column in the .json, "
                  "`table_places`), so its time is not that of the whole exported PDDL the "
                  "other columns plan; its plan is still checked on that PDDL."]
        L.append("")
    return "\n".join(L) + "\n"


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--limit", type=float, default=60.0)
    ap.add_argument("--repeats", type=int, default=1)
    ap.add_argument("--families", nargs="*", default=list(FAMILIES))
    ap.add_argument("--only", nargs="*", choices=KEYS, default=None,
                    help="measure these planners again on the sizes of the earlier run, "
                         "keeping the others' figures")
    ap.add_argument("--report-only", action="store_true",
                    help="rewrite the page and the plot from the .json of an earlier run")
    args = ap.parse_args()
    out = ROOT / "docs" / "benchmarks-scaling.md"
    if args.report_only:
        data = json.loads(out.with_suffix(".json").read_text())
        plot(data, out.with_suffix(".png"))
        out.write_text(report(data))
        return
    warm_up()
    data = {"when": time.strftime("%Y-%m-%d"), "limit": args.limit, "families": {}}
    if set(args.families) != set(FAMILIES) and out.with_suffix(".json").exists():
        data = json.loads(out.with_suffix(".json").read_text())    # the others kept
    if args.only:
        data = json.loads(out.with_suffix(".json").read_text())
        for fam in args.families:
            on = dict.fromkeys(args.only, True)
            for row in data["families"][fam]:
                size = ":".join(row["spec"].split(":")[:2])     # a table's seed is found again
                new = point(size, args.limit, args.repeats,
                            {k: k in args.only and on[k] for k in ("fd", "lama", "bfws")},
                            {k: k in args.only and on[k] for k in ("fdr", "strips",
                                                                    "scene", "pipeline")})
                row.update({k: new[k] for k in args.only if k in new})
                for k in args.only:          # a planner stops at its first miss
                    if k in new and (new[k]["status"] != "solved" or
                                     new[k]["s"] > args.limit):
                        on[k] = False
                if not any(on.values()):
                    break
            measured(data).setdefault(fam, {}).update(
                dict.fromkeys(args.only, time.strftime("%Y-%m-%d")))
        out.with_suffix(".json").write_text(json.dumps(data, indent=1) + "\n")
        plot(data, out.with_suffix(".png"))
        out.write_text(report(data))
        return
    for fam in args.families:
        measured(data)[fam] = dict.fromkeys(PLANNERS, time.strftime("%Y-%m-%d"))
        rows = []
        go = {"fdr": True, "strips": True, "scene": True, "pipeline": True}
        fd_on = {"fd": True, "lama": True, "bfws": True}
        for size in FAMILIES[fam]:
            row = point(f"{fam}:{size}", args.limit, args.repeats, fd_on, go)
            rows.append(row)
            for on in (go, fd_on):          # a planner stops at its first miss
                for k in on:
                    if k in row and (row[k]["status"] != "solved" or
                                     row[k]["s"] > args.limit):
                        on[k] = False
            if not (any(fd_on.values()) or any(go.values())):
                break
        data["families"][fam] = rows
    out.with_suffix(".json").write_text(json.dumps(data, indent=1) + "\n")
    plot(data, out.with_suffix(".png"))
    out.write_text(report(data))
    print(report(data))


if __name__ == "__main__":
    main()
