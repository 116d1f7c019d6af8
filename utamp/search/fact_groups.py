"""Mutex groups of ground atoms from lifted invariants, and the variables chosen from them.

An invariant instance whose parameters are fixed by exactly one initially true atom is a
*group*: the reachable atoms it covers, of which at most one is ever true (Helmert 2009,
§5.3). The variables are chosen by the greedy cover of §6 (as Fast Downward's translator
does): repeatedly take the largest group, remove its atoms from every other group; atoms
left over become binary variables. Atoms are ordered as FD orders them (predicate name, then
argument names) and groups as sorted lists of them, so variables and values come out in
FD's order before its simplification and reordering.
"""

from __future__ import annotations

import itertools

import numpy as np

from .ground import Grounding
from .invariants import COUNTED, Invariant


def never_equal(g: Grounding) -> dict[int, list[tuple[int, int]]]:
    """Per schema: parameter pairs that no reachable binding sets to the same object."""
    out: dict[int, list[tuple[int, int]]] = {}
    for k, binds in enumerate(g.bindings):
        n = binds.shape[1]
        if n < 2:
            continue
        out[k] = [(i, j) for i, j in itertools.combinations(range(n), 2)
                  if not bool((binds[:, i] == binds[:, j]).any())]
    return out


def fd_atom_order(g: Grounding) -> np.ndarray:
    """Rank of every fact under FD's atom order: predicate name, then argument names."""
    objs = g.objects
    keys = [(g.fluent_preds[p], tuple(objs[a] for a in row if a >= 0))
            for p, row in zip(g.fact_pred.tolist(), g.fact_args.tolist(), strict=True)]
    order = sorted(range(len(keys)), key=keys.__getitem__)
    rank = np.empty(len(keys), dtype=np.int64)
    rank[order] = np.arange(len(keys))
    return rank


def instantiate(invariants: list[Invariant], g: Grounding) -> list[list[int]]:
    """The groups: each useful invariant instance as the fact ids it covers."""
    pred_id = {p: k for k, p in enumerate(g.fluent_preds)}
    facts_of = [np.flatnonzero(g.fact_pred == k) for k in range(len(g.fluent_preds))]
    init = g.init
    groups: list[list[int]] = []
    for inv in invariants:
        parts = sorted(inv)
        keyed: list[tuple[np.ndarray, list[tuple]]] = []
        counts: dict[tuple, int] = {}
        for part in parts:
            ids = facts_of[pred_id[part.pred]]
            cols = [pos for p in range(part.arity)
                    for pos, q in enumerate(part.args) if q == p]
            rows = g.fact_args[ids][:, cols] if len(ids) else np.zeros((0, len(cols)), int)
            keys = [tuple(r) for r in rows.tolist()]
            keyed.append((ids, keys))
            for f, key in zip(ids.tolist(), keys, strict=True):
                if init[f]:
                    counts[key] = counts.get(key, 0) + 1
        members: dict[tuple, list[int]] = {k: [] for k, c in counts.items() if c == 1}
        for ids, keys in keyed:
            for f, key in zip(ids.tolist(), keys, strict=True):
                lst = members.get(key)
                if lst is not None:
                    lst.append(f)
        groups.extend(members.values())
    return groups


def sort_groups(groups: list[list[int]], rank: np.ndarray) -> list[list[int]]:
    r = rank.tolist()
    srt = [grp if len(grp) == 1 else sorted(grp, key=r.__getitem__) for grp in groups]
    return sorted(srt, key=lambda grp: [r[f] for f in grp])


def choose(groups: list[list[int]], n_facts: int, negative_in_goal: set[int],
           rank: np.ndarray) -> list[list[int]]:
    """Greedy cover: the largest remaining group first; uncovered atoms alone. Ties go to
    the group met last among those of that size (FD's bucket order)."""
    sets = [set(grp) - negative_in_goal for grp in groups]
    by_fact: dict[int, list[set]] = {}
    for s in sets:
        for f in s:
            by_fact.setdefault(f, []).append(s)
    top = max((len(s) for s in sets), default=0)
    buckets: list[list[set]] = [[] for _ in range(top + 1)]
    for s in sets:
        buckets[len(s)].append(s)
    chosen: list[list[int]] = []
    uncovered = set(range(n_facts))
    size = top
    while size > 1:
        bucket = buckets[size]
        picked = None
        while bucket:
            cand = bucket.pop()
            if len(cand) == size:
                picked = cand
                break
            buckets[len(cand)].append(cand)
        if picked is None:
            size -= 1
            continue
        grp = list(picked)
        for f in grp:
            for s in by_fact[f]:
                s.discard(f)
        uncovered.difference_update(grp)
        chosen.append(grp)
    chosen += [[f] for f in uncovered]
    return sort_groups(chosen, rank)


def mutex_groups(groups: list[list[int]], n_facts: int) -> list[list[int]]:
    """Every group found, plus each atom no group covers on its own."""
    covered = set(itertools.chain.from_iterable(groups))
    return list(groups) + [[f] for f in range(n_facts) if f not in covered]


__all__ = ["COUNTED", "never_equal", "fd_atom_order", "instantiate", "sort_groups", "choose",
           "mutex_groups"]
