"""The fuzz campaign: many mutated inputs of every kind through ``utamp``, every outcome judged.

Cases come from tests/fuzzkit.py (the bounded CI sample, tests/test_fuzz.py, uses the same
generators). Each case is fixed by (seed, kind, index), so any finding is reproduced with
``--reproduce KIND:INDEX``. Workers are separate processes: a worker that dies (a crash in
compiled code), stalls (60 s without a result) or grows past 6 GiB is recorded against the
case it was running and restarted after it. Every broken promise is kept, files and all,
under ``--keep`` for a regression case.

    python3 bench/fuzz.py --cases 100000 [--workers 2] [--seed 0] [--out docs/fuzz.json]
                          [--kinds surface,cli]
"""

from __future__ import annotations

import argparse
import collections
import json
import os
import random
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

SHARE = {"pddl": 0.25, "sas": 0.15, "plan": 0.15, "scene": 0.15, "cli": 0.15,
         "surface": 0.15}
STALL_S = 60.0
RSS_CAP = 6 * 2**30


def case_rng(seed: int, kind: str, i: int) -> random.Random:
    return random.Random(f"{seed}-{kind}-{i}")


def worker(kind: str, start: int, stop: int, seed: int, keep: str) -> None:
    """Run cases start..stop-1 of ``kind``; one JSON line per case on stdout."""
    from tests import fuzzkit as F
    from tests.conftest import val_binary
    val = val_binary()
    seeds = F.Seeds.load()
    print(json.dumps({"ready": True}), flush=True)
    for i in range(start, stop):
        print(json.dumps({"start": i}), flush=True)
        case = F.make_case(kind, case_rng(seed, kind, i), seeds)
        folder = Path(tempfile.mkdtemp(prefix="utamp-fuzz-"))
        o = F.run_case(case, folder, val)
        if o.problem:
            dest = Path(keep) / f"{kind}-{i}"
            shutil.rmtree(dest, ignore_errors=True)
            shutil.copytree(folder, dest)
            (dest / "case.json").write_text(json.dumps(
                {"argv": case.argv, "note": case.note, "code": o.code, "problem": o.problem,
                 "stderr": o.err[-4000:]}, indent=1))
        shutil.rmtree(folder, ignore_errors=True)
        print(json.dumps({"i": i, "code": o.code, "problem": o.problem,
                          "val": o.judged_by_val}), flush=True)


def _rss(pid: int) -> int:
    try:
        with open(f"/proc/{pid}/statm") as fh:
            return int(fh.read().split()[1]) * os.sysconf("SC_PAGE_SIZE")
    except (OSError, ValueError):
        return 0


class Job:
    """One worker process over a block of one kind's cases, restarted past a case that
    kills it."""

    def __init__(self, kind: str, start: int, stop: int, a):
        self.kind, self.next, self.stop, self.a = kind, start, stop, a
        self.proc = None
        self.running = None
        self.last = time.time()

    def launch(self) -> None:
        self.proc = subprocess.Popen(
            [sys.executable, __file__, "--worker", self.kind, str(self.next), str(self.stop),
             "--seed", str(self.a.seed), "--keep", self.a.keep],
            stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, cwd=ROOT)
        os.set_blocking(self.proc.stdout.fileno(), False)
        self.buf = ""
        self.last = time.time()
        self.running = None

    @property
    def done(self) -> bool:
        return self.next >= self.stop and self.proc is None


