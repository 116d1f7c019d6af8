"""Operator orders: which of equally good operators the heuristic and the search try first.

Ties decide a lot on tables. Every place of a blocker costs the same in the relaxation, so
h_FF's relaxed plan takes the first one by operator id as the supporter of a free hand,
and the search generates successors in that order too. On sort-clutter the first places
were the goal's own targets (``sblue1``...): a green stick moved out of the way went into
the slot a blue one was to take, and a later stage had to move it again, on a plateau of
every other place at the same h (sort-clutter:24: 4,476 evaluations and 236 steps for
the stages per object). Putting last the operators that take away a precondition of an
operator reaching a goal fact (and reach no goal fact themselves) makes the ties go to
the harmless ones: 85 evaluations and 118 steps there (docs/search.md, "Operator order").

The order is a permutation of operator ids: the task's operators are the same, so
solvability, plans and proofs are the same set; only which plan is found first changes.
PDDL input keeps Fast Downward's order (the search stays FD-exact there).
"""

from __future__ import annotations

import dataclasses

import numpy as np

from .task import GroundTask, csr_rows, csr_select_rows


def goal_clobbers(task: GroundTask) -> np.ndarray:
    """Per operator: it deletes a precondition of an operator adding a goal fact that is
    false initially, and adds no such fact itself."""
    goal = np.zeros(task.n_facts, dtype=bool)
    goal[task.goal] = True
    goal[task.init] = False              # a goal fact true already (the hand empty) no one reaches
    reaches = np.zeros(task.n_ops, dtype=bool)
    reaches[csr_rows(task.add_ptr)[goal[task.add_idx]]] = True
    needed = np.zeros(task.n_facts, dtype=bool)
    needed[task.pre_idx[reaches[csr_rows(task.pre_ptr)]]] = True
    clobbers = np.zeros(task.n_ops, dtype=bool)
    clobbers[csr_rows(task.del_ptr)[needed[task.del_idx]]] = True
    return clobbers & ~reaches


def permuted(task: GroundTask, order: np.ndarray) -> GroundTask:
    """``task`` with operator ``order[i]`` as operator ``i``: successors are generated in
    the new id order, or, where the task sets ``succ_rank``, in its order as before."""
    order = np.asarray(order, dtype=np.int64)
    rows = {}
    for name in ("pre", "add", "del"):
        ptr, idx = csr_select_rows(getattr(task, f"{name}_ptr"), getattr(task, f"{name}_idx"),
                                   order)
        rows[f"{name}_ptr"], rows[f"{name}_idx"] = ptr, idx.astype(np.int32, copy=False)
    rank = None
    if task.succ_rank is not None:       # the same successor order as before
        rank = np.asarray(task.succ_rank)[order]
    return dataclasses.replace(task, **rows, op_schema=task.op_schema[order],
                               op_args=task.op_args[order], succ_rank=rank,
                               stats=dict(task.stats))


def clobbers_last(task: GroundTask) -> GroundTask:
    """``task`` with the :func:`goal_clobbers` operators after the others (each part in
    its old order); ``stats["clobbers_last"]`` counts them."""
    clob = goal_clobbers(task)
    out = permuted(task, np.concatenate([np.flatnonzero(~clob), np.flatnonzero(clob)]))
    out.stats["clobbers_last"] = int(clob.sum())
    return out
