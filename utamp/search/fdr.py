"""Finite-domain translation: the relaxed-reachable ground task as multi-valued variables.

The stages and their order are those of Helmert 2009 (AIJ 173) as Fast Downward's
translator runs them, so that the task utamp searches on PDDL input is the one FD searches:

1. mutex groups from lifted invariants (:mod:`.invariants`, :mod:`.fact_groups`), variables
   by the greedy cover, each with a last value "none of those" (for a lone atom: its
   negation);
2. operators: conditions as (variable, value) pairs; an operator violating a mutex group
   is dropped; ``(not p)`` on a two-valued variable is its other value, on a larger one the
   operator is multiplied out over the other values; a delete with no add on its variable
   sets "none of those";
3. simplification: values unreachable in their domain transition graph are removed,
   variables left with one value vanish, operators needing a removed value go;
4. variable order by the causal graph (strongly connected components in topological order,
   inside each a greedy order by incoming weight), dropping variables the goal does not
   depend on.

The result is a :class:`FDRTask`; :meth:`FDRTask.ground_task` gives the search its flat
arrays (each variable value a fact, as :func:`.sas.read_sas` does for FD's own output), and
:meth:`FDRTask.sas_text` writes it as an ``output.sas`` file FD's search accepts.
Everything per operator is numpy over the grounding's matrices; only operators that must
be multiplied out are built one by one.
"""

from __future__ import annotations

import heapq
import time
from collections import deque
from dataclasses import dataclass, field

import numpy as np

from ..errors import check_deadline
from . import fact_groups as fg
from .ground import Grounding
from .invariants import InvariantFinder
from .pddl import Domain
from .task import GroundTask, csr_rows, op_label

NONE = "<none of those>"


