"""Lifted mutex invariants by guess and check (Helmert 2009, AIJ 173, §5).

An invariant is a set of *parts*, each a predicate whose arguments are the invariant's
parameters (ints) and at most one *counted* position (``COUNTED``). It claims: for every
binding of the parameters, at most one atom matching one of its parts is true. Candidates
start as single predicates; a candidate is proved when no action can make it heavier (two
added atoms of one instance at once: *too heavy*) and every add effect it covers is
*balanced* by a delete effect of the same instance that the action is guaranteed to make.
An unbalanced add effect refines the candidate with each of that action's delete effects
that could balance it. Proving is a small constraint problem over equalities of action
variables, objects and invariant parameters (:class:`_System`).

Fast Downward's translator runs the same algorithm (``invariant_finder.py``); this is an
independent implementation for the STRIPS fragment utamp parses (no conditional or
universal effects), with a deterministic order in place of FD's seeded random one (the
set of invariants proved does not depend on it, up to the candidate limit).
"""

from __future__ import annotations

import itertools
import time
from collections import deque
from dataclasses import dataclass

from .pddl import Domain

COUNTED = -1
Term = str | int
Pair = tuple[Term, Term]


@dataclass(frozen=True, order=True, slots=True)
class Part:
    """``pred`` with each argument an invariant parameter or ``COUNTED``."""

    pred: str
    args: tuple[int, ...]

    @property
    def arity(self) -> int:
        return len(self.args) - (COUNTED in self.args)

    def cover(self, args: tuple[str, ...]) -> list[Pair]:
        """Equalities that make the invariant's parameters those of the atom ``args``."""
        return [(p, a) for p, a in zip(self.args, args, strict=True) if p != COUNTED]


Invariant = frozenset  # of Part, at most one per predicate


def _parts(inv: Invariant) -> dict[str, Part]:
    """The invariant's parts by predicate (one part per predicate)."""
    return {part.pred: part for part in inv}


def _is_const(t: Term) -> bool:
    return isinstance(t, str) and not t.startswith("?")


def _classes(pairs) -> dict[Term, Term] | None:
    """Finest equivalence of ``pairs``: term -> representative (its object if it has one),
    or None when a class holds two different objects."""
    parent: dict[Term, Term] = {}

    def find(x: Term) -> Term:
        parent.setdefault(x, x)
        while parent[x] != x:
            parent[x] = parent[parent[x]]
            x = parent[x]
        return x

    for a, b in pairs:
        ra, rb = find(a), find(b)
        if ra != rb:
            parent[ra] = rb
    const: dict[Term, Term] = {}
    for t in list(parent):
        if _is_const(t):
            r = find(t)
            if const.setdefault(r, t) != t:
                return None
    return {t: const.get(find(t), find(t)) for t in parent}


class _System:
    """A conjunction of: disjunctions of equality conjunctions, disjunctions of
    inequalities, and terms that must not be equal to an object."""

    __slots__ = ("dnfs", "ineqs", "not_const")

    def __init__(self) -> None:
        self.dnfs: list[list[list[Pair]]] = []
        self.ineqs: list[list[Pair]] = []
        self.not_const: list[Term] = []

    def extend(self, other: _System) -> None:
        self.dnfs += other.dnfs
        self.ineqs += other.ineqs
        self.not_const += other.not_const

    def solvable(self) -> bool:
        for choice in itertools.product(*self.dnfs):
            rep = _classes(itertools.chain.from_iterable(choice))
            if rep is None:
                continue
            if any(_is_const(rep.get(t, t)) for t in self.not_const):
                continue
            if all(any(rep.get(a, a) != rep.get(b, b) for a, b in d) for d in self.ineqs):
                return True
        return False


@dataclass(frozen=True)
class _Lit:
    pred: str
    args: tuple[str, ...]
    negated: bool


