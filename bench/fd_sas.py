"""Search-semantics check: utamp's lazy GBFS on *Fast Downward's own* translated task.

    python3 bench/fd_sas.py DOMAIN PROBLEM [...]      (or no arguments: the benchmark tasks)

FD translates each task; FD then searches its output.sas, and so does utamp (read with
``utamp.search.sas.read_sas``: FD's facts, operator order and successor order). With the
translation the same, the expansion counts must be identical if utamp's search reproduces
FD's; differences on the plain PDDL input then come from translation alone.
"""

from __future__ import annotations

import subprocess
import sys
import tempfile
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))

from utamp.bench import contenders as C  # noqa: E402
from utamp.search.lazy_search import lazy_gbfs  # noqa: E402
from utamp.search.sas import read_sas  # noqa: E402


def compare(domain: str, problem: str) -> dict:
    driver = C.fd_driver()
    with tempfile.TemporaryDirectory() as tmp:
        subprocess.run([sys.executable, driver, "--translate", str(Path(domain).resolve()),
                        str(Path(problem).resolve())], cwd=tmp, capture_output=True,
                       check=True)
        sas = Path(tmp) / "output.sas"
        out = subprocess.run([sys.executable, driver, str(sas), "--search", C.FD_SEARCH],
                             cwd=tmp, capture_output=True, text=True)
        log = out.stdout
        fd_expanded = C._grab(r"Expanded (\d+) state", log, int)
        fd_evaluated = C._grab(r"Evaluated (\d+) state", log, int)
        fd_len = C._grab(r"Plan length: (\d+) step", log, int)
        task = read_sas(sas)
    res = lazy_gbfs(task)
    return dict(fd_expanded=fd_expanded, fd_evaluated=fd_evaluated, fd_plan=fd_len,
                utamp_expanded=res.stats["expanded"], utamp_evaluated=res.stats["evaluated"],
                utamp_plan=len(res.plan) if res.status == "solved" else None)


def main() -> None:
    if len(sys.argv) > 2:
        pairs = [(sys.argv[i], sys.argv[i + 1]) for i in range(1, len(sys.argv) - 1, 2)]
        out = None
    else:
        import run_bench
        pairs = [(t["domain"], t["problem"]) for t in run_bench.build_tasks(quick=False)
                 if "support.pddl" not in t["problem"]]
        out = HERE.parent / "docs" / "fd-sas-check.md"
    lines = ["# utamp's search on Fast Downward's own translations", "",
             "Regenerate with `python3 bench/fd_sas.py`. For each task FD translates the PDDL; "
             "then FD searches its `output.sas` with `" + C.FD_SEARCH + "`, and utamp "
             "searches the same file (`utamp plan --sas`). Identical counts mean identical "
             "search behaviour; `≠` marks a difference.", "",
             "| task | expanded FD / utamp | evaluated FD / utamp | plan length FD / utamp |",
             "|---|---|---|---|"]
    print("\n".join(lines[-2:]), flush=True)
    for d, p in pairs:
        r = compare(d, p)
        same = "" if (r["fd_expanded"], r["fd_evaluated"]) == (r["utamp_expanded"],
                                                              r["utamp_evaluated"]) else " ≠"
        row = (f"| {Path(p).stem} | {r['fd_expanded']} / {r['utamp_expanded']}{same} | "
               f"{r['fd_evaluated']} / {r['utamp_evaluated']} | {r['fd_plan']} / "
               f"{r['utamp_plan']} |")
        lines.append(row)
        print(row, flush=True)
    if out is not None:
        out.write_text("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