@dataclass
class FDRTask:
    """Variables, initial values, goal pairs and operators in Fast Downward's sense.

    Operators are rows of two CSR tables: prevail conditions ``(var, val)`` and effects
    ``(var, pre, post, cvar, cval)`` (``pre`` -1: any value; ``cvar`` -1: unconditional,
    else the effect fires only when ``cvar`` has value ``cval``). ``op_row`` names each
    operator's ground action in the grounding, for printing plans.
    """

    value_names: list[list[str]]
    init: np.ndarray
    goal: np.ndarray                 # (k, 2) var, val; sorted
    prv_ptr: np.ndarray
    prv: np.ndarray                  # (m, 2)
    eff_ptr: np.ndarray
    eff: np.ndarray                  # (m, 5)
    op_row: np.ndarray
    op_schema: np.ndarray
    op_args: np.ndarray
    schema_names: tuple[str, ...]
    objects: tuple[str, ...]
    mutexes: list[list[tuple[int, int]]] = field(default_factory=list)
    unsolvable: str | None = None    # why, when the translation proved it
    stats: dict = field(default_factory=dict)
    metric: bool = False             # FD writes 1 for the trivial task it proves unsolvable

    @property
    def n_vars(self) -> int:
        return len(self.value_names)

    @property
    def n_ops(self) -> int:
        return len(self.op_row)

    @property
    def ranges(self) -> list[int]:
        return [len(v) for v in self.value_names]

    @property
    def conditional_effects(self) -> int:
        return int((self.eff[:, 3] >= 0).sum()) if len(self.eff) else 0

    def op_name(self, i: int) -> str:
        return op_label(self.schema_names, self.objects, self.op_schema[i], self.op_args[i])

    # ---------------------------------------------------------------- outputs

    def ground_task(self) -> GroundTask:
        """Each variable value a fact; an effect deletes the other values of its variable.
        Successors are generated in FD's successor-generator order."""
        if self.conditional_effects:
            raise ValueError("conditional effects have no STRIPS form")
        from . import fdr_kernels as K
        sizes = np.array(self.ranges, dtype=np.int64)
        offset = np.zeros(self.n_vars + 1, dtype=np.int64)
        np.cumsum(sizes, out=offset[1:])
        names = [n for vals in self.value_names for n in vals]
        n = self.n_ops
        pre_ptr, pre_idx, add_ptr, add_idx, del_ptr, del_idx = K.strips_arrays(
            _i64(self.prv_ptr), _i64(self.prv),
            _i64(self.eff_ptr), _i64(self.eff), offset)
        # FD's successor generator: operators sorted by their condition (var, value) lists
        width = int(np.diff(pre_ptr).max()) if n else 0
        keymat = np.full((n, width), -1, dtype=np.int64)
        rows = csr_rows(pre_ptr)
        cols = np.arange(len(pre_idx)) - np.repeat(_i64(pre_ptr[:-1]),
                                                   np.diff(pre_ptr))
        keymat[rows, cols] = pre_idx  # facts ascend as (var, value) pairs do
        # list comparison: a prefix sorts first, so pad with -1 and compare column-wise;
        # columns are packed several to an int64 key (fact id + 1 in ``bits`` bits each)
        bits = int(len(names) + 1).bit_length()
        per = max(1, 63 // bits)
        keys = []
        for start in range(0, width, per):
            k = np.zeros(n, dtype=np.int64)
            for j in range(start, min(start + per, width)):
                k = (k << bits) | (keymat[:, j] + 1)
            keys.append(k)
        order = np.lexsort([np.arange(n), *keys[::-1]])
        rank = np.empty(n, dtype=np.int64)
        rank[order] = np.arange(n)
        init = (offset[:-1] + self.init).astype(np.int32)
        goal = (offset[self.goal[:, 0]] + self.goal[:, 1]).astype(np.int32) \
            if len(self.goal) else np.zeros(0, np.int32)
        return GroundTask(
            facts=names, init=init, goal=np.sort(goal), pre_ptr=pre_ptr, pre_idx=pre_idx,
            add_ptr=add_ptr, add_idx=add_idx, del_ptr=del_ptr, del_idx=del_idx,
            op_schema=self.op_schema.astype(np.int32), op_args=self.op_args.astype(np.int32),
            schema_names=self.schema_names, objects=self.objects,
            relaxed_unsolvable=self.unsolvable is not None, succ_rank=rank,
            stats=dict(self.stats, encoding="fdr", variables=self.n_vars,
                       fdr_facts=len(names)))

    def sas_text(self) -> str:
        """The task as a Fast Downward ``output.sas`` (version 3, unit costs)."""
        out = ["begin_version", "3", "end_version", "begin_metric", str(int(self.metric)),
               "end_metric",
               str(self.n_vars)]
        for v, vals in enumerate(self.value_names):
            out += ["begin_variable", f"var{v}", "-1", str(len(vals)), *vals, "end_variable"]
        out.append(str(len(self.mutexes)))
        for m in self.mutexes:
            out += ["begin_mutex_group", str(len(m)), *(f"{a} {b}" for a, b in m),
                    "end_mutex_group"]
        out += ["begin_state", *map(str, self.init.tolist()), "end_state", "begin_goal",
                str(len(self.goal)), *(f"{a} {b}" for a, b in self.goal.tolist()),
                "end_goal", str(self.n_ops)]
        for i in range(self.n_ops):
            prv = self.prv[self.prv_ptr[i]:self.prv_ptr[i + 1]].tolist()
            eff = self.eff[self.eff_ptr[i]:self.eff_ptr[i + 1]].tolist()
            args = " ".join(self.objects[a] for a in self.op_args[i] if a >= 0)
            out += ["begin_operator", f"{self.schema_names[self.op_schema[i]]} {args}",
                    str(len(prv)),
                    *(f"{a} {b}" for a, b in prv), str(len(eff))]
            for var, pre, post, cv, cval in eff:
                cond = f"1 {cv} {cval}" if cv >= 0 else "0"
                out.append(f"{cond} {var} {pre} {post}")
            out += ["1", "end_operator"]
        out.append("0")
        return "\n".join(out) + "\n"


# ------------------------------------------------------------------------- helpers


def _i64(a: np.ndarray) -> np.ndarray:
    """``a`` as int64, copied only if it is not already (kernels take int64 arrays)."""
    return np.asarray(a, dtype=np.int64)


def _csr(rows: np.ndarray, vals: np.ndarray, n: int, dedupe: bool = False
         ) -> tuple[np.ndarray, np.ndarray]:
    """CSR of (row, value) entries, values ascending within a row."""
    rows = _i64(rows)
    vals = _i64(vals)
    order = np.lexsort([vals, rows])
    rows, vals = rows[order], vals[order]
    if dedupe and len(rows):
        keep = np.ones(len(rows), dtype=bool)
        keep[1:] = (rows[1:] != rows[:-1]) | (vals[1:] != vals[:-1])
        rows, vals = rows[keep], vals[keep]
    ptr = np.zeros(n + 1, dtype=np.int32)
    np.cumsum(np.bincount(rows, minlength=n), out=ptr[1:])
    return ptr, vals.astype(np.int32)


def _member_rows(rows: np.ndarray, vals: np.ndarray, rows2: np.ndarray, vals2: np.ndarray
                 ) -> np.ndarray:
    """Whether each (row, val) is among the (rows2, vals2) pairs."""
    if len(rows) == 0 or len(rows2) == 0:
        return np.zeros(len(rows), dtype=bool)
    big = int(max(vals.max(initial=0), vals2.max(initial=0))) + 1
    a = _i64(rows) * big + vals
    b = _i64(rows2) * big + vals2
    if len(b) > 1 and not bool((b[1:] >= b[:-1]).all()):
        b = np.sort(b)
    pos = np.searchsorted(b, a)
    pos[pos >= len(b)] = 0
    return b[pos] == a


def _lookup_cond(cv: np.ndarray, cval: np.ndarray, var: np.ndarray) -> np.ndarray:
    """Per row, the condition value on each ``var`` entry (-1: none; var -1 gives -1)."""
    if cv.shape[1] == 0 or var.shape[1] == 0:
        return np.full(var.shape, -1, dtype=np.int64)
    hit = (cv[:, None, :] == var[:, :, None]) & (var[:, :, None] >= 0)
    any_ = hit.any(axis=2)
    idx = hit.argmax(axis=2)
    got = np.take_along_axis(cval, idx, axis=1)
    return np.where(any_, got, -1)


# ------------------------------------------------------------------------- translation


def translate(domain: Domain, g: Grounding, *, max_candidates: int = 100_000,
              max_invariant_seconds: float = 300.0, reorder: bool = True,
              deadline: float | None = None) -> FDRTask:
    """The finite-domain task of a grounding (see the module docstring for the stages;
    ``reorder=False`` stops before the last, the variable order). ``deadline`` (a
    ``time.perf_counter()`` value) is checked between stages and bounds the invariant
    synthesis; passed, it raises :class:`~utamp.errors.OutOfTime`."""
    t0 = time.perf_counter()
    n_facts = g.n_facts
    finder = InvariantFinder(domain, fg.never_equal(g))
    if deadline is not None:
        max_invariant_seconds = min(max_invariant_seconds, max(0.0, deadline - t0))
    invariants, inv_stats = finder.find(max_candidates, max_invariant_seconds)
    check_deadline(deadline, "translating")
    t1 = time.perf_counter()
    rank = fg.fd_atom_order(g)
    groups = fg.sort_groups(fg.instantiate(invariants, g), rank)
    mgroups = fg.mutex_groups(groups, n_facts)
    chosen = fg.choose(groups, n_facts, set(g.goal_neg), rank)
    t2 = time.perf_counter()

    var_of = np.full(n_facts, -1, dtype=np.int64)
    val_of = np.full(n_facts, -1, dtype=np.int64)
    for v, grp in enumerate(chosen):
        var_of[grp] = v
        val_of[grp] = np.arange(len(grp))
    rng = np.array([len(grp) + 1 for grp in chosen], dtype=np.int64)
    atoms = _fd_atoms(g)
    names = []
    for grp in chosen:
        fs = np.asarray(grp).tolist()  # list indexing by numpy ints is slow
        names.append([f"Atom {atoms[f]}" for f in fs]
                     + [f"NegatedAtom {atoms[fs[0]]}" if len(fs) == 1 else NONE])

    init = rng - 1
    ini = np.flatnonzero(g.init)
    init[var_of[ini]] = val_of[ini]
    goal_pairs = [(int(var_of[f]), int(val_of[f])) for f in g.goal_pos]
    goal_pairs += [(int(var_of[f]), 1) for f in g.goal_neg]
    stats = dict(inv_stats, invariant_s=t1 - t0, groups_s=t2 - t1, mutex_groups=len(groups))
    base = dict(schema_names=g.schema_names, objects=g.objects)
    if g.goal_false or len({v for v, _ in goal_pairs}) < len(set(goal_pairs)):
        return _trivial(base, "the goal contradicts itself or the static facts", stats)

    check_deadline(deadline, "translating")
    ops = _translate_ops_fast(g, var_of, val_of, rng, mgroups)
    check_deadline(deadline, "translating")
    t3 = time.perf_counter()
    stats["operators_translated"] = int(len(ops[4]))
    task = FDRTask(value_names=names, init=init, goal=np.array(sorted(set(goal_pairs)),
                                                               dtype=np.int64).reshape(-1, 2),
                   prv_ptr=ops[0], prv=ops[1], eff_ptr=ops[2], eff=ops[3], op_row=ops[4],
                   op_schema=g.op_schema[ops[4]], op_args=g.op_args[ops[4]],
                   mutexes=[sorted((int(var_of[f]), int(val_of[f])) for f in m)
                            for m in mgroups if len(m) > 1],
                   stats=stats, **base)
    task = _simplify(task)
    t4 = time.perf_counter()
    if task.unsolvable is None and reorder:
        task = _reorder(task)
    t5 = time.perf_counter()
    task.stats.update(translate_ops_s=t3 - t2, simplify_s=t4 - t3, order_s=t5 - t4,
                      translate_s=t5 - t0)
    return task


def _fd_atoms(g: Grounding) -> list[str]:
    """Every fact as FD prints an atom: ``pred(a, b)``."""
    objs, preds = g.objects, g.fluent_preds
    return [f"{preds[p]}({', '.join(objs[a] for a in row if a >= 0)})"
            for p, row in zip(g.fact_pred.tolist(), g.fact_args.tolist(), strict=True)]


def _trivial(base: dict, why: str, stats: dict) -> FDRTask:
    z = np.zeros(1, dtype=np.int32)
    return FDRTask(value_names=[["Atom dummy(val1)", "Atom dummy(val2)"]],
                   init=np.zeros(1, np.int64), goal=np.array([[0, 1]], np.int64),
                   prv_ptr=z, prv=np.zeros((0, 2), np.int64), eff_ptr=z,
                   eff=np.zeros((0, 5), np.int64), op_row=np.zeros(0, np.int64),
                   op_schema=np.zeros(0, np.int32), op_args=np.zeros((0, 0), np.int32),
                   unsolvable=why, stats=stats, metric=True, **base)


def _dedupe_cols(m: np.ndarray) -> np.ndarray:
    """Each row's repeated entries replaced by -1."""
    if m.shape[1] < 2:
        return m
    s = np.sort(m, axis=1)
    dup = np.zeros_like(s, dtype=bool)
    dup[:, 1:] = s[:, 1:] == s[:, :-1]
    return np.where(dup | (s < 0), -1, s)


def _translate_ops_fast(g: Grounding, var_of, val_of, rng, mgroups):
    """All operators, ordered as FD orders them: (prv_ptr, prv, eff_ptr, eff, op_row). One
    kernel pass per ground action; only actions to be multiplied out take the numpy path."""
    from . import fdr_kernels as K
    n = g.op_schema.shape[0]
    i64 = np.int64
    P = _i64(g.pre)
    NEG = _i64(g.neg) if g.neg.size else np.zeros((n, 0), i64)
    A = _i64(g.add)
    D = _i64(g.dele)
    m_rows = [f for grp in mgroups if len(grp) > 1 for f in grp]
    m_ids = [k for k, grp in enumerate(mgroups) if len(grp) > 1 for _ in grp]
    f2m_ptr, f2m = _csr(np.array(m_rows, i64), np.array(m_ids, i64), len(var_of))
    status, e_cnt, effs, p_cnt, prvs = K.translate_rows(
        P, NEG, A, D, _i64(var_of), _i64(val_of), _i64(rng), _i64(f2m_ptr), _i64(f2m),
        len(mgroups))
    rows = np.flatnonzero(status == 0)
    multi = np.flatnonzero(status == 2)
    if not len(multi):  # one operator per row: gather the rows in FD's order at once
        return _compact(rows[_name_order(g, rows)], e_cnt, effs, p_cnt, prvs)
    parts = [_compact(rows, e_cnt, effs, p_cnt, prvs)]
    Pd = _dedupe_cols(P)
    pv = np.where(Pd >= 0, var_of[np.maximum(Pd, 0)], -1)
    pval = np.where(Pd >= 0, val_of[np.maximum(Pd, 0)], -1)
    nvar = np.where(NEG >= 0, var_of[np.maximum(NEG, 0)], -1)
    nval = np.where(NEG >= 0, val_of[np.maximum(NEG, 0)], -1)
    for r in multi:
        parts.append(_multiplied_out(int(r), pv, pval, nvar, nval, None, A, D, var_of,
                                     val_of, rng))
    return _merge_in_fd_order(g, parts)


def _compact(rows, e_cnt, effs, p_cnt, prvs):
    """Kernel output (padded per row) -> (prv_ptr, prv, eff_ptr, eff, op_row) for ``rows``."""
    from . import fdr_kernels as K
    rows = np.asarray(rows, dtype=np.int64)
    we, wp = effs.shape[1], prvs.shape[1]
    n = effs.shape[0]
    eptr, eff = K.gather_rows(np.arange(n + 1, dtype=np.int64) * we, effs.reshape(-1, 5),
                              rows, _i64(e_cnt[rows]))
    pptr, prv = K.gather_rows(np.arange(n + 1, dtype=np.int64) * wp, prvs.reshape(-1, 2),
                              rows, _i64(p_cnt[rows]))
    return pptr, prv, eptr, eff, rows


def _ops_from_conditions(rows, cv, cval, A, D, var_of, val_of, rng, fixed=None):
    """Effects and prevail conditions for operators ``rows`` whose conditions are the
    (var, val) matrix pair ``cv``/``cval`` (``fixed``: these matrices are already per
    operator rather than per grounding row)."""
    sel = rows if fixed is None else np.arange(len(rows))
    cv, cval = cv[sel], cval[sel]
    A, D = A[rows], D[rows]
    m = len(rows)
    av = np.where(A >= 0, var_of[np.maximum(A, 0)], -1)
    aval = np.where(A >= 0, val_of[np.maximum(A, 0)], -1)
    dv = np.where(D >= 0, var_of[np.maximum(D, 0)], -1)
    dval = np.where(D >= 0, val_of[np.maximum(D, 0)], -1)
    if D.size and A.size:
        add_on = ((dv[:, :, None] == av[:, None, :]) & (dv[:, :, None] >= 0)).any(axis=2)
    else:
        add_on = np.zeros(D.shape, dtype=bool)
    a_pre = _lookup_cond(cv, cval, av)
    d_pre = _lookup_cond(cv, cval, dv)
    none = rng - 1
    # add effects
    a_keep = (av >= 0) & (a_pre != aval)
    # deletes without an add on their variable set "none of those"
    d_live = (dv >= 0) & ~add_on
    d_ok = d_live & ((d_pre < 0) | (d_pre == dval))
    d_post = np.where(dv >= 0, none[np.maximum(dv, 0)], -1)
    d_bin = rng[np.maximum(dv, 0)] == 2
    d_cond = d_ok & (d_pre < 0) & ~d_bin
    r_a, c_a = np.nonzero(a_keep)
    r_d, c_d = np.nonzero(d_ok)
    ev = np.concatenate([av[r_a, c_a], dv[r_d, c_d]])
    epre = np.concatenate([a_pre[r_a, c_a], d_pre[r_d, c_d]])
    epost = np.concatenate([aval[r_a, c_a], d_post[r_d, c_d]])
    ecv = np.concatenate([np.full(len(r_a), -1), np.where(d_cond[r_d, c_d], dv[r_d, c_d], -1)])
    ecval = np.concatenate([np.full(len(r_a), -1),
                            np.where(d_cond[r_d, c_d], dval[r_d, c_d], -1)])
    erow = np.concatenate([r_a, r_d])
    e = _i64(np.stack([ev, epre, epost, ecv, ecval], axis=1))
    order = np.lexsort([e[:, 4], e[:, 3], e[:, 2], e[:, 1], e[:, 0], erow])
    erow, e = erow[order], e[order]
    if len(erow):
        keep = np.ones(len(erow), dtype=bool)
        keep[1:] = (erow[1:] != erow[:-1]) | (e[1:] != e[:-1]).any(axis=1)
        erow, e = erow[keep], e[keep]
    has_eff = np.bincount(erow, minlength=m) > 0
    # prevail: conditions on variables without an effect
    r_c, c_c = np.nonzero(cv >= 0)
    pvar, pvl = cv[r_c, c_c], cval[r_c, c_c]
    affected = _member_rows(r_c, pvar, erow, e[:, 0])
    r_c, pvar, pvl = r_c[~affected], pvar[~affected], pvl[~affected]
    order = np.lexsort([pvl, pvar, r_c])
    r_c, pvar, pvl = r_c[order], pvar[order], pvl[order]
    if len(r_c):
        keep = np.ones(len(r_c), dtype=bool)
        keep[1:] = (r_c[1:] != r_c[:-1]) | (pvar[1:] != pvar[:-1])
        r_c, pvar, pvl = r_c[keep], pvar[keep], pvl[keep]
    live = np.flatnonzero(has_eff)
    new = np.full(m, -1, dtype=np.int64)
    new[live] = np.arange(len(live))
    ke = has_eff[erow]
    kp = has_eff[r_c]
    eptr = np.zeros(len(live) + 1, dtype=np.int32)
    np.cumsum(np.bincount(new[erow[ke]], minlength=len(live)), out=eptr[1:])
    pptr = np.zeros(len(live) + 1, dtype=np.int32)
    np.cumsum(np.bincount(new[r_c[kp]], minlength=len(live)), out=pptr[1:])
    prv = _i64(np.stack([pvar[kp], pvl[kp]], axis=1)).reshape(-1, 2)
    return pptr, prv, eptr, e[ke].reshape(-1, 5), np.asarray(rows)[live]


def _multiplied_out(r, pv, pval, nvar, nval, open_neg, A, D, var_of, val_of, rng):
    """An operator with ``(not p)`` on a variable of more than two values: one operator per
    combination of the other values (smallest sets first, as FD multiplies out)."""
    cond: dict[int, set[int]] = {}
    for v, x in zip(pv[r].tolist(), pval[r].tolist(), strict=True):
        if v >= 0:
            cond[v] = {x}
    for j in np.flatnonzero(nvar[r] >= 0):
        v, x = int(nvar[r, j]), int(nval[r, j])
        others = set(range(int(rng[v]))) - {x}
        if v in cond:
            cond[v] &= others
        else:
            cond[v] = others
    if any(not s for s in cond.values()):
        return _ops_from_conditions(np.zeros(0, np.int64), np.zeros((0, 0), np.int64),
                                    np.zeros((0, 0), np.int64), A, D, var_of, val_of, rng,
                                    fixed=True)
    items = sorted(cond.items(), key=lambda kv: len(kv[1]))
    combos = [dict()]
    for v, vals in items:
        combos = [dict(c, **{str(v): x}) for c in combos for x in sorted(vals)]
    width = len(items)
    cvm = np.full((len(combos), width), -1, dtype=np.int64)
    cvalm = np.full((len(combos), width), -1, dtype=np.int64)
    for i, c in enumerate(combos):
        for j, (k, x) in enumerate(c.items()):
            cvm[i, j], cvalm[i, j] = int(k), x
    rows = np.full(len(combos), r, dtype=np.int64)
    return _ops_from_conditions(rows, cvm, cvalm, A, D, var_of, val_of, rng, fixed=True)


def _merge_in_fd_order(g: Grounding, parts):
    """Concatenate operator blocks and sort them by (name, prevail, effects)."""
    pptrs, prvs, eptrs, effs, rows = zip(*parts, strict=True)
    op_row = _i64(np.concatenate(rows))
    n = len(op_row)

    def cat(ptrs, vals, width):
        counts = _i64(np.concatenate([np.diff(p) for p in ptrs]))
        ptr = np.zeros(n + 1, dtype=np.int32)
        np.cumsum(counts, out=ptr[1:])
        return ptr, np.concatenate(vals).reshape(-1, width)

    pptr, prv = cat(pptrs, prvs, 2)
    eptr, eff = cat(eptrs, effs, 5)
    order = _name_order(g, op_row)
    # operators of one name (multiplied out) by their prevail and effect lists
    srt = op_row[order]
    same = np.flatnonzero(srt[1:] == srt[:-1])
    if len(same):
        order = order.tolist()
        i = 0
        while i < n:
            j = i
            while j + 1 < n and op_row[order[j + 1]] == op_row[order[i]]:
                j += 1
            if j > i:
                block = order[i:j + 1]
                block.sort(key=lambda o: (prv[pptr[o]:pptr[o + 1]].tolist(),
                                          eff[eptr[o]:eptr[o + 1]].tolist()))
                order[i:j + 1] = block
            i = j + 1
        order = np.array(order, dtype=np.int64)
    return _take_ops(pptr, prv, eptr, eff, op_row, order)


def _name_order(g: Grounding, op_row: np.ndarray) -> np.ndarray:
    """Positions of ``op_row`` sorted as FD sorts operator names: schema name, then the
    argument names token by token (stable)."""
    n = len(op_row)
    schema_rank = np.argsort(np.argsort(np.array(g.schema_names, dtype=object)))
    obj_rank = np.argsort(np.argsort(np.array(g.objects, dtype=object))) if g.objects \
        else np.zeros(0, np.int64)
    args = g.op_args[op_row]
    argk = np.where(args >= 0, obj_rank[np.maximum(args, 0)] if len(obj_rank) else 0, -1)
    keys = [argk[:, j] for j in range(argk.shape[1] - 1, -1, -1)]
    return np.lexsort([np.arange(n), *keys, schema_rank[g.op_schema[op_row]]])


def _take_ops(pptr, prv, eptr, eff, op_row, order):
    from . import fdr_kernels as K
    order = np.asarray(order, dtype=np.int64)
    whole = np.full(len(order), -1, dtype=np.int64)
    a, b = K.gather_rows(_i64(pptr), _i64(prv), order, whole)
    c, d = K.gather_rows(_i64(eptr), _i64(eff), order, whole)
    return a, b, c, d, op_row[order]


# ------------------------------------------------------------------------- simplification


def _simplify(t: FDRTask) -> FDRTask:
    """Drop values unreachable in their domain transition graph, then one-valued variables."""
    from . import fdr_kernels as K
    ranges = np.array(t.ranges, dtype=np.int64)
    e = t.eff
    offs = np.zeros(t.n_vars + 1, dtype=np.int64)
    np.cumsum(ranges, out=offs[1:])
    eff_pre = np.where(e[:, 1] >= 0, e[:, 1], np.where(e[:, 3] == e[:, 0], e[:, 4], -1))
    reach = K.dtg_reachable(_i64(e), _i64(eff_pre),
                            _i64(t.init), offs)
    # renaming: new value per (var, val); -1 never true; -2 always true (variable removed)
    # per variable: its reachable values renumbered 0.. in order; a variable with one
    # reachable value (its initial one) goes
    cs = np.cumsum(reach)
    before = cs[offs[:-1]] - reach[offs[:-1]]       # reachable values of earlier variables
    n_reach = cs[offs[1:] - 1] - before
    kept = n_reach > 1
    new_var = np.where(kept, np.cumsum(kept) - 1, -1)
    var_of_val = np.repeat(np.arange(t.n_vars), ranges)
    flat = np.where(reach & kept[var_of_val], cs - 1 - before[var_of_val], -1)
    gone = np.flatnonzero(~kept)
    flat[offs[gone] + t.init[gone]] = -2
    hit = np.flatnonzero(reach & kept[var_of_val]).tolist()
    names = [[] for _ in range(int(kept.sum()))]
    nv_list = new_var[var_of_val].tolist()
    offs_list = offs.tolist()
    vov = var_of_val.tolist()
    for x in hit:
        v = vov[x]
        names[nv_list[x]].append(t.value_names[v][x - offs_list[v]])
    removed = int((flat < 0).sum())

    def tr(var, val):
        return flat[offs[var] + val]

    gv = tr(t.goal[:, 0], t.goal[:, 1]) if len(t.goal) else np.zeros(0, np.int64)
    if (gv == -1).any():
        return _trivial(dict(schema_names=t.schema_names, objects=t.objects),
                        "a goal value is unreachable", t.stats)
    keep_g = gv >= 0
    goal = np.stack([new_var[t.goal[keep_g, 0]], gv[keep_g]], 1) if keep_g.any() \
        else np.zeros((0, 2), np.int64)
    keep, pptr, prv, eptr, eff = K.rename_ops(_i64(t.prv_ptr), _i64(t.prv), _i64(t.eff_ptr),
                                              _i64(e), offs, flat, new_var)
    live = np.flatnonzero(keep)
    init = flat[offs[:-1][kept] + t.init[kept]].astype(np.int64)
    mutexes = []
    flat_l, nvar_l = flat.tolist(), new_var.tolist()
    for mg in t.mutexes:
        facts = [(nvar_l[v], flat_l[offs_list[v] + x]) for v, x in mg
                 if flat_l[offs_list[v] + x] >= 0]
        if len(facts) >= 2:
            mutexes.append(facts)
    stats = dict(t.stats, removed_values=removed, operators_removed=t.n_ops - len(live))
    out = FDRTask(value_names=names, init=init, goal=goal, prv_ptr=pptr, prv=prv,
                  eff_ptr=eptr, eff=eff, op_row=t.op_row[live], op_schema=t.op_schema[live],
                  op_args=t.op_args[live], schema_names=t.schema_names, objects=t.objects,
                  mutexes=mutexes, stats=stats)
    if len(goal) == 0:
        out.stats["trivially_solvable"] = True
    return out


# ------------------------------------------------------------------------- variable order


def _causal_graph(t: FDRTask) -> tuple[dict[int, dict[int, int]], list[set[int]]]:
    """Weighted pre -> eff arcs (one per operator, effect and condition) and predecessors."""
    n = t.n_vars
    prow = _i64(csr_rows(t.prv_ptr))
    erow = _i64(csr_rows(t.eff_ptr))
    e = t.eff
    hp = e[:, 1] >= 0
    # sources per operator: prevail vars and preconditioned effect vars (with repeats)
    srow = np.concatenate([prow, erow[hp]])
    svar = np.concatenate([t.prv[:, 0], e[hp, 0]])
    o = np.argsort(srow, kind="stable")
    srow, svar = srow[o], svar[o]
    s_ptr = np.zeros(t.n_ops + 1, dtype=np.int64)
    np.cumsum(np.bincount(srow, minlength=t.n_ops), out=s_ptr[1:])
    cnt = (s_ptr[erow + 1] - s_ptr[erow])
    tgt = np.repeat(e[:, 0], cnt)
    starts = np.repeat(s_ptr[erow], cnt)
    offs = np.arange(int(cnt.sum())) - np.repeat(np.cumsum(cnt) - cnt, cnt)
    src = svar[starts + offs]
    hc = e[:, 3] >= 0
    src = np.concatenate([src, e[hc, 3]])
    tgt = np.concatenate([tgt, e[hc, 0]])
    m = src != tgt
    key = src[m] * n + tgt[m]
    if n * n <= 50_000_000:
        w = np.bincount(key, minlength=n * n)
        uniq = np.flatnonzero(w)
        w = w[uniq]
    else:
        uniq, w = np.unique(key, return_counts=True)
    graph: dict[int, dict[int, int]] = {}
    preds: list[set[int]] = [set() for _ in range(n)]
    for k, c in zip(uniq.tolist(), w.tolist(), strict=True):
        s, d = divmod(k, n)
        graph.setdefault(s, {})[d] = c
        preds[d].add(s)
    return graph, preds


def _sccs(n: int, adj: list[list[int]]) -> list[list[int]]:
    """Tarjan's components, iteratively, in topological order (sources first)."""
    index: dict[int, int] = {}
    low: dict[int, int] = {}
    on: dict[int, int] = {}
    stack: list[int] = []
    out: list[list[int]] = []
    counter = 0
    for root in range(n):
        if root in index:
            continue
        work = [(root, 0)]
        counter += 1
        index[root] = low[root] = counter
        on[root] = len(stack)
        stack.append(root)
        while work:
            v, i = work[-1]
            succ = adj[v]
            if i < len(succ):
                work[-1] = (v, i + 1)
                w = succ[i]
                if w not in index:
                    counter += 1
                    index[w] = low[w] = counter
                    on[w] = len(stack)
                    stack.append(w)
                    work.append((w, 0))
                elif w in on:
                    low[v] = min(low[v], index[w])
                continue
            work.pop()
            if work:
                u = work[-1][0]
                low[u] = min(low[u], low[v])
            if low[v] == index[v]:
                comp = stack[on[v]:]
                del stack[on[v]:]
                for x in comp:
                    del on[x]
                out.append(comp)
    out.reverse()
    return out


def _order_by_causal_graph(t: FDRTask, goal_vars: set[int]) -> list[int]:
    """:func:`.fdr_kernels.variable_order` for tasks too large for a dense weight matrix."""
    graph, preds = _causal_graph(t)
    n = t.n_vars
    adj = [sorted(graph.get(v, {})) for v in range(n)]
    ordering: list[int] = []
    for comp in _sccs(n, adj):
        if len(comp) == 1:
            ordering.append(comp[0])
            continue
        cset = set(comp)
        sub: dict[int, list[tuple[int, int]]] = {}
        for v in comp:
            arcs = sub.setdefault(v, [])
            for d, w in sorted(graph.get(v, {}).items()):
                if d in cset:
                    if d in goal_vars:
                        arcs.append((d, 100000 + w))
                    arcs.append((d, w))
        ordering.extend(_max_dag(sub, comp))
    needed = np.zeros(n, dtype=bool)
    stack = list(goal_vars)
    for v in stack:
        needed[v] = True
    while stack:
        v = stack.pop()
        for u in preds[v]:
            if not needed[u]:
                needed[u] = True
                stack.append(u)
    return [v for v in ordering if needed[v]]


def _max_dag(sub: dict[int, list[tuple[int, int]]], order: list[int]) -> list[int]:
    """Inside a component: repeatedly take a variable of least incoming weight (goal arcs
    weigh 100000 more), earliest in ``order`` among equals, and remove its out-arcs."""
    incoming: dict[int, int] = {}
    for arcs in sub.values():
        for d, w in arcs:
            incoming[d] = incoming.get(d, 0) + w
    buckets: dict[int, deque] = {}
    for v in order:
        buckets.setdefault(incoming.get(v, 0), deque()).append(v)
    heap = list(buckets)
    heapq.heapify(heap)
    done: set[int] = set()
    result: list[int] = []
    while heap:
        key = heap[0]
        pick = None
        entries = buckets[key]
        while entries and (pick is None or pick in done or key > incoming.get(pick, 0)):
            pick = entries.popleft()
        if not entries:
            del buckets[key]
            heapq.heappop(heap)
        if pick is None or pick in done:
            continue
        done.add(pick)
        result.append(pick)
        for d, w in sub.get(pick, ()):
            if d in done:
                continue
            w %= 100000
            if w == 0:
                continue
            nw = incoming.get(d, 0) - w
            incoming[d] = nw
            if nw not in buckets:
                heapq.heappush(heap, nw)
                buckets[nw] = deque()
            buckets[nw].append(d)
    return result


def _reorder(t: FDRTask) -> FDRTask:
    n = t.n_vars
    goal_vars = set(t.goal[:, 0].tolist())
    if n * n <= 16_000_000:
        from . import fdr_kernels as K
        w = K.causal_weights(_i64(t.prv_ptr), _i64(t.prv),
                             _i64(t.eff_ptr), _i64(t.eff), n)
        is_goal = np.zeros(n, dtype=np.bool_)
        is_goal[list(goal_vars)] = True
        order = K.variable_order(w, is_goal).tolist()
    else:
        order = _order_by_causal_graph(t, goal_vars)
    new = np.full(n, -1, dtype=np.int64)
    new[order] = np.arange(len(order))
    # effects on dropped variables go; effect conditions on them too; order kept
    from . import fdr_kernels as K
    has, pptr, prv, eptr, ee = K.reorder_ops(
        _i64(t.prv_ptr), _i64(t.prv), _i64(t.eff_ptr),
        _i64(t.eff), new)
    live = np.flatnonzero(has)
    goal = t.goal.copy()
    goal[:, 0] = new[goal[:, 0]]
    goal = goal[np.lexsort([goal[:, 1], goal[:, 0]])]
    mutexes = []
    for mg in t.mutexes:
        facts = [(int(new[v]), x) for v, x in mg if new[v] >= 0]
        if facts and len({v for v, _ in facts}) > 1:
            mutexes.append(facts)
    return FDRTask(value_names=[t.value_names[v] for v in order], init=t.init[order],
                   goal=goal, prv_ptr=pptr, prv=prv, eff_ptr=eptr, eff=ee,
                   op_row=t.op_row[live], op_schema=t.op_schema[live],
                   op_args=t.op_args[live], schema_names=t.schema_names, objects=t.objects,
                   mutexes=mutexes,
                   stats=dict(t.stats, variables_unneeded=n - len(order),
                              operators_unneeded=t.n_ops - len(live)))


_WARM = {"done": False}
_TINY_DOMAIN = """(define (domain warm) (:requirements :strips :negative-preconditions)
  (:predicates (at ?x ?y) (free ?y) (p))
  (:action go :parameters (?x ?y ?z)
    :precondition (and (at ?x ?y) (free ?z) (not (p)))
    :effect (and (at ?x ?z) (not (at ?x ?y)) (free ?y) (not (free ?z)))))"""
_TINY_PROBLEM = """(define (problem w) (:domain warm) (:objects a b c)
  (:init (at a b) (free c)) (:goal (at a c)))"""


def warm_up() -> float:
    """Load (or compile) the translation's numba kernels on a tiny task; seconds spent,
    once a process (reported as ``jit_s``, like the search's)."""
    if _WARM["done"]:
        return 0.0
    from . import compiled
    if compiled.uses_aot("search"):      # built at install; its load is the search's
        _WARM["done"] = True
        return 0.0
    from .ground import ground_actions
    from .pddl import parse_domain, parse_problem
    t0 = time.perf_counter()
    from .jit_notice import watch
    dom = parse_domain(_TINY_DOMAIN)
    with watch("translation"):
        translate(dom, ground_actions(dom, parse_problem(_TINY_PROBLEM, dom))).ground_task()
    _WARM["done"] = True
    return time.perf_counter() - t0


__all__ = ["FDRTask", "translate", "warm_up", "NONE"]
