"""Draw docs/benchmarks.png from docs/benchmarks.json: time and expansions against FD.

    python3 bench/plot.py        (run_bench.py calls it when matplotlib is installed)
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def _group(family: str) -> str:
    return "IPC" if family.startswith("ipc") else {
        "paper": "paper tasks", "utamp": "U-TAMP reference"}.get(family, "generated")


def plot(data: dict, out: Path) -> None:
    """Two log-log panels over every task both finished: wall time (utamp in-process and
    its CLI against FD's whole process) and expansions (utamp against FD)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    ok = ("solved", "unsolvable")
    rows = [r for r in data["results"] if r["fd"]["status"] in ok and r["utamp"]["status"] in ok
            and r["fd"].get("wall_s") and r["utamp"].get("wall_s")]
    colours = {"IPC": "#1b9e77", "paper tasks": "#d95f02", "U-TAMP reference": "#7570b3",
               "generated": "#e7298a"}
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(12, 5.4))
    for g, c in colours.items():
        sel = [r for r in rows if _group(r["family"]) == g]
        if not sel:
            continue
        ax1.scatter([r["fd"]["wall_s"] for r in sel], [r["utamp"]["wall_s"] for r in sel],
                    c=c, s=22, label=f"{g}: in-process")
        ax1.scatter([r["fd"]["wall_s"] for r in sel],
                    [r["utamp_cli"]["wall_s"] for r in sel], facecolors="none",
                    edgecolors=c, s=22, label=f"{g}: CLI process")
        ex = [r for r in sel if r["utamp"].get("expanded") and r["fd"].get("expanded")]
        ax2.scatter([r["fd"]["expanded"] for r in ex], [r["utamp"]["expanded"] for r in ex],
                    c=c, s=22, label=g)
    lo, hi = 1e-3, 1e2
    for f, style, text in ((1, "-", "equal"), (1 / 5, "--", "5× faster"),
                           (1 / 20, ":", "20× faster")):
        ax1.plot([lo, hi], [lo * f, hi * f], "k" + style, lw=0.8)
        ax1.text(hi * 0.6, hi * f * 0.6, text, fontsize=7, ha="right")
    ax1.set(xscale="log", yscale="log", xlim=(0.1, hi), ylim=(lo, hi),
            xlabel="Fast Downward, whole process (s)", ylabel="utamp (s)",
            title="wall time per task (below the line: utamp faster)")
    ax1.legend(fontsize=7, loc="upper left")
    e_hi = max([r["fd"].get("expanded") or 1 for r in rows] + [10]) * 3
    ax2.plot([1, e_hi], [1, e_hi], "k-", lw=0.8)
    ax2.plot([1, e_hi], [1.1, 1.1 * e_hi], "k:", lw=0.8)
    ax2.set(xscale="log", yscale="log", xlim=(1, e_hi), ylim=(1, e_hi),
            xlabel="Fast Downward, states expanded", ylabel="utamp, states expanded",
            title="expansions (dotted: 10% more than FD)")
    ax2.legend(fontsize=7, loc="upper left")
    m = data["machine"]
    fig.suptitle(f"utamp against Fast Downward, {len(rows)} tasks — {m['cpu']}, "
                 f"{m['cores']} cores, {m['date']}", fontsize=10)
    fig.tight_layout()
    fig.savefig(out, dpi=130)
    plt.close(fig)


def main() -> None:
    src = ROOT / "docs" / "benchmarks.json"
    if not src.exists():
        sys.exit(f"{src} not found: run bench/run_bench.py first")
    plot(json.loads(src.read_text()), ROOT / "docs" / "benchmarks.png")
    print(f"wrote {ROOT / 'docs' / 'benchmarks.png'}")


if __name__ == "__main__":
    main()
