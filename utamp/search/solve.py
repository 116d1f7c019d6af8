"""``solve``: parse, ground and search in one call; the library's entry point."""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from pathlib import Path

from .ground import ground
from .lazy_search import lazy_gbfs, warm_up
from .pddl import Domain, Problem, parse_domain, parse_problem
from .task import GroundTask


@dataclass
class SearchResult:
    """``status`` is "solved", "unsolvable", "timeout" or "memory"; ``plan`` IPC lines."""

    status: str
    plan: list[str]
    stats: dict = field(default_factory=dict)
    task: GroundTask | None = field(default=None, repr=False)

    @property
    def solved(self) -> bool:
        return self.status == "solved"

    def plan_text(self) -> str:
        """The plan in IPC format, one action a line, then its (unit) cost."""
        lines = [*self.plan, f"; cost = {len(self.plan)} (unit cost)"]
        return "\n".join(lines) + "\n"


def solve(domain: str | Path | Domain, problem: str | Path | Problem, *, heuristic: str = "ff",
          preferred: bool = True, time_limit: float | None = None,
          memory_limit_mb: float | None = None, progress: bool = False) -> SearchResult:
    """Plan for ``problem`` in ``domain`` (paths, PDDL text, or parsed objects).

    Raises :class:`~utamp.search.errors.PDDLError` / ``UnsupportedFeature`` on bad input;
    every other outcome, unsolvable included, is a status of the result.
    """
    t0 = time.perf_counter()
    dom = domain if isinstance(domain, Domain) else parse_domain(domain)
    prob = problem if isinstance(problem, Problem) else parse_problem(problem, dom)
    t1 = time.perf_counter()
    task = ground(dom, prob)
    t2 = time.perf_counter()
    res = solve_task(task, heuristic=heuristic, preferred=preferred,
                     time_limit=None if time_limit is None else time_limit - (t2 - t0),
                     memory_limit_mb=memory_limit_mb, progress=progress)
    res.stats.update(parse_s=t1 - t0, ground_s=t2 - t1, total_s=time.perf_counter() - t0)
    return res


def solve_task(task: GroundTask, *, heuristic: str = "ff", preferred: bool = True,
               time_limit: float | None = None, memory_limit_mb: float | None = None,
               progress: bool = False) -> SearchResult:
    """Search an already grounded task (from :func:`ground` or :func:`read_sas`)."""
    t0 = time.perf_counter()
    stats = dict(parse_s=0.0, ground_s=0.0, ground_actions=task.n_ops, facts=task.n_facts,
                 reachable_actions=task.stats.get("reachable_actions", task.n_ops))
    if task.relaxed_unsolvable:
        stats.update(search_s=0.0, expanded=0, evaluated=0, generated=0,
                     reason="the goal is unreachable even ignoring delete effects")
        return SearchResult("unsolvable", [], stats, task)
    stats["jit_s"] = warm_up()  # numba load/compile, once a process; not search time
    remaining = None if time_limit is None else max(0.0, time_limit)
    out = lazy_gbfs(task, heuristic=heuristic, preferred=preferred, time_limit=remaining,
                    memory_limit_mb=memory_limit_mb, progress=progress)
    stats.update(out.stats)
    if out.status == "unsolvable":
        stats["reason"] = "the search exhausted the reachable state space"
    stats["total_s"] = time.perf_counter() - t0
    return SearchResult(out.status, [task.op_name(o) for o in out.plan], stats, task)
