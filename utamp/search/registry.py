"""The heuristics the search can run, by name; imports no numba (the CLI reads it to build
its options).

A new heuristic is a kernel (its own module, or beside h_FF in :mod:`.heuristic`), one
entry here and one branch in :func:`utamp.search.heuristic.evaluate`, which calls it.
"""

from __future__ import annotations

from dataclasses import dataclass

H_FF, H_ADD, H_BLIND = 0, 1, 2


@dataclass(frozen=True)
class HeuristicSpec:
    """A heuristic the search can run: its name (``solve(heuristic=)``, the CLI's
    ``--heuristic``), the code :func:`evaluate` dispatches on, and whether it names
    preferred operators."""

    name: str
    code: int
    preferred: bool
    summary: str


REGISTRY: dict[str, HeuristicSpec] = {s.name: s for s in (
    HeuristicSpec("ff", H_FF, True, "size of the relaxed plan of best supporters (FD's ff)"),
    HeuristicSpec("add", H_ADD, True, "sum of the goals' h_add costs (FD's add)"),
    HeuristicSpec("blind", H_BLIND, False, "0 in a goal state, 1 elsewhere"),
)}
HEURISTICS = {name: spec.code for name, spec in REGISTRY.items()}   # name -> code
