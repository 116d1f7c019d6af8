"""Choose the IPC benchmark tasks: per domain, the first problems FD solves in 0.5-30 s.

    python3 bench/ipc_select.py IPC_DIR [--per-domain 3] > bench/ipc-tasks.txt

IPC_DIR is a checkout of the public collection (``aibasel/downward-benchmarks``). Domains
are those utamp parses (its STRIPS fragment); problems are tried in natural order with
FD's lazy GBFS + FF + preferred operators (60 s limit), and a domain stops at its first
problem over the limit. Prints ``domain/problem  FD-seconds`` lines; the file is read by
bench/run_bench.py --ipc IPC_DIR.
"""

from __future__ import annotations

import argparse
import re
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))

from utamp.bench import contenders as C  # noqa: E402
from utamp.errors import PlanningError  # noqa: E402
from utamp.search.pddl import load  # noqa: E402


def domain_file(problem: Path) -> Path | None:
    """FD's driver's naming rules for the domain beside a problem file."""
    for name in ("domain.pddl", problem.stem + "-domain" + problem.suffix,
                 problem.name[:3] + "-domain.pddl", "domain_" + problem.name,
                 "domain-" + problem.name):
        if (problem.parent / name).exists():
            return problem.parent / name
    return None


def natural(p: Path):
    return [int(t) if t.isdigit() else t for t in re.split(r"(\d+)", p.name)]


def problems(d: Path) -> list[Path]:
    return sorted((p for p in d.glob("*.pddl") if "domain" not in p.name), key=natural)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("ipc")
    ap.add_argument("--per-domain", type=int, default=3)
    ap.add_argument("--low", type=float, default=0.5)
    ap.add_argument("--high", type=float, default=30.0)
    ap.add_argument("--skip", nargs="*", default=[], help="domain folders to leave out")
    args = ap.parse_args()
    root = Path(args.ipc)
    for d in sorted(p for p in root.iterdir() if p.is_dir() and p.name not in args.skip):
        probs = problems(d)
        if not probs or domain_file(probs[0]) is None:
            continue
        try:
            load(domain_file(probs[0]), probs[0])
        except PlanningError:
            continue  # outside utamp's fragment
        picked = 0
        for p in probs:
            r = C.run_fd(str(domain_file(p)), str(p), 60.0)
            w = r.get("wall_s") or 0.0
            print(f"# {d.name}/{p.name} {r['status']} {w:.2f}s", file=sys.stderr, flush=True)
            if r["status"] != "solved" or w > 60:
                break
            if args.low <= w <= args.high:
                print(f"{d.name}/{p.name} {w:.2f}", flush=True)
                picked += 1
                if picked == args.per_domain:
                    break


if __name__ == "__main__":
    main()
