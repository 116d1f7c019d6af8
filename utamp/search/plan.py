"""Plans as structured steps: an action schema's name and its object arguments.

The search hands plans on as :class:`Step` values; IPC text (``(pick b1 t1 ...)``) is made
only where a plan leaves the program: the CLI, plan files, VAL.
"""

from __future__ import annotations

from typing import NamedTuple


class Step(NamedTuple):
    """One ground action of a plan; ``str()`` gives its IPC text."""

    name: str
    args: tuple[str, ...]

    def __str__(self) -> str:
        return "(" + " ".join((self.name, *self.args)) + ")"

    @classmethod
    def parse(cls, text: str) -> Step:
        """``"(pick b1 t1)"`` -> ``Step("pick", ("b1", "t1"))``."""
        words = text.strip().strip("()").split()
        if not words:
            raise ValueError(f"not a plan step: {text!r}")
        return cls(words[0], tuple(words[1:]))


def as_steps(plan) -> list[Step]:
    """Steps of a plan given as steps or as IPC lines (comments and blanks skipped)."""
    out = []
    for s in plan:
        if isinstance(s, str):
            s = s.split(";")[0].strip()
            if s:
                out.append(Step.parse(s))
        else:
            out.append(Step(s[0], tuple(s[1])))
    return out


def ipc_lines(steps) -> list[str]:
    """The plan's IPC lines, one per step."""
    return [str(s) for s in steps]


class PlanOutcome:
    """What a planner's result and a scene's solution share: a ``status`` ("solved",
    "unsolvable", "timeout", ...) and the plan as ``steps``; ``solved`` and ``plan`` (IPC
    lines) read them. Mixed into dataclasses that declare the two fields."""

    status: str
    steps: list[Step]

    @property
    def solved(self) -> bool:
        return self.status == "solved"

    @property
    def plan(self) -> list[str]:
        """The plan as IPC lines."""
        return ipc_lines(self.steps)
