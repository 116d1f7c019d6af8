"""hypothesis strategies for random small PDDL tasks, and brute-force reference semantics.

The reference functions below enumerate every parameter binding of the lifted actions: slow,
obviously correct, and sharing no code with utamp's grounder or search.
"""

from __future__ import annotations

from collections import deque
from dataclasses import dataclass
from itertools import product

from hypothesis import reject
from hypothesis import strategies as st


@dataclass(frozen=True)
class RandomTask:
    domain: str
    problem: str
    objects: tuple[str, ...]
    predicates: tuple[tuple[str, int], ...]
    actions: tuple  # (name, nparams, pre[(neg, pred, argidx)], neq pairs, add, dele)
    init: frozenset
    goal: tuple     # (neg, (pred, args))


def _atom_text(pred, args):
    return "(" + " ".join([pred, *args]) + ")"


@st.composite
def strips_tasks(draw, negative: bool = True):
    n_obj = draw(st.integers(1, 2))
    objects = tuple(f"o{i}" for i in range(n_obj))
    n_pred = draw(st.integers(1, 3))
    predicates = tuple((f"p{i}", draw(st.integers(0, 2))) for i in range(n_pred))
    actions = []
    for a in range(draw(st.integers(1, 4))):
        npar = draw(st.integers(0, 2))

        def atom(npar=npar):
            pred, ar = draw(st.sampled_from(predicates))
            if ar and not npar:
                return None
            return pred, tuple(draw(st.integers(0, npar - 1)) for _ in range(ar))

        pre = []
        for _ in range(draw(st.integers(0, 3))):
            at = atom()
            if at:
                pre.append((negative and draw(st.booleans()), *at))
        neq = [(0, 1)] if npar == 2 and draw(st.booleans()) else []
        add = [at for at in (atom() for _ in range(draw(st.integers(1, 2)))) if at]
        dele = [at for at in (atom() for _ in range(draw(st.integers(0, 2)))) if at]
        if not add:
            continue
        actions.append((f"a{a}", npar, tuple(pre), tuple(neq), tuple(add), tuple(dele)))
    if not actions:  # VAL rejects a domain without actions; keep every example checkable
        p0, ar0 = predicates[0]
        actions.append(("a9", ar0, (), (), ((p0, tuple(range(ar0))),), ()))
    ground_atoms = [(p, args) for p, ar in predicates for args in product(objects, repeat=ar)]
    init = frozenset(at for at in ground_atoms if draw(st.booleans()))
    goal = tuple((negative and draw(st.integers(0, 4)) == 0, draw(st.sampled_from(ground_atoms)))
                 for _ in range(draw(st.integers(1, 3))))
    return _render(objects, predicates, tuple(actions), init, goal)


def _render(objects, predicates, actions, init, goal) -> RandomTask:
    preds = " ".join("(" + " ".join([p, *(f"?x{i}" for i in range(ar))]) + ")"
                     for p, ar in predicates)
    acts = []
    for name, npar, pre, neq, add, dele in actions:
        def lit(pred, args):
            return "(" + " ".join([pred, *(f"?v{i}" for i in args)]) + ")"
        conds = [f"(not {lit(p, a)})" if neg else lit(p, a) for neg, p, a in pre]
        conds += [f"(not (= ?v{i} ?v{j}))" for i, j in neq]
        effs = [lit(p, a) for p, a in add] + [f"(not {lit(p, a)})" for p, a in dele]
        params = " ".join(f"?v{i}" for i in range(npar))
        acts.append(f"(:action {name} :parameters ({params})\n"
                    f"  :precondition (and {' '.join(conds)})\n  :effect (and {' '.join(effs)}))")
    domain = ("(define (domain rnd) (:requirements :strips :negative-preconditions :equality)\n"
              f"(:predicates {preds})\n" + "\n".join(acts) + ")\n")
    goals = [f"(not {_atom_text(*g)})" if neg else _atom_text(*g) for neg, g in goal]
    problem = (f"(define (problem rp) (:domain rnd) (:objects {' '.join(objects)})\n"
               f"(:init {' '.join(_atom_text(*a) for a in sorted(init))})\n"
               f"(:goal (and {' '.join(goals)})))\n")
    return RandomTask(domain, problem, objects, predicates, actions, init, goal)


# ---- brute-force semantics -------------------------------------------------------------------


def _instances(task: RandomTask):
    for name, npar, pre, neq, add, dele in task.actions:
        for b in product(task.objects, repeat=npar):
            if any(b[i] == b[j] for i, j in neq):
                continue
            g = [(neg, (p, tuple(b[i] for i in a))) for neg, p, a in pre]
            yield (name, b, g, [(p, tuple(b[i] for i in a)) for p, a in add],
                   [(p, tuple(b[i] for i in a)) for p, a in dele])


def goal_holds(task: RandomTask, state: frozenset) -> bool:
    return all((atom in state) != neg for neg, atom in task.goal)


def successors(task: RandomTask, state: frozenset):
    for name, b, pre, add, dele in _instances(task):
        if all((atom in state) != neg for neg, atom in pre):
            yield "(" + " ".join([name, *b]) + ")", frozenset((state - set(dele)) | set(add))


def bfs(task: RandomTask, limit: int = 20000) -> tuple[bool, list[frozenset]]:
    """(solvable, reachable states in BFS order); exhaustive below ``limit`` states."""
    seen = {task.init}
    order = [task.init]
    queue = deque([task.init])
    solvable = False
    while queue:
        s = queue.popleft()
        if goal_holds(task, s):
            solvable = True
        for _, t in successors(task, s):
            if t not in seen:
                if len(seen) >= limit:
                    # too large for the brute-force oracle: not a case these tests can
                    # judge (hypothesis draws another; it once drew 3 objects, 15 facts)
                    reject()
                seen.add(t)
                order.append(t)
                queue.append(t)
    return solvable, order


def relaxed_solvable(task: RandomTask, state: frozenset) -> bool:
    """Delete relaxation with negative conditions as complement facts, as utamp compiles them."""
    atoms = {(p, args) for p, ar in task.predicates for args in product(task.objects, repeat=ar)}
    reach = {("+", a) for a in state} | {("-", a) for a in atoms - state}
    changed = True
    while changed:
        changed = False
        for _, _, pre, add, dele in _instances(task):
            if all(("-" if neg else "+", atom) in reach for neg, atom in pre):
                new = {("+", a) for a in add} | {("-", d) for d in dele if d not in add}
                if not new <= reach:
                    reach |= new
                    changed = True
    return all(("-" if neg else "+", atom) in reach for neg, atom in task.goal)
