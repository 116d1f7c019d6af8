"""``solve``: parse, ground and search in one call; the library's entry point."""

from __future__ import annotations

import dataclasses
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

from ..errors import OutOfTime, check_deadline
from .agenda import StageOps
from .ground import ground_actions, strips_task
from .pddl import Domain, Problem, parse_domain, parse_problem
from .plan import PlanOutcome, Step
from .task import GroundTask


@dataclass
class SearchResult(PlanOutcome):
    """``status`` is "solved", "unsolvable", "timeout" or "memory"; ``steps`` the plan as
    (action, arguments) steps, ``plan`` the same as IPC lines."""

    status: str
    steps: list[Step]
    stats: dict = field(default_factory=dict)
    task: GroundTask | None = field(default=None, repr=False)
    ops: list[int] = field(default_factory=list, repr=False)   # the plan as task's operators

    def plan_text(self) -> str:
        """The plan in IPC format, one action a line, then its (unit) cost."""
        lines = [*self.plan, f"; cost = {len(self.plan)} (unit cost)"]
        return "\n".join(lines) + "\n"


ENCODINGS = ("fdr", "strips")


def ground_task(dom: Domain, prob: Problem, encoding: str = "fdr",
                deadline: float | None = None) -> GroundTask:
    """The search's task: finite-domain variables (``"fdr"``, as Fast Downward's translator
    builds them) or STRIPS facts with complement facts (``"strips"``). ``deadline`` (a
    ``time.perf_counter()`` value) raises :class:`~utamp.errors.OutOfTime` when passed."""
    if encoding not in ENCODINGS:
        raise ValueError(f"unknown encoding {encoding!r}: choose one of {', '.join(ENCODINGS)}")
    g = ground_actions(dom, prob, deadline)
    if encoding == "strips":
        return strips_task(g)
    from .fdr import translate, warm_up
    jit = warm_up()  # numba load/compile of the translation, once a process
    t0 = time.perf_counter()
    fdr = translate(dom, g, deadline=deadline)
    check_deadline(deadline, "translating")
    if fdr.conditional_effects:
        # a delete with no precondition on a many-valued variable: FD writes a conditional
        # effect, which utamp's search does not run; the STRIPS encoding is exact there
        task = strips_task(g)
        task.stats["encoding_note"] = (f"fdr needs {fdr.conditional_effects} conditional "
                                       "effects; searched the strips encoding")
        return task
    task = fdr.ground_task()
    task.stats.update(g.stats, translate_s=time.perf_counter() - t0, translate_jit_s=jit)
    return task


