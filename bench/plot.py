"""Draw docs/benchmarks.png from docs/benchmarks.json: wall time per task and contender.

    python3 bench/plot.py        (run_bench.py calls it when matplotlib is installed)
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def plot(data: dict, out: Path) -> None:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    rows = data["results"]
    names = [r["task"].replace("utamp-ref/", "ref/") for r in rows]
    series = [("utamp (in-process)", "utamp", "#1b9e77"), ("utamp CLI", "utamp_cli", "#66a61e"),
              ("Fast Downward", "fd", "#d95f02"), ("pyperplan", "pyperplan", "#7570b3")]
    fig, ax = plt.subplots(figsize=(max(8, 0.55 * len(rows)), 5.2))
    width = 0.2
    for k, (label, key, colour) in enumerate(series):
        xs, ys, hatch_x = [], [], []
        for i, r in enumerate(rows):
            res = r[key]
            if res["status"] in ("solved", "unsolvable") and res.get("wall_s"):
                xs.append(i + (k - 1.5) * width)
                ys.append(res["wall_s"])
            elif res["status"] == "timeout":
                hatch_x.append(i + (k - 1.5) * width)
        ax.bar(xs, ys, width, label=label, color=colour)
        if hatch_x:
            limit = data.get("pyperplan_limit_s", 120) if key == "pyperplan" else data["limit_s"]
            ax.bar(hatch_x, [limit] * len(hatch_x), width, color="white", edgecolor=colour,
                   hatch="//", label=f"{label}: time limit hit")
    ax.set_yscale("log")
    ax.set_ylabel("wall time per task, seconds (log scale)")
    ax.set_xticks(range(len(rows)))
    ax.set_xticklabels(names, rotation=60, ha="right", fontsize=8)
    ax.grid(axis="y", which="both", alpha=0.3)
    m = data["machine"]
    fig.suptitle(f"utamp vs Fast Downward vs pyperplan — {m['cpu']}, {m['cores']} cores, "
                 f"{m['date']} (no bar: input unsupported)", fontsize=9)
    ax.legend(fontsize=8, ncol=5, loc="lower center", bbox_to_anchor=(0.5, 1.06),
              frameon=False)
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)


def main() -> None:
    src = ROOT / "docs" / "benchmarks.json"
    if not src.exists():
        sys.exit(f"{src} not found: run bench/run_bench.py first")
    plot(json.loads(src.read_text()), ROOT / "docs" / "benchmarks.png")
    print(f"wrote {ROOT / 'docs' / 'benchmarks.png'}")


if __name__ == "__main__":
    main()
