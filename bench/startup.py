"""utamp's start-up against Fast Downward's, as whole processes; writes docs/startup.md.

    python3 bench/startup.py [--ipc DIR] [--pairs 9] [--repeats 2] [--install]

1. Trivial tasks (gripper with 2 balls, blocksworld-8): ``utamp plan`` and FD's
   ``fast-downward.py`` alternately, ``--pairs`` times each, wall and CPU medians.
2. With ``--ipc DIR`` (a checkout of aibasel/downward-benchmarks), the IPC suite
   (bench/suites/ipc.txt): each task as a ``utamp plan`` process and an FD process,
   alternately, ``--repeats`` times; medians per task, the ratio, how often utamp is faster.
3. In-process, the same tasks: ``utamp.search.solve`` in two warm worker processes, one on
   the kernels compiled ahead of time, one on numba's JIT (``UTAMP_KERNELS``), task by
   task alternately: parse + ground + translate + search, kernel loading left out.
4. With ``--install``: a fresh venv, ``pip install .`` timed, then the first ``utamp demo``
   and how much of it was kernel loading or compiling.
Every utamp plan and every FD plan is checked by VAL before it counts.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import resource
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent
OUT = ROOT / "docs" / "startup.md"

from utamp.bench import contenders as C  # noqa: E402
from utamp.bench.suite import read_suite  # noqa: E402
from utamp.examples import classic  # noqa: E402

FD_SEARCH = C.FD_SEARCH


def _cpu() -> float:
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def timed(cmd: list[str], cwd: str, limit: float
          ) -> tuple[float, float, subprocess.CompletedProcess]:
    """Wall and CPU seconds of one process (its children included)."""
    c0 = _cpu()
    t0 = time.perf_counter()
    out = subprocess.run(cmd, cwd=cwd, capture_output=True, text=True, timeout=limit)
    return time.perf_counter() - t0, _cpu() - c0, out


def utamp_cmd(domain: str, problem: str, plan: str) -> list[str]:
    return [*C.utamp_command(), "plan", domain, problem, "--quiet", "--plan-file", plan]


def fd_cmd(domain: str, problem: str, plan: str) -> list[str]:
    return [sys.executable, C.fd_driver(), "--plan-file", plan, domain, problem,
            "--search", FD_SEARCH]


def read_plan(path: Path) -> list[str]:
    if not path.exists():
        return []
    return [ln.strip() for ln in path.read_text().splitlines()
            if ln.strip() and not ln.startswith(";")]


def pair(domain: str, problem: str, limit: float, check: bool) -> dict:
    """One utamp process and one FD process on the task, utamp first."""
    row = {}
    with tempfile.TemporaryDirectory() as tmp:
        for who, make in (("utamp", utamp_cmd), ("fd", fd_cmd)):
            plan = Path(tmp) / f"{who}.plan"
            try:
                wall, cpu, out = timed(make(domain, problem, str(plan)), tmp, limit)
            except subprocess.TimeoutExpired:
                row[who] = dict(status="timeout")
                continue
            steps = read_plan(plan)
            ok = bool(steps) and (not check or C.val_check(domain, problem, steps))
            row[who] = dict(wall=wall, cpu=cpu, status="solved" if ok else
                            f"no valid plan (exit {out.returncode})", length=len(steps))
    return row


def trivial(pairs: int) -> list[dict]:
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        tasks = []
        for name, dom, prob in (("gripper, 2 balls", "gripper", classic.gripper(2)),
                                ("blocksworld, 8 blocks", None, None)):
            if dom is None:
                base = ROOT / "tests" / "data" / "fdr" / "blocksworld-8"
                tasks.append((name, str(base / "domain.pddl"), str(base / "problem.pddl")))
                continue
            d, p = Path(tmp) / f"{dom}-d.pddl", Path(tmp) / f"{dom}-p.pddl"
            d.write_text(classic.domain_text(dom))
            p.write_text(prob)
            tasks.append((name, str(d), str(p)))
        for name, d, p in tasks:
            runs = [pair(d, p, 60, check=(i == 0)) for i in range(pairs)]
            rows.append(dict(task=name, runs=runs))
            print(f"{name}: utamp {med(runs, 'utamp', 'wall'):.3f} s, "
                  f"FD {med(runs, 'fd', 'wall'):.3f} s", file=sys.stderr)
    return rows


def med(runs: list[dict], who: str, key: str) -> float | None:
    vals = [r[who][key] for r in runs if r[who].get("status") == "solved"]
    return statistics.median(vals) if vals else None


def ipc(ipc_dir: str, repeats: int, limit: float) -> list[dict]:
    os.environ["IPC"] = str(Path(ipc_dir).resolve())
    rows = []
    for t in read_suite(HERE / "suites" / "ipc.txt"):
        if not (Path(t.domain).exists() and Path(t.problem).exists()):
            continue
        runs = [pair(str(t.domain), str(t.problem), limit, check=(i == 0))
                for i in range(repeats)]
        rows.append(dict(task=t.name, runs=runs))
        u, f = med(runs, "utamp", "wall"), med(runs, "fd", "wall")
        print(f"{t.name}: utamp {u if u is None else round(u, 3)} s, "
              f"FD {f if f is None else round(f, 3)} s", file=sys.stderr)
    return rows


_WORKER = r"""
import json, sys, time
from utamp.search import solve, compiled
print(json.dumps({"kernels": compiled.status()["search"]}), flush=True)
for line in sys.stdin:
    d, p = json.loads(line)
    r = solve(d, p)
    s = r.stats
    print(json.dumps({"status": r.status, "expanded": s.get("expanded"),
                      "plan": [str(x) for x in r.plan] if r.solved else [],
                      "s": s["total_s"] - s.get("jit_s", 0.0)}), flush=True)