def solve(domain: str | Path | Domain, problem: str | Path | Problem, *, heuristic: str = "ff",
          preferred: bool = True, time_limit: float | None = None,
          memory_limit_mb: float | None = None, progress: bool = False,
          encoding: str = "fdr", agenda: list[list[str]] | None = None,
          lookahead: int = 0, items: list[list[str]] | None = None,
          plain_first: float = 0.0, plain_max_h: int | None = None,
          clobbers_last: bool = False, proof: Callable[[], str] | None = None,
          improve: float = 0.0, stage_ops: StageOps | None = None) -> SearchResult:
    """Plan for ``problem`` in ``domain`` (paths, PDDL text, or parsed objects).

    ``encoding`` picks the task the search runs on: ``"fdr"`` (default; Fast Downward's
    finite-domain translation, built in-house) or ``"strips"`` (facts with complement
    facts). ``agenda``: goal atoms in stages (utamp.search.agenda), searched for stage by
    stage first; when a stage finds no plan, the whole goal is searched for at once, as
    without it. ``lookahead`` > 0 adds YAHSP's lookahead states to the search and
    shortens the plan found (utamp.search.shorten); 0 (the default) is Fast Downward's
    search exactly. ``clobbers_last``: the operators that take away what a goal's
    operators need tried after the others (utamp.search.order; scenes: on, PDDL input:
    off, Fast Downward's order). ``items``: a finer agenda (one stage per goal object), tried first
    when the agenda has one stage; when it finds no plan, the whole goal's search runs
    for the time left. Raises
    :class:`~utamp.errors.PDDLError` / ``UnsupportedFeature`` on bad input; every other
    outcome, unsolvable included, is a status of the result. With ``lookahead`` and
    ``plain_first`` seconds, the search without the lookahead runs first for that long, and
    the lookahead's only when it has not ended (scenes: ``PLAIN_S``), and not at all when
    the initial state's h_FF is ``plain_max_h`` or more (scenes: ``PLAIN_MAX_H``;
    ``stats.plain_skipped_h``); ``proof``, the caller's own way to show there is no plan,
    is asked then, before the lookahead's search: its answer, if not "", is the reason of
    an "unsolvable" result (scenes: the goal on fewer objects,
    utamp.execution.explain.projected_conflict). ``improve`` > 0: the plan found is made
    shorter (utamp.search.neighbourhood: action elimination and the plan's neighbourhood
    searched ever deeper) in at most ``improve`` states a depth for each state the search
    evaluated (scenes: ``IMPROVE_SHARE``; 0, the default, keeps Fast Downward's plan).
    ``stage_ops``: the operators each stage of ``agenda`` or ``items`` searches over first
    (utamp.search.agenda.staged; scenes: utamp.execution.rounds.stage_ops).
    """
    t0 = time.perf_counter()
    dom = domain if isinstance(domain, Domain) else parse_domain(domain)
    prob = problem if isinstance(problem, Problem) else parse_problem(problem, dom)
    t1 = time.perf_counter()
    try:
        task = ground_task(dom, prob, encoding,
                           None if time_limit is None else t0 + time_limit)
    except OutOfTime as exc:
        return SearchResult("timeout", [], dict(parse_s=t1 - t0, reason=str(exc),
                                                total_s=time.perf_counter() - t0))
    if clobbers_last:
        from .order import clobbers_last as reorder
        task = reorder(task)
    t2 = time.perf_counter()
    deadline = None if time_limit is None else t0 + time_limit
    how = _How(heuristic, preferred, memory_limit_mb, progress, stage_ops)
    if not lookahead:
        res = _search(task, how, agenda, None, 0, deadline)
    elif plain_first <= 0:
        res = _search(task, how, agenda, items, lookahead, deadline)
    else:
        # the plain search first: on small and medium tasks its plans are the shorter (a
        # tower of two: 4 steps, the lookahead's 8; the paper's tasks, before the scenes'
        # operator order: 34 and 47 against 54 and 61); then the lookahead, for the time
        # left. Not from a far initial state, where it does not end in time (PLAIN_MAX_H)
        h0 = _initial_h(task) if plain_max_h is not None else None
        far = h0 is not None and h0 >= plain_max_h
        if far:
            res = SearchResult("timeout", [], dict(plain_skipped_h=h0), task)
        else:
            end = time.perf_counter() + plain_first
            res = _search(task, how, agenda, None, 0,
                          end if deadline is None else min(end, deadline))
        if res.status == "timeout" and (deadline is None or time.perf_counter() < deadline):
            tp = time.perf_counter()
            why = proof() if proof is not None else ""
            if why:
                res = SearchResult("unsolvable", [], {**res.stats, "reason": why,
                                                      "proved": "proof",
                                                      "proof_s": time.perf_counter() - tp},
                                   task)
            else:
                res = _search(task, how, agenda, items, lookahead, deadline)
                res.stats.update(dict(plain_skipped_h=h0) if far else
                                 dict(lookahead_after_s=plain_first))
    if improve > 0 and res.solved and res.ops and (
            deadline is None or time.perf_counter() < deadline):
        res = _improved(res, task, improve)
    tr = float(task.stats.get("translate_s", 0.0))
    jit = float(task.stats.get("translate_jit_s", 0.0))
    res.stats["jit_s"] = res.stats.get("jit_s", 0.0) + jit
    res.stats.update(parse_s=t1 - t0, ground_s=t2 - t1 - tr - jit, translate_s=tr,
                     total_s=time.perf_counter() - t0)
    for k in ("encoding", "encoding_note", "variables"):
        if k in task.stats:
            res.stats[k] = task.stats[k]
    return res


def _improved(res: SearchResult, task: GroundTask, share: float) -> SearchResult:
    """``res`` with its plan made shorter (utamp.search.neighbourhood) in at most ``share``
    neighbourhood states a depth for each state the search evaluated (the search's own
    branching foreseeing depth 1), and what that did in its stats (``improved_from``,
    ``improve_s``, ``improve_depth``)."""
    from .neighbourhood import NEIGHBOURHOOD_STATES, improve
    st = res.stats
    evaluated = int(st.get("evaluated") or 0)
    branching = st.get("generated", 0) / max(st.get("expanded") or 0, 1)
    limit = min(NEIGHBOURHOOD_STATES, int(share * evaluated))
    ops, got = improve(task, res.ops, max_states=max(limit, 1), branching=branching)
    stats = {**st, "improved_from": got["improve_from"], "improve_s": got["improve_s"],
             "improve_depth": got["improve_depth"]}
    if len(ops) >= len(res.ops):
        return dataclasses.replace(res, stats=stats)
    return SearchResult("solved", [Step(*task.op_step(o)) for o in ops], stats, task, ops)


