"""Grounding by relaxed reachability over the lifted actions, then pruning.

1. Static predicates (never in an effect) keep their initial atoms; fluent predicates start
   from theirs. Each action's bindings are the join of its positive preconditions over the
   atoms reachable so far (a relational join in numpy, never a product of typed parameters);
   add effects extend the reachable atoms until nothing new appears.
2. Static preconditions, equality and negative static preconditions are decided here and
   vanish from the operators. Negative fluent preconditions become complement facts
   ``(not p)`` maintained by the effects, so the search and its heuristics see plain STRIPS.
3. The grounded task is pruned: relaxed forward reachability (now with complements), facts
   that never change, backward goal relevance, effect-free and duplicate operators.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np

from ..errors import check_deadline
from .pddl import Action, Atom, Domain, Problem
from .prune_kernels import drop_adds_in_pre, first_of_equal_ops
from .relations import join, lookup, member, unique_rows
from .task import GroundTask, csr_filter, csr_from_padded, csr_rows, csr_select_rows


@dataclass(frozen=True)
class _Arg:
    var: int    # parameter index, or -1 for a constant
    const: int  # object index when var == -1


def _compile_args(atom: Atom, params: tuple[str, ...], oid: dict[str, int]) -> list[_Arg]:
    return [_Arg(params.index(a), -1) if a.startswith("?") else _Arg(-1, oid[a])
            for a in atom.args]


def _instantiate(binds: np.ndarray, args: list[_Arg]) -> np.ndarray:
    """Atom rows for every binding row."""
    out = np.empty((binds.shape[0], len(args)), dtype=np.int32)
    for j, a in enumerate(args):
        out[:, j] = binds[:, a.var] if a.var >= 0 else a.const
    return out


def _select(rows: np.ndarray, args: list[_Arg]) -> tuple[np.ndarray, list[int]]:
    """Rows matching the atom's constants and repeated variables, projected on its variables."""
    mask = np.ones(rows.shape[0], dtype=bool)
    first: dict[int, int] = {}
    for j, a in enumerate(args):
        if a.var < 0:
            mask &= rows[:, j] == a.const
        elif a.var in first:
            mask &= rows[:, j] == rows[:, first[a.var]]
        else:
            first[a.var] = j
    cols = list(first.values())
    return rows[mask][:, cols], list(first.keys())


