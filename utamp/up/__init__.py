"""utamp as a unified-planning engine: ``OneshotPlanner(name="utamp")`` after ``import utamp.up``.

The engine writes the UP problem as PDDL text (:mod:`utamp.up.pddl`, not UP's
``PDDLWriter``, which enumerates every grounding of every fluent), plans with
:func:`utamp.search.solve` in this process, and returns a ``PlanGenerationResult`` whose
``SequentialPlan`` holds the problem's own actions and objects. Needs
``pip install utamp[up]``.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from typing import IO, Any

try:
    import unified_planning as up
    from unified_planning.engines import Credits, Engine, OptimalityGuarantee
    from unified_planning.engines import PlanGenerationResultStatus as Status
    from unified_planning.engines.mixins import OneshotPlannerMixin
    from unified_planning.engines.results import LogLevel, LogMessage, PlanGenerationResult
    from unified_planning.environment import get_environment
    from unified_planning.model import ProblemKind
    from unified_planning.plans import ActionInstance, SequentialPlan
except ImportError as exc:  # pragma: no cover - depends on the installed extras
    raise ImportError("utamp.up needs unified-planning: pip install 'utamp[up]'") from exc

from ..errors import PlanningError
from .pddl import write

ENGINE_NAME = "utamp"

_CREDITS = Credits(
    name="utamp",
    author="the utamp developers",
    contact="see the project's README",
    website="https://pypi.org/project/utamp/",
    license="MIT",
    short_description="Lazy greedy best-first search with h_FF and preferred operators, "
                      "written in numba, on Fast Downward's finite-domain translation.",
    long_description="utamp's classical planner: its own grounder and finite-domain "
                     "translation, and lazy GBFS with the FF heuristic and preferred "
                     "operators. Satisficing, unit cost.",
)

# utamp.search's statuses, as UP names them. The search is complete, so an exhausted
# state space proves the problem unsolvable.
_STATUS = {
    "solved": Status.SOLVED_SATISFICING,
    "unsolvable": Status.UNSOLVABLE_PROVEN,
    "timeout": Status.TIMEOUT,
    "memory": Status.MEMOUT,
}


class UtampPlanner(OneshotPlannerMixin, Engine):
    """A oneshot, satisficing planner for classical problems (typing, negative conditions,
    equality). ``encoding`` and ``memory_limit_mb`` pass through to ``utamp.search.solve``."""

    def __init__(self, encoding: str = "fdr", memory_limit_mb: float | None = None,
                 **kwargs: Any) -> None:
        Engine.__init__(self)
        OneshotPlannerMixin.__init__(self)
        self._encoding = encoding
        self._memory_limit_mb = memory_limit_mb

    @property
    def name(self) -> str:
        return ENGINE_NAME

    @staticmethod
    def supported_kind() -> ProblemKind:
        kind = ProblemKind(version=2)
        kind.set_problem_class("ACTION_BASED")
        kind.set_typing("FLAT_TYPING")
        kind.set_typing("HIERARCHICAL_TYPING")
        kind.set_conditions_kind("NEGATIVE_CONDITIONS")
        kind.set_conditions_kind("EQUALITIES")
        return kind

    @staticmethod
    def supports(problem_kind: ProblemKind) -> bool:
        return problem_kind <= UtampPlanner.supported_kind()

    @staticmethod
    def satisfies(optimality_guarantee: OptimalityGuarantee) -> bool:
        return optimality_guarantee == OptimalityGuarantee.SATISFICING

    @staticmethod
    def get_credits(**kwargs: Any) -> Credits:
        return _CREDITS

    def _solve(self, problem: up.model.AbstractProblem,
               heuristic: Callable[..., float | None] | None = None,
               timeout: float | None = None,
               output_stream: IO[str] | None = None) -> PlanGenerationResult:
        from ..search import solve
        logs: list[LogMessage] = []
        if heuristic is not None:
            logs.append(LogMessage(LogLevel.WARNING,
                                   "utamp ignores the heuristic argument: it searches "
                                   "with its own h_FF"))
        t0 = time.perf_counter()
        try:
            written = write(problem)
        except PlanningError as exc:
            logs.append(LogMessage(LogLevel.ERROR, f"utamp: {exc}"))
            return PlanGenerationResult(Status.UNSUPPORTED_PROBLEM, None, self.name,
                                        log_messages=logs)
        names = written.names.item
        t1 = time.perf_counter()
        try:
            res = solve(written.domain, written.problem, time_limit=timeout,
                        memory_limit_mb=self._memory_limit_mb, encoding=self._encoding)
        except PlanningError as exc:
            # the written PDDL is something utamp's parser does not take: say what.
            logs.append(LogMessage(LogLevel.ERROR, f"utamp: {exc}"))
            return PlanGenerationResult(Status.UNSUPPORTED_PROBLEM, None, self.name,
                                        log_messages=logs)
        t2 = time.perf_counter()
        status = _STATUS.get(res.status, Status.INTERNAL_ERROR)
        plan = None
        if res.status == "solved":
            plan = SequentialPlan([
                ActionInstance(names[step.name.lower()],
                               tuple(problem.environment.expression_manager.ObjectExp(
                                   names[a.lower()]) for a in step.args))
                for step in res.steps], problem.environment)
        if output_stream is not None:
            output_stream.write(f"utamp: {res.status}, {len(res.steps)} steps, "
                                f"{res.stats.get('expanded', 0)} expanded\n")
        stats = {k: str(v) for k, v in res.stats.items()
                 if isinstance(v, (int, float, str))}
        stats.update(write_s=str(t1 - t0), utamp_solve_s=str(t2 - t1))
        return PlanGenerationResult(status, plan, self.name, metrics=stats,
                                    log_messages=logs or None)


def register() -> None:
    """Add the engine to UP's factory (idempotent): ``import utamp.up`` calls it."""
    factory = get_environment().factory
    if ENGINE_NAME not in factory.engines:
        factory.add_engine(ENGINE_NAME, __name__, "UtampPlanner")


register()