def _initial_h(task: GroundTask) -> int | None:
    """h_FF of the initial state (None: a dead end), as the search would evaluate it."""
    if task.relaxed_unsolvable:
        return None
    from .heuristic import evaluate_facts
    return evaluate_facts(task, task.init, "ff")[0]


@dataclass(frozen=True)
class _How:
    """The search's settings that every search of one ``solve`` shares."""

    heuristic: str
    preferred: bool
    memory_limit_mb: float | None
    progress: bool
    stage_ops: StageOps | None = None


def _search(task: GroundTask, how: _How, agenda: list[list[str]] | None,
            items: list[list[str]] | None, lookahead: int,
            deadline: float | None) -> SearchResult:
    """One planning of ``task``: the agenda's stages (compared with the whole goal's
    search when found quickly), else the whole goal at once, or, with ``items``,
    ``items``' stages first (their plan kept: the whole goal's lookahead search, given
    twice their time, found a shorter plan on none of the benchmark tables, docs/search.md);
    a staged search that finds no plan gives way to the whole goal's search for the time
    left, then without the lookahead, and ``items`` is not tried."""
    def left() -> float | None:
        return None if deadline is None else deadline - time.perf_counter()

    def whole(limit: float | None, ahead: int = lookahead) -> SearchResult:
        return solve_task(task, heuristic=how.heuristic, preferred=how.preferred,
                          time_limit=limit, memory_limit_mb=how.memory_limit_mb,
                          progress=how.progress, lookahead=ahead)

    def staged(stages: list[list[str]]) -> SearchResult | None:
        return _solve_agenda(task, stages, how.heuristic, how.preferred,
                             how.memory_limit_mb, left(), lookahead, how.stage_ops)

    res = None
    failed = False          # a stage found no plan: a dead end, or items that cannot all hold
    if agenda and len(agenda) > 1 and not task.relaxed_unsolvable:
        t0 = time.perf_counter()
        res = staged(agenda)
        failed = res is None
        if res is not None and _spent(res) <= AGENDA_COMPARE_S:
            res = _shorter(res, task, how, lookahead, left())
            res.stats["total_s"] = time.perf_counter() - t0
    if res is None and items and len(items) > 1 and not (failed or task.relaxed_unsolvable):
        res = staged(items) or whole(left(), 0)
        res.stats["items_first"] = True
    # after a failed stage, the whole goal without the lookahead: most often its proof is an
    # exhausted space, where lookahead states only cost (random_default_scene(40)'s proof:
    # 18.5 s with them and the stages per object, 11.7 s without, bench/run_defaults.py)
    return res if res is not None else whole(left(), 0 if failed else lookahead)


# a staged plan found within this many seconds is compared with the whole goal's search,
# given twice that time, and the shorter plan kept: staging halves tower plans, but on
# Towers of Hanoi it made them 6-40% longer (docs/search.md)
AGENDA_COMPARE_S = 0.5
# scenes' ``plain_first``: the plain search runs this long first and the lookahead only
# when it has not ended: dinner-for-two-panda's plain plan, the one it always had, executes; the
# lookahead's, as long, put a glass where the Panda's wrist met the turnips beside it
PLAIN_S = 0.5
# scenes' ``plain_max_h``: no plain search first when the initial state's h_FF is this or
# more. Of the benchmark tables and random tables measured, every plain search that ended
# within PLAIN_S began at h_FF 32 or less (non-monotonic:8: 32, 0.51 s); kitchen:3 (36)
# took 0.66 s; from 48 on (non-monotonic:12, kitchen:6-12, sort-clutter:12+) none ended
# in 3 s. Towers of Hanoi's relaxed plans are short (13 at 12 discs): it keeps the plain
# search its plans need (docs/search.md, "Lookahead")
PLAIN_MAX_H = 40
# scenes' ``improve``: the plan made shorter in a neighbourhood of at most this many
# states a depth for each state the search evaluated (docs/search.md, "Plan
# improvement"). A neighbourhood state costs about 0.5 us where an evaluation costs
# 15-30 us on the paper's tasks: at most about a fifth of the search's time there.
# green-blocks: 34 steps -> 30 (+3 ms), kitchen-panda 58 -> 48 (kitchen 52); a step of a real
# arm takes seconds
IMPROVE_SHARE = 10.0