class _ActionGrounder:
    """Everything about one lifted action that does not change between fixpoint rounds."""

    def __init__(self, action: Action, oid: dict[str, int], obj_types: list[frozenset],
                 fluent: set[str]):
        self.action = action
        n = len(obj_types)
        self.param_ok = [np.array([bool(obj_types[o] & ts) for o in range(n)], dtype=bool)
                         for ts in action.param_types]
        self.pos: list[tuple[str, list[_Arg]]] = []
        self.neg_static: list[tuple[str, list[_Arg]]] = []
        self.neg_fluent: list[tuple[str, list[_Arg]]] = []
        self.eq: list[tuple[list[_Arg], bool]] = []
        for lit in action.pre:
            args = _compile_args(lit.atom, action.params, oid)
            if lit.atom.pred == "=":
                self.eq.append((args, lit.negated))
            elif not lit.negated:
                self.pos.append((lit.atom.pred, args))
            elif lit.atom.pred in fluent:
                self.neg_fluent.append((lit.atom.pred, args))
            else:
                self.neg_static.append((lit.atom.pred, args))
        self.add = [(a.pred, _compile_args(a, action.params, oid)) for a in action.add]
        self.delete = [(a.pred, _compile_args(a, action.params, oid)) for a in action.delete]

    @staticmethod
    def _join_size(n_table: int, tvars: list[int], rows: np.ndarray, vars_: list[int],
                   distinct: list[list[int] | None], i: int) -> tuple[bool, float]:
        """Sort key for the next join: connected relations first, then the smallest
        estimated result, ``n_table`` times the relation's rows per value of its most
        selective shared variable (a relation of few rows but many values per key, joined
        early, multiplies the table; one that pins a bound variable does not)."""
        shared = [j for j, v in enumerate(vars_) if v in tvars]
        if tvars and not shared:
            return True, float(rows.shape[0])
        if not shared:
            return False, float(rows.shape[0])
        if distinct[i] is None:
            distinct[i] = [len(set(rows[:, j].tolist())) if rows.shape[0] <= 512
                           else len(np.unique(rows[:, j])) for j in range(rows.shape[1])]
        per_key = rows.shape[0] / max(distinct[i][j] for j in shared)
        return False, n_table * per_key

    def bindings(self, rel: dict[str, np.ndarray], radix: int,
                 deadline: float | None = None) -> np.ndarray:
        """All parameter tuples whose positive preconditions hold in ``rel``, sorted (the
        clock is read between joins: ``deadline`` raises OutOfTime)."""
        nparams = len(self.action.params)
        empty = np.zeros((0, nparams), dtype=np.int32)
        pending = []
        for pred, args in self.pos:
            rows, vars_ = _select(rel[pred], args)
            if not vars_:
                if rows.shape[0] == 0:
                    return empty
                continue
            pending.append((rows, vars_))
        table = np.zeros((1, 0), dtype=np.int32)
        tvars: list[int] = []
        distinct: list[list[int] | None] = [None] * len(pending)
        while pending:
            best, best_key = 0, None
            for i, (rows, vars_) in enumerate(pending):
                key = self._join_size(table.shape[0], tvars, rows, vars_, distinct, i)
                if best_key is None or key < best_key:
                    best, best_key = i, key
            rows, vars_ = pending.pop(best)
            distinct.pop(best)
            check_deadline(deadline, "grounding")
            new_vars = [v for v in vars_ if v not in tvars]
            table, tvars = join(table, tvars, rows, vars_, radix)
            for v in new_vars:
                table = table[self.param_ok[v][table[:, tvars.index(v)]]]
            if table.shape[0] == 0:
                return empty
        for v in range(nparams):
            if v not in tvars:
                objs = np.flatnonzero(self.param_ok[v]).astype(np.int32)[:, None]
                table, tvars = join(table, tvars, objs, [v], radix)
        if table.shape[0] == 0:
            return empty
        binds = table[:, [tvars.index(v) for v in range(nparams)]]
        keep = np.ones(binds.shape[0], dtype=bool)
        for args, negated in self.eq:
            a, b = (binds[:, x.var] if x.var >= 0 else x.const for x in args)
            keep &= (a != b) if negated else (a == b)
        binds = binds[keep]
        for pred, args in self.neg_static:
            binds = binds[~member(_instantiate(binds, args), rel[pred], radix)]
        if binds.shape[0] > 1:
            binds = binds[np.lexsort(binds.T[::-1])]
        return binds


