"""The planner's errors and exit codes, defined in :mod:`utamp.errors` (kept importable here)."""

from ..errors import (
                      EXIT_INCOMPLETE,
                      EXIT_INPUT_ERROR,
                      EXIT_OUT_OF_MEMORY,
                      EXIT_OUT_OF_TIME,
                      EXIT_PLAN_FOUND,
                      EXIT_PLAN_INVALID,
                      EXIT_UNSOLVABLE,
                      EXIT_UNSUPPORTED,
                      EXIT_USAGE,
                      PDDLError,
                      PlanningError,
                      UnsupportedFeature,
)

__all__ = ["EXIT_INCOMPLETE", "EXIT_INPUT_ERROR", "EXIT_OUT_OF_MEMORY", "EXIT_OUT_OF_TIME",
           "EXIT_PLAN_FOUND", "EXIT_PLAN_INVALID", "EXIT_UNSOLVABLE", "EXIT_UNSUPPORTED",
           "EXIT_USAGE", "PDDLError", "PlanningError", "UnsupportedFeature"]
