"""``python -m utamp.bench.runner``: a warm, single-threaded process that runs utamp's
in-process contender for a sweep's worker, one request at a time over its stdin/stdout.
It holds that contender itself (``run_utamp_inprocess``), so it imports nothing of
:mod:`utamp.bench.contenders`, which starts it.

Inside a Dask worker process the worker's own threads (its event loop, its statistical
profiler sampling every 10 ms) take the GIL often enough to make a 5 ms solve 1.5x slower,
and a forked child pays copy-on-write faults instead (3x). A process of its own, warmed
once, is utamp as a TAMP program runs it.
"""

from __future__ import annotations

import contextlib
import io
import os
import pickle
import sys
import time
from pathlib import Path

_WARM = {"done": False}


def warm_in_process() -> None:
    """Load the kernels and solve a small task once a process, outside any timer: the
    in-process contender is utamp as a TAMP program calls it, already running."""
    if _WARM["done"]:
        return
    from utamp.examples import classic
    from utamp.search import solve
    solve(classic.domain_text("gripper"), classic.gripper(3))
    solve(classic.domain_text("gripper"), classic.gripper(3), encoding="strips")
    solve(classic.domain_text("gripper"), classic.gripper(3), encoding="strips", lookahead=2)
    _WARM["done"] = True


def run_utamp_inprocess(domain: str, problem: str, time_limit: float,
                        encoding: str = "fdr") -> dict:
    from utamp.errors import PlanningError, UnsupportedFeature
    from utamp.search import solve
    warm_in_process()
    kw: dict = {"encoding": encoding}
    if encoding == "lookahead":       # the lookahead search scenes fall back to
        from utamp.execution.solve import SCENE_ENCODING, SCENE_LOOKAHEAD
        kw = {"encoding": SCENE_ENCODING, "lookahead": SCENE_LOOKAHEAD}
    t0 = time.perf_counter()
    try:
        res = solve(Path(domain), Path(problem), time_limit=time_limit, **kw)
    except PlanningError as exc:    # as the CLI's exit 34 / 31: the run's result
        status = "unsupported" if isinstance(exc, UnsupportedFeature) else "bad input"
        return dict(status=status, wall_s=time.perf_counter() - t0, plan=[],
                    error=exc.format().rsplit("/", 1)[-1][:300])
    wall = time.perf_counter() - t0
    s = res.stats
    keys = ("expanded", "evaluated", "evaluations", "generated", "registered",
            "ground_actions", "reachable_actions", "parse_s", "ground_s", "translate_s",
            "search_s", "evals_per_s", "search_bytes", "variables", "facts", "encoding",
            "encoding_note", "open_entries", "open_bytes", "registry_bytes", "state_bytes")
    return dict(status=res.status, wall_s=wall, plan=res.plan,
                **{k: s.get(k) for k in keys})


def send(fh, obj) -> None:
    data = pickle.dumps(obj)
    fh.write(len(data).to_bytes(8, "little") + data)
    fh.flush()


def receive(fh):
    head = fh.read(8)
    if len(head) < 8:
        return None
    n = int.from_bytes(head, "little")
    return pickle.loads(fh.read(n))


def main() -> int:
    out = os.fdopen(os.dup(1), "wb")
    os.dup2(2, 1)                     # a stray print must not corrupt the replies
    warm_in_process()
    send(out, {"ready": True})
    while (req := receive(sys.stdin.buffer)) is not None:
        said = io.StringIO()
        p0 = time.process_time()
        with contextlib.redirect_stderr(said):
            try:
                res = run_utamp_inprocess(req["domain"], req["problem"], req["limit"],
                                          req["encoding"])
            except Exception as exc:  # noqa: BLE001 - the run's result, not the runner's end
                res = dict(status="error", wall_s=None, plan=[],
                           error=f"{type(exc).__name__}: {exc}"[:300])
        res["cpu_s"] = time.process_time() - p0
        if said.getvalue().strip():
            res["warnings"] = said.getvalue()[:500]
        send(out, res)
    return 0


if __name__ == "__main__":
    sys.exit(main())