class _Propositional:
    """The actions without parameters, all at once: each names fixed atoms, so a round is a
    count of reached preconditions per action (some domains have 10^4 such actions, which
    one join each per round made slow). Atoms get ids in ``atoms`` (predicate, row)."""

    def __init__(self, grounders: list[_ActionGrounder]):
        self.grounders = grounders
        self.index: dict[tuple, int] = {}
        self.atoms: list[tuple[str, tuple[int, ...]]] = []

        def ids(lits) -> list[int]:
            out = []
            for pred, args in lits:
                key = (pred, tuple(a.const for a in args))
                if key not in self.index:
                    self.index[key] = len(self.atoms)
                    self.atoms.append(key)
                out.append(self.index[key])
            return out

        self.pos = [ids(g.pos) for g in grounders]
        self.neg_static = [ids(g.neg_static) for g in grounders]
        self.neg_fluent = [ids(g.neg_fluent) for g in grounders]
        self.add = [ids(g.add) for g in grounders]
        self.delete = [ids(g.delete) for g in grounders]
        self.eq_ok = np.array([all((a.const == b.const) != neg for (a, b), neg in g.eq)
                               for g in grounders], dtype=bool)
        self.by_pred: dict[str, tuple[np.ndarray, np.ndarray]] = {}
        for pred in dict.fromkeys(p for p, _ in self.atoms):
            sel = [i for i, (q, _) in enumerate(self.atoms) if q == pred]
            rows = np.array([self.atoms[i][1] for i in sel], dtype=np.int32)
            self.by_pred[pred] = (np.array(sel, dtype=np.int64),
                                  rows.reshape(len(sel), -1))
        n = len(grounders)
        self.pre_rows = np.repeat(np.arange(n), [len(x) for x in self.pos])
        self.pre_idx = np.array([i for x in self.pos for i in x], dtype=np.int64)
        self.npre = np.array([len(x) for x in self.pos], dtype=np.int64)
        self.static_rows = np.repeat(np.arange(n), [len(x) for x in self.neg_static])
        self.static_idx = np.array([i for x in self.neg_static for i in x], dtype=np.int64)
        self.applicable = np.zeros(n, dtype=bool)
        # the actions each atom is a positive precondition of (once per occurrence)
        self.users: list[list[int]] = [[] for _ in self.atoms]
        for j, a in zip(self.pre_rows.tolist(), self.pre_idx.tolist(), strict=True):
            self.users[a].append(j)

    def reached(self, rel: dict[str, np.ndarray], radix: int) -> np.ndarray:
        out = np.zeros(len(self.atoms), dtype=bool)
        for pred, (sel, rows) in self.by_pred.items():
            out[sel] = member(rows, rel[pred], radix)
        return out

    def step(self, rel: dict[str, np.ndarray], radix: int) -> bool:
        """Close the actions without parameters under relaxed application, given ``rel``:
        add every atom they reach to ``rel``; whether one was new. A counter of unmet
        preconditions per action and a queue of newly reached atoms: each atom is passed
        once, so a chain of n actions costs O(n), not n rounds over every action."""
        r = self.reached(rel, radix)
        n = len(self.grounders)
        unmet = self.npre - np.bincount(self.pre_rows, weights=r[self.pre_idx],
                                        minlength=n).astype(np.int64)
        blocked = np.bincount(self.static_rows, weights=r[self.static_idx], minlength=n) > 0
        ok = ~blocked & self.eq_ok
        applicable = ok & (unmet <= 0)
        reached = r.copy()
        queue = np.flatnonzero(applicable).tolist()
        unmet_l, ok_l, users = unmet.tolist(), ok.tolist(), self.users
        while queue:
            for a in self.add[queue.pop()]:
                if reached[a]:
                    continue
                reached[a] = True
                for j in users[a]:
                    unmet_l[j] -= 1
                    if unmet_l[j] == 0 and ok_l[j]:
                        applicable[j] = True
                        queue.append(j)
        self.applicable = applicable
        new = reached & ~r
        changed = False
        for pred, (sel, rows) in self.by_pred.items():
            m = new[sel]
            if m.any():
                rel[pred] = unique_rows(np.concatenate([rel[pred], rows[m]]), radix)
                changed = True
        return changed


def _relaxed_fixpoint(grounders: list[_ActionGrounder], rel: dict[str, np.ndarray],
                      radix: int, deadline: float | None = None
                      ) -> tuple[list[np.ndarray], int, _Propositional | None]:
    """Grow the reachable atoms until no action adds a new one; return the last bindings.

    An action's bindings depend only on the atoms of its positive preconditions' predicates,
    so an action is joined again only when one of those predicates has grown since its last
    join (``version`` counts each predicate's growth); otherwise its bindings, and the adds
    they made, stand. The last round, which only confirms the fixpoint, thus costs nearly
    nothing.
    """
    flat = [g for g in grounders if not g.action.params]
    prop = _Propositional(flat) if len(flat) > 1 else None
    version = dict.fromkeys(rel, 0)
    seen: list[tuple[int, ...] | None] = [None] * len(grounders)
    all_binds: list[np.ndarray] = [np.zeros((0, 0), dtype=np.int32)] * len(grounders)
    rounds = 0
    while True:
        rounds += 1
        changed = False
        if prop is not None:
            before = {p: rel[p].shape[0] for p in rel}
            changed = prop.step(rel, radix)
            for p, n in before.items():
                if rel[p].shape[0] != n:
                    version[p] += 1
        k = 0
        for i, g in enumerate(grounders):
            if prop is not None and not g.action.params:
                all_binds[i] = np.zeros((int(prop.applicable[k]), 0), dtype=np.int32)
                k += 1
                continue
            key = tuple(version[pred] for pred, _ in g.pos)
            if key == seen[i]:
                continue
            seen[i] = key
            binds = g.bindings(rel, radix, deadline)
            all_binds[i] = binds
            for pred, args in g.add:
                if binds.shape[0] == 0:
                    continue
                new = _instantiate(binds, args)
                old = rel[pred]
                merged = unique_rows(np.concatenate([old, new]), radix)
                if merged.shape[0] != old.shape[0]:
                    rel[pred] = merged
                    version[pred] += 1
                    changed = True
        if not changed:  # nothing new since prop.step: its applicable actions are final
            return all_binds, rounds, prop


