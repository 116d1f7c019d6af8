"""The report of a store: per-task medians, coverage, the headline ratios against a reference
planner (geometric means over the tasks both finished), and the plots."""

from __future__ import annotations

import math
import statistics
from collections import defaultdict
from pathlib import Path

FINISHED = ("solved", "unsolvable")


def gmean(xs: list[float]) -> float | None:
    xs = [x for x in xs if x and x > 0]
    return math.exp(sum(math.log(x) for x in xs) / len(xs)) if xs else None


def summarise(rows: list[dict]) -> tuple[list[str], list[str], dict]:
    """Tasks and planners in the order the store first met them, and per (task, planner):
    the status (the repeats' common one, else ``mixed``), median wall/CPU seconds over the
    finished repeats, plan length and expansions."""
    tasks: list[str] = []
    names: list[str] = []
    by: dict[tuple[str, str], list[dict]] = defaultdict(list)
    for r in rows:
        if r["task"] not in tasks:
            tasks.append(r["task"])
        if r["planner"] not in names:
            names.append(r["planner"])
        by[(r["task"], r["planner"])].append(r)
    cells = {}
    for key, runs in by.items():
        statuses = {r["status"] for r in runs}
        ok = [r for r in runs if r["status"] in FINISHED]
        status = statuses.pop() if len(statuses) == 1 else "mixed"
        walls = [r["wall_s"] for r in ok if r["wall_s"] is not None]
        cpus = [r["cpu_s"] for r in ok if r["cpu_s"] is not None]
        exps = [r["expanded"] for r in ok if r["expanded"] is not None]
        lengths = [r["plan_length"] for r in ok if r["plan_length"] is not None]
        cells[key] = dict(status=status, runs=len(runs), finished=len(ok),
                          wall_s=statistics.median(walls) if walls else None,
                          cpu_s=statistics.median(cpus) if cpus else None,
                          expanded=int(statistics.median(exps)) if exps else None,
                          plan_length=min(lengths) if lengths else None)
    return tasks, names, cells


def _t(x: float | None) -> str:
    return "—" if x is None else f"{x:.3f}"


def _cell(c: dict | None) -> str:
    if c is None:
        return "not run"
    if c["status"] in FINISHED:
        return _t(c["wall_s"]) + ("" if c["status"] == "solved" else " (unsolvable)")
    return c["status"]


def ratios(tasks: list[str], names: list[str], cells: dict, ref: str) -> dict[str, dict]:
    """For each planner against ``ref``: geometric mean of its wall time ÷ ref's over the
    tasks both finished with the same verdict, how many, and on how many ref was faster."""
    out = {}
    for n in names:
        if n == ref:
            continue
        pairs = []
        for t in tasks:
            a, b = cells.get((t, n)), cells.get((t, ref))
            if (a and b and a["status"] in FINISHED and a["status"] == b["status"]
                    and a["wall_s"] and b["wall_s"]):
                pairs.append((a["wall_s"], b["wall_s"]))
        out[n] = dict(gmean=gmean([x / y for x, y in pairs]), tasks=len(pairs),
                      ref_faster=sum(y < x for x, y in pairs))
    return out


