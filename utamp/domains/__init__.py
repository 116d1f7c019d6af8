"""utamp.domains: the U-TAMP PDDL domains (package data) and the static tables they need.

``domain_text(mode)`` gives the compact domain for a task mode: "support" (Pick, Place),
"container" (Pick-space, Place-space) or "hybrid" (all four, with clean and cook).
``static_facts(grasps, placements)`` gives the static facts a problem must carry, computed
by :mod:`utamp.geometry`.
"""

from __future__ import annotations

import re
from importlib import resources

from ..geometry import base2base, free_parts_of_grasp, isopposite, legal_grasps
from ..geometry import legal_placements as _legal_placements

MODES = {"support": ("pick", "place"), "container": ("pick-space", "place-space"),
         "hybrid": ("pick", "place", "pick-space", "place-space", "clean", "cook")}
_BLOCK = re.compile(r"^  ;; === (\S+)\n(.*?)^  ;; === end\n", re.S | re.M)


def domain_text(mode: str = "hybrid") -> str:
    """The compact U-TAMP domain with the actions of ``mode``."""
    if mode not in MODES:
        raise ValueError(f"unknown mode {mode!r}; choose from {', '.join(MODES)}")
    text = resources.files("utamp.domains").joinpath("utamp.pddl").read_text()
    keep = MODES[mode]
    return _BLOCK.sub(lambda m: m.group(2) if m.group(1) in keep else "", text)


def static_facts(grasps=None, placements=None) -> list[str]:
    """Static facts as PDDL atoms: the task's grasps and placements (default: all legal),
    opposite sides, equal sides, base2base and the free sides of each grasp."""
    grasps = list(legal_grasps() if grasps is None else grasps)
    placements = list(_legal_placements() if placements is None else placements)
    free = free_parts_of_grasp()
    parts = ("on", "under", "left", "right", "front", "back", "in")
    out = [f"(isgrasp {p} {f1} {f2})" for p, f1, f2 in grasps]
    out += [f"(allowed-placement {a} {b})" for a, b in placements]
    out += [f"(isopposite {a} {b})" for a, b in isopposite()]
    out += [f"(isequal {p} {p})" for p in parts]
    out += [f"(base2base {a} {b} {c} {d})" for a, b, c, d in base2base()]
    out += [f"(grasp-free {g[0]} {g[1]} {g[2]} {' '.join(free[g])})" for g in grasps]
    return out