def _reachable_ops(task_pre: tuple[np.ndarray, np.ndarray],
                   task_add: tuple[np.ndarray, np.ndarray], init_mask: np.ndarray
                   ) -> tuple[np.ndarray, np.ndarray]:
    """Relaxed forward reachability on ground operators: (reached facts, reached ops)."""
    pre_ptr, pre_idx = task_pre
    add_ptr, add_idx = task_add
    nops = len(pre_ptr) - 1
    npre = np.diff(pre_ptr)
    pre_rows = csr_rows(pre_ptr)
    add_rows = csr_rows(add_ptr)
    reached = init_mask.copy()
    while True:
        sat = np.bincount(pre_rows, weights=reached[pre_idx], minlength=nops)
        ops = sat >= npre
        new = reached.copy()
        new[add_idx[ops[add_rows]]] = True
        if new.sum() == reached.sum():
            return reached, ops
        reached = new


@dataclass
class Grounding:
    """The relaxed-reachable ground actions, before any compilation or pruning.

    Both encodings start here: :func:`strips_task` (complement facts) and
    :func:`utamp.search.fdr.translate` (finite-domain variables). Matrices are ``-1``-padded
    rows of positive fluent fact ids, one row per reachable ground action.
    """

    names: list[str]          # positive fluent atoms "(p a b)", grouped by predicate
    fact_pred: np.ndarray     # int32 per fact: index into fluent_preds
    fact_args: np.ndarray     # int32 (n_facts, max arity), -1 padded: object indices
    fluent_preds: list[str]
    pre: np.ndarray           # positive fluent preconditions
    neg: np.ndarray           # negative fluent preconditions (-1: atom unreachable, true)
    add: np.ndarray
    dele: np.ndarray          # an atom both deleted and added is not deleted
    op_schema: np.ndarray
    op_args: np.ndarray
    init: np.ndarray          # bool per fact
    goal_pos: list[int]
    goal_neg: list[int]       # facts that must be false (reachable ones only)
    goal_false: bool          # a goal literal on a static or unreachable atom fails
    bindings: list[np.ndarray]  # per schema: reachable parameter tuples (object indices)
    schema_names: tuple[str, ...]
    objects: tuple[str, ...]
    stats: dict

    @property
    def n_facts(self) -> int:
        return len(self.names)


def ground(domain: Domain, problem: Problem) -> GroundTask:
    """The STRIPS task with complement facts (``encoding="strips"``)."""
    return strips_task(ground_actions(domain, problem))


def _atom_names(pred: str, rows: np.ndarray, objects: tuple[str, ...]) -> list[str]:
    """``(pred a b)`` for each row of object ids (kitchen:25's 44,000 facts: 0.05 s, where
    a generator over numpy rows took 0.38 s)."""
    if rows.shape[1] == 0:
        return [f"({pred})"] * rows.shape[0]
    head = "(" + pred + " "
    return [head + " ".join([objects[o] for o in row]) + ")" for row in rows.tolist()]