def markdown(rows: list[dict], store: str, ref: str | None = None,
             plots: list[str] | None = None) -> str:
    """The whole report as markdown."""
    tasks, names, cells = summarise(rows)
    if not rows:
        return f"# Sweep report\n\nThe store {store} holds no runs yet.\n"
    ref = ref if ref in names else names[0]
    versions: dict[str, set] = defaultdict(set)
    for r in rows:
        versions[r["planner"]].add(str(r["versions"].get("planner")))
    machines = sorted({r["machine"] for r in rows if r["machine"]})
    repeats = max(r["repeat"] for r in rows) + 1
    timeouts = sorted({r["timeout_s"] for r in rows if r["timeout_s"] is not None})
    L = ["# Sweep report", "",
         f"Store `{store}`: {len(rows)} runs, {len(tasks)} tasks, {len(names)} planners, "
         f"up to {repeats} repeats, timeout {', '.join(f'{t:g}' for t in timeouts)} s. "
         "Times are medians of the finished repeats; every plan was checked by VAL and by "
         "utamp's lifted validator, and a plan either rejects counts as `invalid plan`.", "",
         "Planners: " + "; ".join(f"{n} {', '.join(sorted(versions[n]))}" for n in names)
         + ".", "",
         "Machines: " + "; ".join(machines) + ".", ""]
    for p in plots or []:
        L += [f"![{Path(p).stem}]({p})", ""]
    L += ["## Headline", ""]
    cov = {n: sum((cells.get((t, n)) or {}).get("status") in FINISHED for t in tasks)
           for n in names}
    L.append("- Coverage (solved with a valid plan, or proved unsolvable) of "
             f"{len(tasks)} tasks: " + ", ".join(f"{n} {cov[n]}" for n in names) + ".")
    for n, r in ratios(tasks, names, cells, ref).items():
        g = r["gmean"]
        L.append(f"- {n} ÷ {ref}, wall time, geometric mean over the {r['tasks']} tasks both "
                 f"finished: " + ("—" if g is None else f"{g:.2f}×")
                 + f"; {ref} faster on {r['ref_faster']} of them.")
    L += ["", "## Per task", "", "Wall seconds (median); plan length and states expanded "
          "where the planner reports them.", "",
          "| task | " + " | ".join(f"{n} s" for n in names) + " | plan length "
          + " / ".join(names) + " | expanded " + " / ".join(names) + " |",
          "|---" * (len(names) + 3) + "|"]
    for t in tasks:
        cs = [cells.get((t, n)) for n in names]
        L.append("| " + " | ".join(
            [t] + [_cell(c) for c in cs]
            + [" / ".join("—" if not c or c["plan_length"] is None else str(c["plan_length"])
                          for c in cs),
               " / ".join("—" if not c or c["expanded"] is None else f"{c['expanded']:,}"
                          for c in cs)]) + " |")
    bad = [r for r in rows if r["status"] not in FINISHED]
    if bad:
        L += ["", "## Runs that did not finish", "",
              "| task | planner | repeat | status | detail |", "|---|---|---|---|---|"]
        for r in bad:
            detail = str(r["stats"].get("error", r["stats"].get("reason", "")))[:120]
            L.append(f"| {r['task']} | {r['planner']} | {r['repeat']} | {r['status']} | "
                     f"{detail.replace('|', '/')} |")
    return "\n".join(L) + "\n"


def plot(rows: list[dict], out_dir: Path, ref: str | None = None) -> list[str]:
    """``times.png`` (each planner's wall time per task against the reference's, log-log)
    and ``coverage.png`` (tasks finished within t seconds, per planner); file names."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    tasks, names, cells = summarise(rows)
    if not names:
        return []
    ref = ref if ref in names else names[0]
    others = [n for n in names if n != ref]
    written = []
    if others:
        fig, axes = plt.subplots(1, len(others), figsize=(4.6 * len(others), 4.4),
                                 squeeze=False)
        for ax, n in zip(axes[0], others, strict=True):
            pts = [(cells[(t, n)]["wall_s"], cells[(t, ref)]["wall_s"]) for t in tasks
                   if (t, n) in cells and (t, ref) in cells
                   and cells[(t, n)]["status"] in FINISHED
                   and cells[(t, ref)]["status"] in FINISHED
                   and cells[(t, n)]["wall_s"] and cells[(t, ref)]["wall_s"]]
            if pts:
                ax.scatter([p[0] for p in pts], [p[1] for p in pts], s=18, c="#1b9e77")
                lo = min(min(p) for p in pts) / 2
                hi = max(max(p) for p in pts) * 2
                ax.plot([lo, hi], [lo, hi], "k-", lw=0.8)
                ax.set(xlim=(lo, hi), ylim=(lo, hi))
            ax.set(xscale="log", yscale="log", xlabel=f"{n} wall time (s)",
                   ylabel=f"{ref} wall time (s)",
                   title=f"{ref} against {n} (below the line: {ref} faster)")
            ax.title.set_fontsize(9)
        fig.tight_layout()
        fig.savefig(out_dir / "times.png", dpi=120)
        plt.close(fig)
        written.append("times.png")
    fig, ax = plt.subplots(figsize=(6.4, 4.4))
    for n in names:
        ts = sorted(cells[(t, n)]["wall_s"] for t in tasks if (t, n) in cells
                    and cells[(t, n)]["status"] in FINISHED and cells[(t, n)]["wall_s"])
        if ts:
            ax.step(ts, range(1, len(ts) + 1), where="post", label=n)
    ax.set(xscale="log", xlabel="wall time per task (s)",
           ylabel="tasks finished within that time",
           title=f"coverage against time, {len(tasks)} tasks")
    ax.legend(fontsize=8, loc="lower right")
    fig.tight_layout()
    fig.savefig(out_dir / "coverage.png", dpi=120)
    plt.close(fig)
    written.append("coverage.png")
    return written
