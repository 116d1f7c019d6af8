"""Suite files: one task a line, ``DOMAIN PROBLEM`` or ``PROBLEM`` with ``domain.pddl``
beside it; ``#`` starts a comment; ``$VAR`` and ``~`` expand; relative paths are relative to
the suite file. Errors name the file and the line."""

from __future__ import annotations

import hashlib
import os
import re
from dataclasses import dataclass
from pathlib import Path

from ..errors import PlanningError

_VAR = re.compile(r"\$(\w+)|\$\{(\w+)\}")


class SuiteError(PlanningError):
    """A suite file that cannot be read, or names a task that is not there (exit 31)."""


@dataclass(frozen=True)
class BenchTask:
    """One task of a sweep; its text travels with it, so workers need no shared disk."""

    name: str
    domain: str          # path, as resolved
    problem: str
    domain_text: str
    problem_text: str

    @property
    def sha(self) -> str:
        """What the store keys a task's content on: a rerun must mean the same task."""
        h = hashlib.sha256(self.domain_text.encode())
        h.update(b"\0")
        h.update(self.problem_text.encode())
        return h.hexdigest()[:16]


def _expand(word: str, path: str, line: int) -> str:
    def var(m: re.Match) -> str:
        name = m.group(1) or m.group(2)
        if name not in os.environ:
            raise SuiteError(f"${name} is not set (the suite's paths use it)", path, line, 1)
        return os.environ[name]
    return os.path.expanduser(_VAR.sub(var, word))


def _read(p: Path, path: str, line: int) -> str:
    try:
        return p.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise SuiteError(f"{p} does not exist", path, line, 1) from None
    except (OSError, UnicodeDecodeError) as exc:
        raise SuiteError(f"cannot read {p}: {exc}", path, line, 1) from None


def read_suite(path: str | Path) -> list[BenchTask]:
    """The tasks of one suite file, in its order."""
    src = Path(path)
    where = str(path)
    try:
        text = src.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise SuiteError("no such suite file", where) from None
    except IsADirectoryError:
        raise SuiteError("is a folder, not a suite file", where) from None
    except (OSError, UnicodeDecodeError) as exc:
        raise SuiteError(f"cannot read the suite: {exc}", where) from None
    base = src.resolve().parent
    tasks: list[BenchTask] = []
    seen: dict[str, int] = {}
    for no, raw in enumerate(text.splitlines(), 1):
        words = raw.split("#", 1)[0].split()
        if not words:
            continue
        if len(words) > 2:
            raise SuiteError(f"expected DOMAIN PROBLEM or PROBLEM, found {len(words)} words",
                             where, no, 1)
        files = [base / _expand(w, where, no) for w in words]
        problem = files[-1]
        domain = files[0] if len(files) == 2 else problem.parent / "domain.pddl"
        if len(files) == 1 and not domain.exists() and problem.exists():
            raise SuiteError(f"no domain.pddl beside {problem}: give DOMAIN PROBLEM", where,
                             no, 1)
        name = f"{problem.parent.name}/{problem.stem}"
        if name in seen:
            raise SuiteError(f"task {name} again (line {seen[name]} has it)", where, no, 1)
        seen[name] = no
        tasks.append(BenchTask(name, str(domain), str(problem),
                               _read(domain, where, no), _read(problem, where, no)))
    if not tasks:
        raise SuiteError("the suite lists no task", where)
    return tasks


def read_suites(paths: list[str]) -> list[BenchTask]:
    """Several suites as one sweep; a task name may appear once in all of them."""
    out: list[BenchTask] = []
    owner: dict[str, str] = {}
    for p in paths:
        for t in read_suite(p):
            if t.name in owner:
                raise SuiteError(f"task {t.name} is in {owner[t.name]} too", p)
            owner[t.name] = p
            out.append(t)
    return out