def _spent(res: SearchResult) -> float:
    """Seconds a search took, numba's first load (``jit_s``) aside."""
    return res.stats.get("total_s", 0.0) - res.stats.get("jit_s", 0.0)


def _shorter(staged: SearchResult, task: GroundTask, how: _How, lookahead: int,
             left: float | None) -> SearchResult:
    """The staged plan, or the whole goal's plan when that search finds a shorter one in
    twice the staged search's time (and within ``left`` seconds)."""
    budget = max(0.05, 2 * _spent(staged))
    if left is not None:
        budget = min(budget, left)
    if budget <= 0:
        return staged
    whole = solve_task(task, heuristic=how.heuristic, preferred=how.preferred,
                       time_limit=budget, memory_limit_mb=how.memory_limit_mb,
                       lookahead=lookahead)
    if whole.solved and len(whole.steps) < len(staged.steps):
        whole.stats["agenda_longer"] = len(staged.steps)     # the staged plan's length
        return whole
    staged.stats["agenda_compared"] = len(whole.steps) if whole.solved else None
    return staged


def _solve_agenda(task: GroundTask, agenda: list[list[str]], heuristic: str,
                  preferred: bool, memory_limit_mb: float | None,
                  time_limit: float | None, lookahead: int = 0,
                  stage_ops: StageOps | None = None) -> SearchResult | None:
    """The plan of the staged searches (utamp.search.agenda), or None."""
    from .agenda import staged
    from .lazy_search import lazy_gbfs, warm_up
    t0 = time.perf_counter()
    jit = warm_up()
    got = staged(task, agenda, lambda sub, left: lazy_gbfs(
        sub, heuristic=heuristic, preferred=preferred, time_limit=left,
        memory_limit_mb=memory_limit_mb, lookahead=lookahead), time_limit, stage_ops)
    if got is None:
        return None
    plan, stats = got
    if lookahead > 0:            # the stages' plans shortened as one
        from .shorten import shorten
        stats["plan_found"] = len(plan)
        plan = shorten(task, plan)
    stats.update(_task_stats(task), jit_s=stats.get("jit_s", 0.0) + jit,
                 total_s=time.perf_counter() - t0)
    return SearchResult("solved", [Step(*task.op_step(o)) for o in plan], stats, task, plan)


def _task_stats(task: GroundTask) -> dict:
    """What every search of ``task`` reports of the task itself."""
    return dict(parse_s=0.0, ground_s=0.0, ground_actions=task.n_ops, facts=task.n_facts,
                reachable_actions=task.stats.get("reachable_actions", task.n_ops))


def solve_task(task: GroundTask, *, heuristic: str = "ff", preferred: bool = True,
               time_limit: float | None = None, memory_limit_mb: float | None = None,
               progress: bool = False, lookahead: int = 0) -> SearchResult:
    """Search an already grounded task (from :func:`ground` or :func:`read_sas`);
    ``lookahead`` as in :func:`solve`."""
    t0 = time.perf_counter()
    stats = _task_stats(task)
    if task.relaxed_unsolvable:
        stats.update(search_s=0.0, expanded=0, evaluated=0, generated=0,
                     reason="the goal is unreachable even ignoring delete effects")
        return SearchResult("unsolvable", [], stats, task)
    from .lazy_search import lazy_gbfs, warm_up  # numba: loaded when first searching
    stats["jit_s"] = warm_up()  # numba load/compile, once a process; not search time
    remaining = None if time_limit is None else max(0.0, time_limit)
    out = lazy_gbfs(task, heuristic=heuristic, preferred=preferred, time_limit=remaining,
                    memory_limit_mb=memory_limit_mb, progress=progress, lookahead=lookahead)
    stats.update(out.stats)
    if out.status == "unsolvable":
        stats["reason"] = "the search exhausted the reachable state space"
    stats["total_s"] = time.perf_counter() - t0
    return SearchResult(out.status, [Step(*task.op_step(o)) for o in out.plan], stats, task,
                        list(out.plan))
