"""utamp.search: a classical planner (PDDL parser, grounder, lazy GBFS with h_FF) in numba.

It knows nothing about robots; :mod:`utamp.domains` feeds it U-TAMP tasks.
"""

from ..errors import PDDLError, PlanningError, UnsupportedFeature
from .jit_notice import ensure_cache_folder

ensure_cache_folder()   # before numba is imported: a read-only install, no writable home
from .pddl import parse_domain, parse_problem  # noqa: E402
from .plan import Step  # noqa: E402
from .solve import SearchResult, solve  # noqa: E402
from .validate import ValidationResult, validate_plan  # noqa: E402

__all__ = ["PDDLError", "PlanningError", "SearchResult", "Step", "UnsupportedFeature",
           "ValidationResult", "parse_domain", "parse_problem", "solve", "validate_plan"]
