"""utamp's finite-domain translation against Fast Downward's, file for file, on the IPC set.

    python3 bench/translation_check.py IPC_DIR [--per-folder 8] [--skip FOLDER ...]

For the first problems of every folder of IPC_DIR (a checkout of aibasel/downward-benchmarks)
in utamp's fragment, FD's translator writes output.sas and ``utamp translate``'s code writes
its own; the two must be equal but for the variables' names. Writes the table between the
``identity`` markers of docs/translation.md.
"""

from __future__ import annotations

import argparse
import re
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))

from ipc_select import domain_file, natural, problems  # noqa: E402

from utamp.bench import contenders as C  # noqa: E402
from utamp.errors import PlanningError  # noqa: E402
from utamp.search.fdr import translate, warm_up  # noqa: E402
from utamp.search.ground import ground_actions  # noqa: E402
from utamp.search.pddl import load  # noqa: E402

DOC = HERE.parent / "docs" / "translation.md"
BEGIN, END = "<!-- identity:begin -->", "<!-- identity:end -->"


def _norm(text: str) -> str:
    return re.sub(r"^var\d+$", "var", text, flags=re.M)


def compare(domain: Path, problem: Path) -> dict | None:
    """None when utamp does not parse the task; else sizes, times and whether equal."""
    try:
        t0 = time.perf_counter()
        dom, prob = load(domain, problem)
        task = translate(dom, ground_actions(dom, prob))
        ours = task.sas_text()
        mine = time.perf_counter() - t0
    except PlanningError:
        return None
    with tempfile.TemporaryDirectory() as tmp:
        t0 = time.perf_counter()
        try:
            out = C.run_group([sys.executable, C.fd_driver(), "--translate", str(domain),
                               str(problem)], 300, cwd=tmp)
        except subprocess.TimeoutExpired:
            return dict(same=None, vars=task.n_vars, ops=task.n_ops, fd=None, mine=mine)
        fd = time.perf_counter() - t0
        sas = Path(tmp) / "output.sas"
        theirs = sas.read_text() if out.returncode == 0 and sas.exists() else None
    return dict(same=theirs is not None and _norm(theirs) == _norm(ours), vars=task.n_vars,
                ops=task.n_ops, fd=fd, mine=mine)


def table(rows: dict[str, list[dict]]) -> str:
    tot = sum(len(r) for r in rows.values())
    same = sum(x["same"] is True for r in rows.values() for x in r)
    L = ["## FD's `output.sas` on the IPC collection", "",
         f"**{same} of {tot} tasks identical** ({len(rows)} folders).", "",
         "Regenerate with `python3 bench/translation_check.py IPC_DIR` "
         f"({time.strftime('%Y-%m-%d')}): FD's translator (`fast-downward.py --translate`) "
         "against utamp's, over the first problems of every folder of "
         "`aibasel/downward-benchmarks` in utamp's fragment. "
         "*identical* = the whole file equal but for variable names. Times: FD's translator "
         "process, and utamp's parse + ground + translate in one warm process (medians).", "",
         "| folder | tasks | identical | variables | operators | FD translate s | utamp s |",
         "|---|---|---|---|---|---|---|"]
    for k, r in rows.items():
        v, o = [x["vars"] for x in r], [x["ops"] for x in r]
        fds = [x["fd"] for x in r if x["fd"] is not None]
        L.append(f"| {k} | {len(r)} | {sum(x['same'] is True for x in r)} | "
                 f"{min(v):,}–{max(v):,} | {min(o):,}–{max(o):,} | "
                 f"{statistics.median(fds) if fds else float('nan'):.2f} | "
                 f"{statistics.median(x['mine'] for x in r):.3f} |")
    return "\n".join(L) + "\n"


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("ipc")
    ap.add_argument("--per-folder", type=int, default=8)
    ap.add_argument("--skip", nargs="*", default=["organic-synthesis-opt18-strips",
                                                  "organic-synthesis-sat18-strips"])
    args = ap.parse_args()
    warm_up()
    rows: dict[str, list[dict]] = {}
    for d in sorted((p for p in Path(args.ipc).iterdir() if p.is_dir()), key=natural):
        if d.name in args.skip:
            continue
        for prob in problems(d)[:args.per_folder]:
            dom = domain_file(prob)
            res = compare(dom, prob) if dom else None
            if res is None:
                break  # the folder is outside utamp's fragment
            rows.setdefault(d.name, []).append(res)
            print(f"{d.name}/{prob.name}: {'identical' if res['same'] else 'DIFFERENT'}",
                  file=sys.stderr, flush=True)
    s = DOC.read_text()
    a, b = s.index(BEGIN), s.index(END)
    DOC.write_text(s[:a] + BEGIN + "\n" + table(rows) + s[b:])
    print(f"wrote {DOC}", file=sys.stderr)


if __name__ == "__main__":
    main()