def ground_actions(domain: Domain, problem: Problem, deadline: float | None = None
                   ) -> Grounding:
    """Relaxed reachability over the lifted actions: reachable atoms and ground actions.
    ``deadline`` (a ``time.perf_counter()`` value) raises OutOfTime when passed."""
    t0 = time.perf_counter()
    objects = problem.object_order
    oid = {o: i for i, o in enumerate(objects)}
    radix = max(len(objects), 1)
    obj_types = [problem.objects[o] for o in objects]
    fluent = {a.pred for act in domain.actions for a in (*act.add, *act.delete)}
    by_pred: dict[str, list[list[int]]] = {p: [] for p in domain.predicates}
    for a in problem.init:
        by_pred[a.pred].append([oid[x] for x in a.args])
    rel: dict[str, np.ndarray] = {}
    for pred, arity in domain.predicates.items():
        rows = by_pred[pred]
        rel[pred] = unique_rows(np.array(rows, dtype=np.int32).reshape(len(rows), arity), radix)
    init_rel = {p: r.copy() for p, r in rel.items()}
    grounders = [_ActionGrounder(a, oid, obj_types, fluent) for a in domain.actions]
    all_binds, rounds, prop = _relaxed_fixpoint(grounders, rel, radix, deadline)
    check_deadline(deadline, "grounding")
    n_reached = int(sum(b.shape[0] for b in all_binds))
    t1 = time.perf_counter()

    # ---- dense fact ids for reachable fluent atoms
    fluent_preds = [p for p in domain.predicates if p in fluent]
    base: dict[str, int] = {}
    names: list[str] = []
    max_pa = max((domain.predicates[p] for p in fluent_preds), default=0)
    fpred, fargs = [], []
    for k, p in enumerate(fluent_preds):
        base[p] = len(names)
        rows = rel[p]
        names.extend(_atom_names(p, rows, objects))
        fpred.append(np.full(rows.shape[0], k, dtype=np.int32))
        fargs.append(np.pad(rows, ((0, 0), (0, max_pa - rows.shape[1])), constant_values=-1))
    n_pos = len(names)

    def ids(pred: str, rows: np.ndarray) -> np.ndarray:
        idx = lookup(rows, rel[pred], radix)
        return np.where(idx >= 0, idx + base[pred], -1)

    pre_m, neg_m, add_m, del_m, schema, args = [], [], [], [], [], []
    max_ar = max((len(a.params) for a in domain.actions), default=0)
    if prop is not None:  # fact ids of the propositional actions' atoms, all at once
        fid = np.full(len(prop.atoms), -1, dtype=np.int64)
        for pred, (sel, rows) in prop.by_pred.items():
            if pred in base:
                fid[sel] = ids(pred, rows)
        k_of = {id(g): k for k, g in enumerate(prop.grounders)}
    for si, (g, binds) in enumerate(zip(grounders, all_binds, strict=True)):
        r = binds.shape[0]
        if r == 0:
            continue
        if prop is not None and id(g) in k_of:
            k = k_of[id(g)]
            pos = [i for (pd, _), i in zip(g.pos, prop.pos[k], strict=True) if pd in fluent]
            for out, lst in ((pre_m, pos), (neg_m, prop.neg_fluent[k]), (add_m, prop.add[k]),
                             (del_m, prop.delete[k])):
                out.append(fid[np.array(lst, dtype=np.int64)][None, :])
            schema.append(np.full(1, si, dtype=np.int32))
            args.append(np.full((1, max_ar), -1, dtype=np.int32))
            continue

        def mat(lits, r=r, binds=binds):
            cols = [ids(p, _instantiate(binds, a)) for p, a in lits]
            return np.stack(cols, axis=1) if cols else np.zeros((r, 0), dtype=np.int64)

        pre_m.append(mat([(p, a) for p, a in g.pos if p in fluent]))
        neg_m.append(mat(g.neg_fluent))
        add_m.append(mat(g.add))
        del_m.append(mat(g.delete))
        schema.append(np.full(r, si, dtype=np.int32))
        pa = np.full((r, max_ar), -1, dtype=np.int32)
        pa[:, : binds.shape[1]] = binds
        args.append(pa)

    def stack(ms):
        w = max((m.shape[1] for m in ms), default=0)
        out = [np.pad(m, ((0, 0), (0, w - m.shape[1])), constant_values=-1) for m in ms]
        return np.concatenate(out, axis=0) if out else np.zeros((0, w), dtype=np.int64)

    P, NEG, A, D = stack(pre_m), stack(neg_m), stack(add_m), stack(del_m)
    op_schema = np.concatenate(schema) if schema else np.zeros(0, dtype=np.int32)
    op_args = np.concatenate(args) if args else np.zeros((0, max_ar), dtype=np.int32)
    if D.size and A.size:  # delete-then-add: an atom both deleted and added stays true
        D = np.where((D[:, :, None] == A[:, None, :]).any(axis=2), -1, D)

    init_pos = np.zeros(n_pos, dtype=bool)
    for p in fluent_preds:
        if init_rel[p].shape[0]:
            init_pos[ids(p, init_rel[p])] = True
    goal_ids: list[int] = []
    goal_neg: list[int] = []
    goal_false = False
    for lit in problem.goal:
        a = lit.atom
        row = np.array([[oid[x] for x in a.args]], dtype=np.int32).reshape(1, len(a.args))
        if a.pred == "=":
            holds = a.args[0] == a.args[1]
            goal_false |= holds == lit.negated
        elif a.pred not in fluent:
            holds = bool(member(row, init_rel[a.pred], radix)[0])
            goal_false |= holds == lit.negated
        else:
            f = int(ids(a.pred, row)[0])
            if not lit.negated:
                if f < 0:
                    goal_false = True
                else:
                    goal_ids.append(f)
            elif f >= 0:
                goal_neg.append(f)
    stats = dict(reachable_actions=n_reached, fixpoint_rounds=rounds,
                 ground_reach_s=t1 - t0, ground_build_s=time.perf_counter() - t1)
    return Grounding(
        names=names,
        fact_pred=np.concatenate(fpred) if fpred else np.zeros(0, np.int32),
        fact_args=(np.concatenate(fargs) if fargs else np.zeros((0, max_pa), np.int32)
                   ).astype(np.int32),
        fluent_preds=fluent_preds, pre=P, neg=NEG, add=A, dele=D, op_schema=op_schema,
        op_args=op_args, init=init_pos, goal_pos=goal_ids, goal_neg=goal_neg,
        goal_false=goal_false, bindings=all_binds,
        schema_names=tuple(a.name for a in domain.actions), objects=tuple(objects),
        stats=stats)


