"""How soon ``--time-limit`` ends a run and how far ``--memory-limit`` lets it grow.

Each case is a whole ``utamp`` process, timed from before its start to its exit; its peak
resident memory is the largest of the process and its children (``wait4``'s ru_maxrss,
which for the watched child is the child's own). Targets (issue 11): ``--time-limit 1``
ends every run within 1.5 s with exit 23; ``--memory-limit M`` keeps the peak under
M + 100 MB with exit 22.

    python3 bench/limits.py [--repeats 3] [--out docs/limits.json]
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import subprocess
import sys
import time

TIME_CASES = [   # (label, arguments): each must hit --time-limit 1
    ("grounding explodes", ["plan", "--example", "visitall:400"]),
    ("blind search", ["plan", "--example", "blocksworld:60", "--heuristic", "blind"]),
    ("translation of a large task", ["plan", "--example", "logistics:60"]),
    ("scene solve + simulate", ["simulate", "dinner-for-two"]),
    ("scene of 1,000 blocks", ["solve", "@grid1000"]),
]
MEMORY_CASES = [  # (label, arguments, MiB)
    ("blind search", ["plan", "--example", "blocksworld:60", "--heuristic", "blind"], 400),
    ("grounding explodes", ["plan", "--example", "visitall:400"], 300),
    ("start-up alone", ["plan", "--example", "gripper:2"], 100),
]


def _utamp() -> list[str]:
    exe = shutil.which("utamp")
    return [exe] if exe else [sys.executable, "-m", "utamp.cli"]


def _scene_file(tmp: str) -> str:
    sys.path.insert(0, os.path.dirname(__file__))
    from scene_scale import grid_scene  # noqa: E402  (bench/ is not a package)
    path = os.path.join(tmp, "grid1000.toml")
    with open(path, "w") as fh:
        fh.write(grid_scene(1000))
    return path


def run(args: list[str]) -> tuple[int, float, float]:
    """(exit code, wall seconds, peak RSS MiB) of one process."""
    t0 = time.perf_counter()
    p = subprocess.Popen(args, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    _, status, usage = os.wait4(p.pid, 0)
    wall = time.perf_counter() - t0
    p.returncode = os.waitstatus_to_exitcode(status)
    p.stderr.close()
    return p.returncode, wall, usage.ru_maxrss / 1024


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--out", default="docs/limits.json")
    a = ap.parse_args()
    import tempfile
    tmp = tempfile.mkdtemp()
    scene = _scene_file(tmp)
    utamp = _utamp()
    rows = []
    for label, args in TIME_CASES:
        args = [scene if x == "@grid1000" else x for x in args]
        for _ in range(a.repeats):
            code, wall, rss = run(utamp + args + ["--quiet", "--time-limit", "1"])
            rows.append({"kind": "time", "case": label, "limit": 1.0, "exit": code,
                         "wall_s": round(wall, 3), "peak_mib": round(rss, 1)})
            print(f"time   {label:30s} exit {code:3d}  {wall:6.2f} s  {rss:7.1f} MiB",
                  flush=True)
    for label, args, mib in MEMORY_CASES:
        for _ in range(a.repeats):
            code, wall, rss = run(utamp + args + ["--quiet", "--memory-limit", str(mib),
                                                  "--time-limit", "120"])
            rows.append({"kind": "memory", "case": label, "limit": mib, "exit": code,
                         "wall_s": round(wall, 3), "peak_mib": round(rss, 1)})
            print(f"memory {label:30s} exit {code:3d}  {wall:6.2f} s  {rss:7.1f} MiB "
                  f"(limit {mib})", flush=True)
    t_ok = all(r["exit"] == 23 and r["wall_s"] <= 1.5 for r in rows if r["kind"] == "time")
    m_ok = all(r["exit"] == 22 and r["peak_mib"] <= r["limit"] + 100
               for r in rows if r["kind"] == "memory")
    worst_t = max(r["wall_s"] for r in rows if r["kind"] == "time")
    worst_m = max(r["peak_mib"] - r["limit"] for r in rows if r["kind"] == "memory")
    print(f"time limit 1 s: every run exit 23 within 1.5 s: {t_ok} (slowest {worst_t:.2f} s)")
    print(f"memory limit: every run exit 22 under M + 100 MB: {m_ok} "
          f"(largest overshoot {worst_m:+.0f} MiB)")
    with open(a.out, "w") as fh:
        json.dump({"rows": rows, "time_ok": t_ok, "memory_ok": m_ok}, fh, indent=1)
    shutil.rmtree(tmp, ignore_errors=True)
    return 0 if t_ok and m_ok else 1


if __name__ == "__main__":
    raise SystemExit(main())