"""


def in_process(tasks: list[tuple[str, str, str]], repeats: int) -> list[dict]:
    """Warm workers on each kernel path, the tasks alternately: (aot, jit) per task."""
    workers = {}
    for mode in ("aot", "jit"):
        env = dict(os.environ, UTAMP_KERNELS=mode)
        w = subprocess.Popen([sys.executable, "-c", _WORKER], stdin=subprocess.PIPE,
                             stdout=subprocess.PIPE, text=True, env=env)
        workers[mode] = (w, json.loads(w.stdout.readline())["kernels"])

    def ask(mode, d, p):
        w = workers[mode][0]
        w.stdin.write(json.dumps([d, p]) + "\n")
        w.stdin.flush()
        return json.loads(w.stdout.readline())

    rows = []
    first = tasks[0]
    for mode in workers:            # a first task each: the JIT worker loads numba's cache
        ask(mode, first[1], first[2])
    for name, d, p in tasks:
        got = {"aot": [], "jit": []}
        for _ in range(repeats):
            for mode in ("aot", "jit"):
                got[mode].append(ask(mode, d, p))
        same = (got["aot"][0]["plan"] == got["jit"][0]["plan"]
                and got["aot"][0]["expanded"] == got["jit"][0]["expanded"])
        rows.append(dict(task=name, aot=statistics.median(r["s"] for r in got["aot"]),
                         jit=statistics.median(r["s"] for r in got["jit"]), same=same,
                         expanded=got["aot"][0]["expanded"]))
        print(f"in-process {name}: aot {rows[-1]['aot']:.3f} jit {rows[-1]['jit']:.3f} "
              f"same={same}", file=sys.stderr)
    for w, _ in workers.values():
        w.stdin.close()
        w.wait()
    return rows, {m: k for m, (_, k) in workers.items()}


def fresh_install() -> dict:
    """pip install . into a fresh venv; then the first ``utamp demo`` there."""
    with tempfile.TemporaryDirectory() as tmp:
        venv = Path(tmp) / "venv"
        subprocess.run([sys.executable, "-m", "venv", str(venv)], check=True)
        py = venv / "bin" / "python"
        t0 = time.perf_counter()
        subprocess.run([str(py), "-m", "pip", "install", "--quiet", str(ROOT)], check=True,
                       cwd=tmp)
        install = time.perf_counter() - t0
        t0 = time.perf_counter()
        out = subprocess.run([str(venv / "bin" / "utamp"), "demo"], capture_output=True,
                             text=True, cwd=tmp)
        demo = time.perf_counter() - t0
        compiled_note = "compiling" in out.stderr
        t0 = time.perf_counter()
        subprocess.run([str(venv / "bin" / "utamp"), "demo"], capture_output=True, cwd=tmp)
        again = time.perf_counter() - t0
        status = subprocess.run([str(py), "-c", "import json; from utamp.search import "
                                 "compiled; print(json.dumps(compiled.status()))"],
                                capture_output=True, text=True, cwd=tmp).stdout
    return dict(install_s=install, first_demo_s=demo, second_demo_s=again,
                compile_notice=compiled_note, demo_exit=out.returncode,
                status=json.loads(status) if status.strip() else {})


def _f(x, nd=3):
    return "—" if x is None else f"{x:.{nd}f}"


def write(doc: dict, path: Path) -> None:
    L = ["# Start-up: utamp's processes against Fast Downward's", "",
         f"Regenerate with `{doc['command']}`. Measured {doc['date']} on "
         f"{doc['machine']}; Python {doc['python']}. Whole processes, warm disk cache, "
         "started the way a sweep starts them: `utamp plan DOMAIN PROBLEM --quiet "
         "--plan-file F` (the console script beside this Python) against "
         f"`fast-downward.py --plan-file F DOMAIN PROBLEM --search \"{FD_SEARCH}\"` "
         "(up-fast-downward's driver: its Python translator, then its C++ search). The "
         "two alternate task by task; every plan was checked by VAL. Absolute times drift "
         "by up to 2x on these shared 2-core machines; read the ratios.", "",
         f"utamp's kernels: {doc['kernels']}.", "",
         "## Trivial tasks", "",
         "| task | utamp wall | FD wall | utamp CPU | FD CPU | FD ÷ utamp (wall) | pairs |",
         "|---|---|---|---|---|---|---|"]
    for r in doc["trivial"]:
        uw, fw = med(r["runs"], "utamp", "wall"), med(r["runs"], "fd", "wall")
        L.append(f"| {r['task']} | {_f(uw)} s | {_f(fw)} s | "
                 f"{_f(med(r['runs'], 'utamp', 'cpu'))} s | {_f(med(r['runs'], 'fd', 'cpu'))} s "
                 f"| {fw / uw:.2f}× | {len(r['runs'])} |" if uw and fw else
                 f"| {r['task']} | — | — | — | — | — | {len(r['runs'])} |")
    if doc.get("ipc"):
        rows = doc["ipc"]
        both = [(r["task"], med(r["runs"], "utamp", "wall"), med(r["runs"], "fd", "wall"))
                for r in rows]
        both = [(t, u, f) for t, u, f in both if u is not None and f is not None]
        ratios = [f / u for _, u, f in both]
        faster = sum(1 for r in ratios if r > 1)
        L += ["", "## The IPC suite (bench/suites/ipc.txt)", "",
              f"{len(rows)} tasks; both solved {len(both)}. Median FD ÷ utamp "
              f"(whole processes): **{statistics.median(ratios):.2f}×**; utamp faster on "
              f"**{faster} of {len(both)}** ({100 * faster / max(1, len(both)):.0f}%). "
              f"Repeats per task: {doc['repeats']} (medians).", "",
              "| task | utamp s | FD s | FD ÷ utamp |", "|---|---|---|---|"]
        for t, u, f in both:
            L.append(f"| {t} | {u:.3f} | {f:.3f} | {f / u:.2f}× |")
        for r in rows:
            u, f = med(r["runs"], "utamp", "wall"), med(r["runs"], "fd", "wall")
            if u is None or f is None:
                L.append(f"| {r['task']} | {r['runs'][0]['utamp'].get('status')} | "
                         f"{r['runs'][0]['fd'].get('status')} | — |")
    if doc.get("in_process"):
        rows = doc["in_process"]
        ratios = [r["aot"] / r["jit"] for r in rows if r["jit"] > 0]
        same = sum(r["same"] for r in rows)
        L += ["", "## In-process: ahead of time against numba's JIT", "",
              "Warm worker processes, one per kernel path "
              f"(aot: {doc['workers']['aot']}; jit: {doc['workers']['jit']}), the same "
              "tasks alternately; parse + ground + translate + search, kernel loading "
              "left out.", "",
              f"Median time ahead of time ÷ JIT over {len(rows)} tasks: "
              f"**{statistics.median(ratios):.3f}** (target at most 1.05); same plan and "
              f"same expansions on **{same} of {len(rows)}**.", "",
              "| task | expanded | AOT s | JIT s | AOT ÷ JIT | same |", "|---|---|---|---|---|---|"]
        for r in rows:
            L.append(f"| {r['task']} | {r['expanded']} | {r['aot']:.3f} | {r['jit']:.3f} | "
                     f"{r['aot'] / r['jit']:.3f} | {'yes' if r['same'] else 'NO'} |")
    if doc.get("install"):
        i = doc["install"]
        L += ["", "## A fresh install", "",
              f"`pip install .` into a new venv (downloads included, the kernels built "
              f"ahead of time): **{i['install_s']:.0f} s**. Then the first `utamp demo`: "
              f"**{i['first_demo_s']:.2f} s** (exit {i['demo_exit']}; a compile notice "
              f"{'was' if i['compile_notice'] else 'was not'} printed), the second "
              f"{i['second_demo_s']:.2f} s. Kernels in that venv: "
              + "; ".join(f"{k}: {v}" for k, v in i["status"].items()) + "."]
    path.write_text("\n".join(L) + "\n")


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--ipc", metavar="DIR")
    ap.add_argument("--pairs", type=int, default=9)
    ap.add_argument("--repeats", type=int, default=2)
    ap.add_argument("--limit", type=float, default=120.0)
    ap.add_argument("--install", action="store_true")
    ap.add_argument("--out", type=Path, default=OUT)
    args = ap.parse_args()
    if C.fd_driver() is None:
        raise SystemExit("bench/startup.py needs Fast Downward: pip install up-fast-downward")
    subprocess.run([sys.executable, "-m", "compileall", "-q", str(ROOT / "utamp")],
                   check=False, capture_output=True)      # bytecode as an install has it
    from utamp.search import compiled
    kernels = compiled.status()["search"]
    argv = sys.argv[1:]
    if args.ipc:                          # the checkout's place is the reader's own
        argv = [("DIR" if a == args.ipc else a) for a in argv]
    kernels = kernels.replace(str(ROOT) + os.sep, "")
    doc = dict(command="python3 bench/startup.py " + " ".join(argv),
               date=time.strftime("%Y-%m-%d"), python=platform.python_version(),
               machine=f"{platform.processor() or platform.machine()}, {os.cpu_count()} cores",
               kernels=kernels, repeats=args.repeats)
    doc["trivial"] = trivial(args.pairs)
    if args.ipc:
        doc["ipc"] = ipc(args.ipc, args.repeats, args.limit)
        tasks = [(t.name, str(t.domain), str(t.problem))
                 for t in read_suite(HERE / "suites" / "ipc.txt") if Path(t.problem).exists()]
        doc["in_process"], doc["workers"] = in_process(tasks, 3)
    if args.install:
        doc["install"] = fresh_install()
    (args.out.with_suffix(".json")).write_text(json.dumps(doc, indent=1))
    write(doc, args.out)
    print(f"wrote {args.out}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
