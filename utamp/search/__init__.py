"""utamp.search: a classical planner (PDDL parser, grounder, lazy GBFS with h_FF) in numba.

It knows nothing about robots; :mod:`utamp.domains` feeds it U-TAMP tasks. The names below
load on first use, so a process that only reads :mod:`.registry` (the CLI building its
options, ``utamp --version``) imports neither numpy nor the planner.
"""

import importlib
import sys
import types

from ..errors import PDDLError, PlanningError, UnsupportedFeature
from .jit_notice import ensure_cache_folder

ensure_cache_folder()   # before numba is imported: a read-only install, no writable home

_LAZY = {"parse_domain": ".pddl", "parse_problem": ".pddl", "Step": ".plan",
         "SearchResult": ".solve", "solve": ".solve", "ValidationResult": ".validate",
         "validate_plan": ".validate"}

__all__ = ["PDDLError", "PlanningError", "SearchResult", "Step", "UnsupportedFeature",
           "ValidationResult", "parse_domain", "parse_problem", "solve", "validate_plan"]


def __getattr__(name: str):
    if name in _LAZY:
        value = getattr(importlib.import_module(_LAZY[name], __name__), name)
        globals()[name] = value
        return value
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


class _Package(types.ModuleType):
    """``utamp.search.solve`` names the function, as it always has, although a submodule
    of that name exists: importing the submodule must not rebind the package's name."""

    def __setattr__(self, name: str, value) -> None:
        if name == "solve" and isinstance(value, types.ModuleType):
            return                       # the submodule stays reachable in sys.modules
        super().__setattr__(name, value)


sys.modules[__name__].__class__ = _Package