def strips_task(g: Grounding) -> GroundTask:
    """Complement facts for negative conditions, then pruning: plain STRIPS for the search."""
    t2 = time.perf_counter()
    names = list(g.names)
    n_pos = len(names)
    P, NEG, A, D = g.pre, g.neg, g.add, g.dele
    goal_ids, goal_neg, init_pos = g.goal_pos, g.goal_neg, g.init
    # ---- complement facts for negative fluent conditions
    negs = NEG[NEG >= 0] if NEG.size else np.zeros(0, dtype=np.int64)
    comp_src = np.unique(np.concatenate([negs, np.array(goal_neg, dtype=np.int64)]))
    comp_of = np.full(n_pos + 1, -1, dtype=np.int64)  # index n_pos maps -1 to -1
    comp_of[comp_src] = n_pos + np.arange(len(comp_src))
    names.extend(f"(not {names[f]})" for f in comp_src)
    n_all = len(names)

    def comp(m):
        return comp_of[np.where(m >= 0, m, n_pos)] if m.size else m

    P_all = np.concatenate([P, comp(NEG)], axis=1) if NEG.size else P
    A_all = np.concatenate([A, comp(D)], axis=1) if D.size else A
    D_all = np.concatenate([D, comp(A)], axis=1) if A.size else D
    if A_all.size and P_all.size:  # an add effect that is also a precondition changes nothing
        A_all = drop_adds_in_pre(np.ascontiguousarray(A_all, dtype=np.int64),
                                 np.ascontiguousarray(P_all, dtype=np.int64))
    pre, add, dele = (csr_from_padded(m) for m in (P_all, A_all, D_all))
    init_mask = np.zeros(n_all, dtype=bool)
    init_mask[:n_pos] = init_pos
    init_mask[n_pos:] = ~init_pos[comp_src]
    goal = np.unique(np.array(goal_ids + [int(comp_of[f]) for f in goal_neg], dtype=np.int64))
    task = _prune(names, init_mask, goal, pre, add, dele, g.op_schema, g.op_args, g.goal_false)
    task.schema_names = g.schema_names
    task.objects = g.objects
    _sort_ops_by_name(task)
    task.stats.update(g.stats, encoding="strips", ground_prune_s=time.perf_counter() - t2)
    return task


