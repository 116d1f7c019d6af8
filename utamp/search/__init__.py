"""utamp.search: a classical planner (PDDL parser, grounder, lazy GBFS with h_FF) in numba.

It knows nothing about robots; :mod:`utamp.domains` feeds it U-TAMP tasks.
"""

from ..errors import PDDLError, PlanningError, UnsupportedFeature
from .pddl import parse_domain, parse_problem
from .plan import Step
from .solve import SearchResult, solve
from .validate import ValidationResult, validate_plan

__all__ = ["PDDLError", "PlanningError", "SearchResult", "Step", "UnsupportedFeature",
           "ValidationResult", "parse_domain", "parse_problem", "solve", "validate_plan"]
