"""Search-semantics check: run utamp's lazy GBFS on *Fast Downward's own* translated task.

    python3 bench/fd_sas.py DOMAIN PROBLEM [...]      (or no arguments: the benchmark tasks)

FD's translator turns PDDL into a finite-domain (SAS+) task whose variable and operator
numbering decide every tie in FD's search: the order successors are generated in (FD sorts
operators by their preconditions) and which best supporter h_FF picks. Reading FD's
``output.sas`` into utamp's flat task (a fact per variable value, FD's operator order, FD's
successor order) removes every difference of translation, so the expansion counts of the
two searches must then be identical if utamp's search reproduces FD's. This script checks
that, task by task; differences on the plain PDDL input then come from translation alone.
"""

from __future__ import annotations

import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))

import contenders as C  # noqa: E402

from utamp.search.lazy_search import lazy_gbfs  # noqa: E402
from utamp.search.task import GroundTask, csr_from_padded  # noqa: E402


def read_sas(path: Path) -> GroundTask:
    lines = [ln.rstrip("\n") for ln in path.read_text().splitlines()]
    pos = 0

    def nxt() -> str:
        nonlocal pos
        pos += 1
        return lines[pos - 1]

    def expect(word: str) -> None:
        got = nxt()
        if got != word:
            raise ValueError(f"{path}:{pos}: expected {word!r}, found {got!r}")

    expect("begin_version")
    nxt()
    expect("end_version")
    expect("begin_metric")
    nxt()
    expect("end_metric")
    nvars = int(nxt())
    offset, names = [], []
    for _ in range(nvars):
        expect("begin_variable")
        nxt()
        nxt()
        rng = int(nxt())
        offset.append(len(names))
        names.extend(nxt() for _ in range(rng))
        expect("end_variable")
    sizes = np.diff([*offset, len(names)])
    for _ in range(int(nxt())):
        expect("begin_mutex_group")
        for _ in range(int(nxt())):
            nxt()
        expect("end_mutex_group")
    expect("begin_state")
    init = [offset[v] + int(nxt()) for v in range(nvars)]
    expect("end_state")
    expect("begin_goal")
    goal = [offset[v] + val for v, val in (map(int, nxt().split()) for _ in range(int(nxt())))]
    expect("end_goal")
    pres, adds, dels, keys, op_names = [], [], [], [], []
    for _ in range(int(nxt())):
        expect("begin_operator")
        op_names.append(nxt())
        cond = [tuple(map(int, nxt().split())) for _ in range(int(nxt()))]
        add, dele = [], []
        for _ in range(int(nxt())):
            parts = list(map(int, nxt().split()))
            if parts[0] != 0:
                raise ValueError("conditional effects are outside this check")
            var, pre, post = parts[1:]
            if pre != -1:
                cond.append((var, pre))
                dele.append(offset[var] + pre)
            else:
                dele.extend(offset[var] + v for v in range(sizes[var]) if v != post)
            add.append(offset[var] + post)
        nxt()  # cost (unit here)
        expect("end_operator")
        keys.append(sorted(cond))
        pres.append([offset[v] + val for v, val in cond])
        adds.append(add)
        dels.append([d for d in dele if d not in add])
    if int(nxt()) != 0:
        raise ValueError("axioms are outside this check")

    def pad(rows):
        w = max((len(r) for r in rows), default=0)
        m = np.full((len(rows), w), -1, dtype=np.int64)
        for i, r in enumerate(rows):
            m[i, : len(r)] = r
        return m

    (pp, pi), (dp, di) = (csr_from_padded(pad(x)) for x in (pres, dels))
    # effects keep the file's order: it is the order FD builds its unary operators in
    ap = np.zeros(len(adds) + 1, dtype=np.int32)
    np.cumsum([len(a) for a in adds], out=ap[1:])
    ai = np.array([f for a in adds for f in a], dtype=np.int32)
    order = sorted(range(len(keys)), key=lambda i: (keys[i], i))  # FD's successor generator
    rank = np.empty(len(keys), dtype=np.int64)
    rank[order] = np.arange(len(keys))
    n = len(op_names)
    return GroundTask(facts=names, init=np.array(init, np.int32),
                      goal=np.array(sorted(goal), np.int32), pre_ptr=pp, pre_idx=pi,
                      add_ptr=ap, add_idx=ai, del_ptr=dp, del_idx=di,
                      op_schema=np.zeros(n, np.int32), op_args=np.zeros((n, 0), np.int32),
                      schema_names=("op",), objects=(), succ_rank=rank,
                      stats={"op_names": op_names})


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
    else:
        import run_bench
        pairs = [(t["domain"], t["problem"]) for t in run_bench.build_tasks(quick=False)
                 if "support.pddl" not in t["problem"]]
    print("| task | expanded FD / utamp | evaluated FD / utamp | plan length FD / utamp |")
    print("|---|---|---|---|")
    for d, p in pairs:
        r = compare(d, p)
        same = "" if (r["fd_expanded"], r["fd_evaluated"]) == (r["utamp_expanded"],
                                                              r["utamp_evaluated"]) else " ≠"
        print(f"| {Path(p).stem} | {r['fd_expanded']} / {r['utamp_expanded']}{same} | "
              f"{r['fd_evaluated']} / {r['utamp_evaluated']} | {r['fd_plan']} / "
              f"{r['utamp_plan']} |", flush=True)


if __name__ == "__main__":
    main()