def _sort_ops_by_name(task: GroundTask) -> None:
    """Order operators by their printed name, as Fast Downward's translator does.

    Successors are generated in operator order and h_FF breaks ties by it, so this order is
    what makes expansion counts comparable with FD's. Names compare token by token, which
    equals comparing the printed strings because a space sorts below every name character.
    """
    if task.n_ops < 2:
        return
    schema_rank = np.argsort(np.argsort(np.array(task.schema_names, dtype=object)))
    obj_rank = np.argsort(np.argsort(np.array(task.objects, dtype=object)))
    args = np.where(task.op_args >= 0, obj_rank[np.maximum(task.op_args, 0)], -1)
    keys = [args[:, j] for j in range(args.shape[1] - 1, -1, -1)]
    order = np.lexsort([*keys, schema_rank[task.op_schema]])
    task.pre_ptr, task.pre_idx = csr_select_rows(task.pre_ptr, task.pre_idx, order)
    task.add_ptr, task.add_idx = csr_select_rows(task.add_ptr, task.add_idx, order)
    task.del_ptr, task.del_idx = csr_select_rows(task.del_ptr, task.del_idx, order)
    task.op_schema, task.op_args = task.op_schema[order], task.op_args[order]


def _prune(names: list[str], init_mask: np.ndarray, goal: np.ndarray, pre, add, dele,
           op_schema: np.ndarray, op_args: np.ndarray, goal_false: bool) -> GroundTask:
    """Forward reachability, static facts, goal relevance, useless and duplicate operators."""
    n_all = len(names)
    reached, ops_ok = _reachable_ops(pre, add, init_mask)
    unsolvable = goal_false or not bool(reached[goal].all())
    counts = {"after_reachability": int(ops_ok.sum())}
    rows = np.flatnonzero(ops_ok)
    pre = csr_select_rows(*pre, rows)
    add = csr_select_rows(*add, rows)
    dele = csr_select_rows(*dele, rows)
    op_schema, op_args = op_schema[rows], op_args[rows]

    # facts never deleted and true initially hold forever: drop them from conditions
    deleted = np.zeros(n_all, dtype=bool)
    deleted[dele[1]] = True
    static_true = init_mask & ~deleted
    pre = csr_filter(*pre, ~static_true[pre[1]])
    goal = goal[~static_true[goal]]
    add_rows = csr_rows(add[0])

    # backward relevance from the goal
    relevant = np.zeros(n_all, dtype=bool)
    relevant[goal] = True
    nops = len(op_schema)
    pre_rows = csr_rows(pre[0])
    while True:
        useful = np.bincount(add_rows, weights=relevant[add[1]], minlength=nops) > 0
        new = relevant.copy()
        new[pre[1][useful[pre_rows]]] = True
        if new.sum() == relevant.sum():
            break
        relevant = new
    rows = np.flatnonzero(useful)
    counts["after_relevance"] = len(rows)
    pre = csr_select_rows(*pre, rows)
    add = csr_select_rows(*add, rows)
    dele = csr_select_rows(*dele, rows)
    op_schema, op_args = op_schema[rows], op_args[rows]
    add = csr_filter(*add, relevant[add[1]])
    dele = csr_filter(*dele, relevant[dele[1]])
    pre = csr_filter(*pre, relevant[pre[1]])

    # duplicates: identical (pre, add, del) keep the first
    nops = len(op_schema)
    if nops > 1:
        rows = first_of_equal_ops(*(np.ascontiguousarray(a, dtype=np.int32)
                                    for a in (*pre, *add, *dele)))
        if len(rows) != nops:
            pre = csr_select_rows(*pre, rows)
            add = csr_select_rows(*add, rows)
            dele = csr_select_rows(*dele, rows)
            op_schema, op_args = op_schema[rows], op_args[rows]

    counts["after_duplicates"] = len(op_schema)
    # renumber the relevant facts densely, keeping their order
    keep = np.flatnonzero(relevant)
    new_id = np.full(n_all, -1, dtype=np.int32)
    new_id[keep] = np.arange(len(keep), dtype=np.int32)
    init = new_id[np.flatnonzero(init_mask & relevant)]
    return GroundTask(
        facts=[names[f] for f in keep], init=init.astype(np.int32),
        goal=new_id[goal].astype(np.int32),
        pre_ptr=pre[0], pre_idx=new_id[pre[1]], add_ptr=add[0], add_idx=new_id[add[1]],
        del_ptr=dele[0], del_idx=new_id[dele[1]], op_schema=op_schema.astype(np.int32),
        op_args=op_args.astype(np.int32), schema_names=(), objects=(),
        relaxed_unsolvable=unsolvable, stats={"pruning": counts})