class _Action:
    """A lifted action as the checks read it; what its preconditions alone require is
    worked out on first use (few actions ever need it)."""

    __slots__ = ("params", "pre", "adds", "dels", "_pre_system", "_pos_args")

    def __init__(self, params, pre, adds, dels):
        self.params: tuple[str, ...] = params
        self.pre: tuple[_Lit, ...] = pre   # with "=" and the inequalities bindings imply
        self.adds: tuple[_Lit, ...] = adds
        self.dels: tuple[_Lit, ...] = dels
        self._pre_system: _System | None = None
        self._pos_args: dict | None = None

    @property
    def pre_system(self) -> _System:
        if self._pre_system is None:
            self._pre_system = _System()
            _conjunction_sat(self._pre_system, self.pre)
        return self._pre_system

    @property
    def pos_args(self) -> dict:
        """Predicate -> argument tuples of the positive preconditions."""
        if self._pos_args is None:
            self._pos_args = {}
            for lit in self.pre:
                if not lit.negated and lit.pred != "=":
                    self._pos_args.setdefault(lit.pred, set()).add(lit.args)
        return self._pos_args


def _conjunction_sat(system: _System, lits) -> None:
    """Constraints under which the conjunction ``lits`` can hold."""
    pos: dict[str, set] = {}
    neg: dict[str, set] = {}
    for lit in lits:
        if lit.pred == "=":
            if lit.negated:
                system.ineqs.append([lit.args])
            else:
                system.dnfs.append([[lit.args]])
        else:
            (neg if lit.negated else pos).setdefault(lit.pred, set()).add(lit.args)
    for pred, pargs in pos.items():
        for p in pargs:
            for n in neg.get(pred, ()):
                if p:
                    system.ineqs.append(list(zip(n, p, strict=True)))


def _differ(system: _System, a: _Lit, b: _Lit) -> None:
    if a.pred == b.pred and a.args:
        system.ineqs.append(list(zip(a.args, b.args, strict=True)))


