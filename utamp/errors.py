"""Every user-facing error of utamp and the exit code the CLI returns for each outcome.

One module for the planner, the scene loader and the CLI (``utamp.search.errors`` re-exports
it). Exit codes (docs/cli.md): 0 plan found, 1 plan invalid or a failed check, 2 usage,
11 unsolvable, 12 search incomplete, 22 out of memory, 23 out of time, 31 bad input, 34 an
unsupported PDDL feature, 35 an internal error (a bug).
"""

from __future__ import annotations

import time

EXIT_PLAN_FOUND = 0
EXIT_PLAN_INVALID = 1
EXIT_USAGE = 2
EXIT_UNSOLVABLE = 11
EXIT_INCOMPLETE = 12
EXIT_OUT_OF_MEMORY = 22
EXIT_OUT_OF_TIME = 23
EXIT_INPUT_ERROR = 31
EXIT_UNSUPPORTED = 34
EXIT_CRITICAL = 35      # a bug of utamp's, never the input's fault (FD: driver critical error)


class PlanningError(Exception):
    """Base class: a problem in what the user gave us, never a bug of ours."""

    exit_code = EXIT_INPUT_ERROR

    def __init__(self, message: str, path: str | None = None, line: int = 0, col: int = 0):
        self.message = message
        self.path = path or "<string>"
        self.line = line
        self.col = col
        super().__init__(self.format())

    def format(self) -> str:
        where = self.path
        if self.line:
            where += f":{self.line}:{self.col}"
        return f"{where}: {self.message}"


class PDDLError(PlanningError):
    """Malformed PDDL: syntax, unknown names, arity, types (exit 31)."""

    exit_code = EXIT_INPUT_ERROR


class UnsupportedFeature(PlanningError):
    """Valid PDDL that uses a feature utamp does not support (exit 34)."""

    exit_code = EXIT_UNSUPPORTED


class OutOfTime(Exception):
    """The time limit passed before the search began (while grounding or translating).
    Not an input error: ``solve`` turns it into the status "timeout" (exit 23)."""

    def __init__(self, stage: str):
        self.stage = stage
        super().__init__(f"the time limit was reached while {stage}")


def check_deadline(deadline: float | None, stage: str) -> None:
    """Raise :class:`OutOfTime` once ``time.perf_counter()`` has passed ``deadline``."""
    if deadline is not None and time.perf_counter() > deadline:
        raise OutOfTime(stage)
