"""An independent plan validator: replays a plan on the *lifted* actions.

It shares only the parser with the planner, never the grounded arrays, so a bug in grounding
or search cannot hide itself. It reports the first failing step and why.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

from ..errors import PDDLError
from .pddl import Atom, Domain, Literal, Problem

State = frozenset


@dataclass
class ValidationResult:
    valid: bool
    message: str
    failed_step: int | None = None          # 1-based; None when the plan ran to its end
    steps: int = 0
    unsatisfied_goals: list[str] = field(default_factory=list)

    def __bool__(self) -> bool:
        return self.valid


def read_plan(source: str | Path | list) -> list[tuple[str, tuple[str, ...], int]]:
    """Plan steps ``(name, args, line)`` from IPC text (``(a x y)`` lines, ``;`` comments)."""
    if isinstance(source, list):
        text, path = "\n".join(map(str, source)), "<plan>"
    elif isinstance(source, Path) or "(" not in source:
        path = str(source)
        try:
            # bytes that are not UTF-8 are fine in a comment; in a step they are named
            text = Path(source).read_bytes().decode("utf-8", errors="replace")
        except OSError as exc:
            raise PDDLError(f"cannot read plan file: {exc.strerror}", path) from None
    else:
        text, path = source, "<plan>"
    steps = []
    for lineno, raw in enumerate(text.splitlines(), start=1):
        line = raw.split(";", 1)[0].strip()
        if not line:
            continue
        if ":" in line.split("(", 1)[0]:          # "0: (action ...)" numbered plans
            line = line.split(":", 1)[1].strip()
        line = line.split("[", 1)[0].strip()     # "(action ...) [1]" durations
        if not (line.startswith("(") and line.endswith(")")):
            col = raw.find(line) + 1
            raise PDDLError(f"expected a plan step '(action arg ...)', found {line!r}",
                            path, lineno, col)
        if any(_bad_char(c) for c in line):
            bad = next(i for i, c in enumerate(raw) if _bad_char(c))
            raise PDDLError("not plan text: an undecodable or control character in a step",
                            path, lineno, bad + 1)
        words = line[1:-1].lower().split()
        if not words:
            raise PDDLError("empty plan step '()'", path, lineno, raw.find("(") + 1)
        steps.append((words[0], tuple(words[1:]), lineno))
    return steps


def _bad_char(c: str) -> bool:
    """Undecodable (U+FFFD) or a control character other than a tab."""
    return c == "\ufffd" or (ord(c) < 32 and c != "\t") or c == "\x7f"


def _holds(lit: Literal, binding: dict[str, str], state: State) -> bool:
    args = tuple(binding.get(a, a) for a in lit.atom.args)
    if lit.atom.pred == "=":
        true = args[0] == args[1]
    else:
        true = (lit.atom.pred, args) in state
    return true != lit.negated


def _show(lit: Literal, binding: dict[str, str]) -> str:
    a = Atom(lit.atom.pred, tuple(binding.get(x, x) for x in lit.atom.args))
    return str(Literal(a, lit.negated))


def validate_plan(domain: Domain, problem: Problem, plan) -> ValidationResult:
    """Replay ``plan`` (a path, IPC text, or list of step strings) from the initial state."""
    steps = read_plan(plan)
    state: State = frozenset((a.pred, a.args) for a in problem.init)
    for i, (name, args, _line) in enumerate(steps, start=1):
        act = domain.action(name)
        where = f"step {i} ({name}{' ' if args else ''}{' '.join(args)})"
        if act is None:
            return ValidationResult(False, f"{where}: unknown action {name!r}", i, i - 1)
        if len(args) != len(act.params):
            return ValidationResult(False, f"{where}: {name!r} takes {len(act.params)} "
                                           f"arguments, got {len(args)}", i, i - 1)
        binding = {}
        for p, ts, obj in zip(act.params, act.param_types, args, strict=True):
            if obj not in problem.objects:
                return ValidationResult(False, f"{where}: unknown object {obj!r}", i, i - 1)
            if not (problem.objects[obj] & ts):
                return ValidationResult(False, f"{where}: {obj!r} is not of type "
                                               f"{' or '.join(sorted(ts))} for {p}", i, i - 1)
            binding[p] = obj
        for lit in act.pre:
            if not _holds(lit, binding, state):
                return ValidationResult(False, f"{where}: precondition {_show(lit, binding)} "
                                               "does not hold", i, i - 1)
        dels = {(a.pred, tuple(binding.get(x, x) for x in a.args)) for a in act.delete}
        adds = {(a.pred, tuple(binding.get(x, x) for x in a.args)) for a in act.add}
        state = frozenset((state - dels) | adds)
    missing = [_show(g, {}) for g in problem.goal if not _holds(g, {}, state)]
    if missing:
        return ValidationResult(False, f"the plan ends without reaching the goal: "
                                       f"{', '.join(missing)} not satisfied", None, len(steps),
                                missing)
    return ValidationResult(True, f"plan valid: {len(steps)} steps reach the goal", None,
                            len(steps))