class InvariantFinder:
    """Proves candidates over the domain's actions, given each action's reachable bindings
    (two parameters never bound to the same object are treated as different)."""

    def __init__(self, domain: Domain, never_equal: dict[int, list[tuple[int, int]]]):
        self.domain = domain
        self.actions: list[_Action] = []
        self.threats: dict[str, list[int]] = {}
        for k, act in enumerate(domain.actions):
            pre = [_Lit(lit.atom.pred, lit.atom.args, lit.negated) for lit in act.pre]
            pre += [_Lit("=", (act.params[i], act.params[j]), True)
                    for i, j in never_equal.get(k, ())]
            a = _Action(act.params, tuple(pre),
                        tuple(_Lit(x.pred, x.args, False) for x in act.add),
                        tuple(_Lit(x.pred, x.args, True) for x in act.delete))
            self.actions.append(a)
            for lit in a.adds:
                lst = self.threats.setdefault(lit.pred, [])
                if not lst or lst[-1] != k:
                    lst.append(k)

    def initial_candidates(self):
        fluent = {a.pred for act in self.domain.actions for a in (*act.add, *act.delete)}
        for pred, arity in self.domain.predicates.items():
            if pred not in fluent:
                continue
            yield frozenset({Part(pred, tuple(range(arity)))})
            for omit in range(arity):
                args = [*range(omit), COUNTED, *range(omit, arity - 1)]
                yield frozenset({Part(pred, tuple(args))})

    def find(self, max_candidates: int = 100_000, max_seconds: float = 300.0
             ) -> tuple[list[Invariant], dict]:
        """All candidates proved, in the order proved; and statistics."""
        queue = deque(itertools.islice(self.initial_candidates(), max_candidates))
        seen = set(queue)
        proved: list[Invariant] = []
        t0 = time.process_time()
        timed_out = False

        def enqueue(inv: Invariant) -> None:
            if len(seen) < max_candidates and inv not in seen:
                seen.add(inv)
                queue.append(inv)

        while queue:
            if time.process_time() - t0 > max_seconds:
                timed_out = True
                break
            inv = queue.popleft()
            if self._holds(inv, enqueue):
                proved.append(inv)
        return proved, dict(candidates=len(seen), invariants=len(proved),
                            invariant_timeout=timed_out)

    def _holds(self, inv: Invariant, enqueue) -> bool:
        todo: dict[int, None] = {}
        for part in sorted(inv):
            for k in self.threats.get(part.pred, ()):
                todo[k] = None
        parts = _parts(inv)
        for k in todo:
            act = self.actions[k]
            if self._too_heavy(parts, act) or self._unbalanced(inv, parts, act, enqueue):
                return False
        return True

    def _too_heavy(self, parts: dict[str, Part], act: _Action) -> bool:
        adds = [(e, p) for e in act.adds if (p := parts.get(e.pred)) is not None]
        for (e1, p1), (e2, p2) in itertools.combinations(adds, 2):
            # the preconditions, and both atoms false before (each differs from every
            # positive precondition of its predicate): _conjunction_sat of all of them
            s = _System()
            s.extend(act.pre_system)
            _differ(s, e1, e2)
            s.dnfs.append([p1.cover(e1.args)])
            s.dnfs.append([p2.cover(e2.args)])
            for e in {e1.args: e1, e2.args: e2}.values() if e1.pred == e2.pred else (e1, e2):
                for pa in act.pos_args.get(e.pred, ()):
                    if pa:
                        s.ineqs.append(list(zip(e.args, pa, strict=True)))
            if s.solvable():
                return True
        return False

    def _unbalanced(self, inv: Invariant, parts: dict[str, Part], act: _Action,
                    enqueue) -> bool:
        dels = [e for e in act.dels if e.pred in parts]
        for add in act.adds:
            part = parts.get(add.pred)
            if part is not None and not self._balanced(parts, act, add, part, dels):
                self._refine(inv, parts, act, add, part, enqueue)
                return True
        return False

    def _balanced(self, parts: dict[str, Part], act: _Action, add: _Lit, part: Part,
                  dels: list[_Lit]) -> bool:
        # a delete is sure to happen when its atom is one the preconditions require (only
        # positive preconditions can say so: act.pos_args)
        add_cover = part.cover(add.args)
        # each invariant parameter meets one argument: its class is that argument's
        rep: dict[Term, Term] = {a: a for _, a in add_cover}
        rep.update(add_cover)
        params: _System | None = None
        param_set = set(act.params)
        add_arg = dict(add_cover)
        for d in dels:
            options = [list(zip(d.args, m, strict=True)) for m in act.pos_args.get(d.pred, ())]
            if not options:
                continue  # the deleted atom is not known to hold: no guaranteed balance
            del_cover = parts[d.pred].cover(d.args)
            # both covers make parameter k equal to their argument: two different action
            # parameters (kept apart by ``params``) or two objects cannot both be it
            if any(a != b and ((a in param_set and b in param_set)
                               or (_is_const(a) and _is_const(b)))
                   for k, b in del_cover for a in (add_arg[k],)):
                continue
            if params is None:
                # the balance must hold for every binding: no parameter may be fixed to an
                # object, and no two be made equal, beyond what covering the add implies
                params = _System()
                for p in act.params:
                    if not _is_const(rep.get(p, p)):
                        params.not_const.append(p)
                for a, b in itertools.combinations(act.params, 2):
                    if rep.get(a, a) != rep.get(b, b):
                        params.ineqs.append([(a, b)])
            s = _System()
            s.dnfs.append([add_cover])
            s.dnfs.append([del_cover])
            s.dnfs.append(options)
            _differ(s, add, d)
            s.extend(params)
            if s.solvable():
                return True
        return False

    def _refine(self, inv: Invariant, parts: dict[str, Part], act: _Action, add: _Lit,
                part: Part, enqueue) -> None:
        for d in act.dels:
            if d.pred not in parts:
                for new in _matches(part, add.args, d):
                    enqueue(inv | {new})


def _matches(part: Part, own_args: tuple[str, ...], other: _Lit):
    """Parts for ``other``'s predicate that use the invariant parameters where ``other``
    repeats the arguments ``own_args`` gives them (at most one position counted)."""
    spare = len(other.args) - part.arity
    if spare not in (0, 1):
        return
    params_of: dict[str, list[int]] = {}
    for p, a in zip(part.args, own_args, strict=True):
        if p != COUNTED:
            params_of.setdefault(a, []).append(p)
    positions: dict[str, list[int]] = {}
    for pos, a in enumerate(other.args):
        positions.setdefault(a, []).append(pos)
    blocks = []
    for a, pos in positions.items():
        targets = list(params_of.get(a, ()))
        diff = len(targets) - len(pos)
        if diff == -1 and spare:
            targets.append(COUNTED)
            spare = 0
        elif diff != 0:
            return
        blocks.append([list(zip(pos, perm, strict=True))
                       for perm in itertools.permutations(targets)])
    for choice in itertools.product(*blocks):
        args = [COUNTED] * len(other.args)
        for pos, p in itertools.chain.from_iterable(choice):
            args[pos] = p
        yield Part(other.pred, tuple(args))
