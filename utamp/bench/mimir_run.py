"""``python -m utamp.bench.mimir_run DOMAIN PROBLEM SECONDS``: one pymimir run, its outcome
as the last stdout line (``{"mimir": {...}}``); utamp's bench runs it as a program."""

from __future__ import annotations

import json
import sys
import time


def main(argv: list[str]) -> int:
    import pymimir
    domain_path, problem_path, limit = argv[0], argv[1], float(argv[2])
    t0 = time.perf_counter()
    domain = pymimir.Domain(domain_path)
    problem = pymimir.Problem(domain, problem_path)
    heuristic = pymimir.FFHeuristic(problem)
    t1 = time.perf_counter()
    res = pymimir.gbfs_lazy(problem, problem.get_initial_state(), heuristic,
                            max_time_seconds=max(0.001, limit - (t1 - t0)))
    t2 = time.perf_counter()
    status = {"solved": "solved", "unsolvable": "unsolvable", "exhausted": "unsolvable",
              "out_of_time": "timeout", "out_of_memory": "memory"}.get(res.status,
                                                                        res.status)
    plan = [str(a) for a in res.solution] if res.solution else []
    print(json.dumps({"mimir": dict(status=status, plan=plan, parse_s=t1 - t0,
                                    search_s=t2 - t1)}), flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
