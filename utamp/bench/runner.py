"""``python -m utamp.bench.runner``: a warm, single-threaded process that runs utamp's
in-process contender for a sweep's worker, one request at a time over its stdin/stdout.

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
    from .contenders import run_utamp_inprocess, warm_in_process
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