def campaign(a) -> dict:
    Path(a.keep).mkdir(parents=True, exist_ok=True)
    share = {k: SHARE[k] for k in a.kinds}
    total = sum(share.values())
    counts = {k: int(a.cases * s / total) for k, s in share.items()}
    counts[next(iter(counts))] += a.cases - sum(counts.values())
    blocks = []
    for kind, n in counts.items():
        per = max(1, -(-n // a.workers))
        blocks += [(kind, s, min(n, s + per)) for s in range(0, n, per)]
    pending = [Job(*b, a) for b in blocks]
    active: list[Job] = []
    stats = {k: {"cases": 0, "exit": collections.Counter(), "problems": collections.Counter(),
                 "val_judged": 0} for k in share}
    findings = []
    t0 = last_report = time.time()
    while pending or active:
        while pending and len(active) < a.workers:
            job = pending.pop(0)
            job.launch()
            active.append(job)
        time.sleep(0.05)
        for job in list(active):
            try:
                chunk = os.read(job.proc.stdout.fileno(), 1 << 16)
            except BlockingIOError:
                chunk = b""
            job.buf += chunk.decode()
            *lines, job.buf = job.buf.split("\n")
            for line in lines:
                msg = json.loads(line)
                job.last = time.time()
                if "start" in msg:
                    job.running = msg["start"]
                elif "i" in msg:
                    st = stats[job.kind]
                    st["cases"] += 1
                    st["exit"][msg["code"]] += 1
                    st["val_judged"] += bool(msg["val"])
                    if msg["problem"]:
                        st["problems"][msg["problem"]] += 1
                        findings.append({"kind": job.kind, "index": msg["i"],
                                         "problem": msg["problem"]})
                    job.next = msg["i"] + 1
                    job.running = None
            ended = job.proc.poll() is not None
            stalled = time.time() - job.last > STALL_S
            huge = _rss(job.proc.pid) > RSS_CAP
            if ended and job.running is None and job.next >= job.stop:
                job.proc = None
                active.remove(job)
                continue
            if ended or stalled or huge:
                if not ended:
                    job.proc.kill()
                job.proc.wait()
                why = "worker died" if ended else ("stalled" if stalled else "over 6 GiB")
                if job.running is not None:
                    st = stats[job.kind]
                    st["cases"] += 1
                    st["problems"][why] += 1
                    findings.append({"kind": job.kind, "index": job.running, "problem": why})
                    job.next = job.running + 1
                job.proc = None
                active.remove(job)
                if job.next < job.stop:
                    pending.insert(0, job)
        if time.time() - last_report > 15:
            last_report = time.time()
            done = sum(s["cases"] for s in stats.values())
            bad = sum(sum(s["problems"].values()) for s in stats.values())
            rate = done / (time.time() - t0)
            print(f"[{time.time() - t0:6.0f}s] {done:,}/{a.cases:,} cases, {bad} broken "
                  f"promises, {rate:.0f} cases/s, about "
                  f"{(a.cases - done) / max(rate, 1e-9) / 60:.0f} min left", flush=True)
    wall = time.time() - t0
    return {"command": " ".join(["python3", "bench/fuzz.py", *sys.argv[1:]]),
            "seed": a.seed, "cases": sum(s["cases"] for s in stats.values()),
            "wall_s": round(wall, 1),
            "kinds": {k: {"cases": s["cases"],
                          "exit": dict(sorted((str(c), n) for c, n in s["exit"].items())),
                          "problems": dict(s["problems"]), "val_judged": s["val_judged"]}
                      for k, s in stats.items()},
            "findings": findings[:500]}


def reproduce(spec: str, seed: int) -> int:
    from tests import fuzzkit as F
    from tests.conftest import val_binary
    kind, i = spec.split(":")
    case = F.make_case(kind, case_rng(seed, kind, int(i)), F.Seeds.load())
    folder = Path(tempfile.mkdtemp(prefix=f"utamp-fuzz-{kind}-{i}-"))
    o = F.run_case(case, folder, val_binary())
    print(f"{kind}:{i} ({case.note}) argv {case.argv} in {folder}\nexit {o.code}; "
          f"problem: {o.problem}\n--- stderr\n{o.err}")
    return 0 if o.problem is None else 1


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--cases", type=int, default=100_000)
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--out", default="docs/fuzz.json")
    ap.add_argument("--kinds", type=lambda s: [k for k in s.split(",") if k],
                    default=list(SHARE), help=f"comma-separated, of {', '.join(SHARE)} "
                                              "(default all, in fixed shares)")
    ap.add_argument("--keep", default=str(Path(tempfile.gettempdir()) / "utamp-fuzz-findings"))
    ap.add_argument("--reproduce", metavar="KIND:INDEX")
    ap.add_argument("--worker", nargs=3, metavar=("KIND", "START", "STOP"),
                    help=argparse.SUPPRESS)
    a = ap.parse_args()
    if a.worker:
        worker(a.worker[0], int(a.worker[1]), int(a.worker[2]), a.seed, a.keep)
        return 0
    if a.reproduce:
        return reproduce(a.reproduce, a.seed)
    summary = campaign(a)
    Path(a.out).write_text(json.dumps(summary, indent=1) + "\n")
    print(f"\n{summary['cases']:,} cases in {summary['wall_s'] / 60:.1f} min (seed {a.seed})")
    print("| kind | cases | exit codes | broken promises | plans VAL judged |")
    print("|---|---|---|---|---|")
    for k, s in summary["kinds"].items():
        codes = ", ".join(f"{c}: {n:,}" for c, n in s["exit"].items())
        probs = ", ".join(f"{p}: {n}" for p, n in s["problems"].items()) or "0"
        print(f"| {k} | {s['cases']:,} | {codes} | {probs} | {s['val_judged']:,} |")
    print(f"findings kept in {a.keep}; wrote {a.out}")
    return 0 if not summary["findings"] else 1


if __name__ == "__main__":
    raise SystemExit(main())
