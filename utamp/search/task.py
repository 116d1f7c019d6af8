"""The grounded task as flat arrays: what the numba search and heuristics consume.

Operators are rows of three CSR matrices (preconditions, add effects, delete effects) over
dense fact ids. Names are kept beside the arrays for printing plans; operator names are
formatted on demand, because large U-TAMP tasks have 10^5 operators and plans use a few.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field

import numpy as np

from .prune_kernels import select_rows


def csr_from_padded(mat: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Rows of a ``-1``-padded id matrix -> (ptr, idx) with each row sorted and de-duplicated."""
    r = mat.shape[0]
    if mat.shape[1] == 0:
        return np.zeros(r + 1, dtype=np.int32), np.zeros(0, dtype=np.int32)
    m = np.sort(mat, axis=1)
    keep = m >= 0
    keep[:, 1:] &= m[:, 1:] != m[:, :-1]
    counts = keep.sum(axis=1)
    ptr = np.zeros(r + 1, dtype=np.int32)
    np.cumsum(counts, out=ptr[1:])
    return ptr, m[keep].astype(np.int32)


def csr_to_padded(ptr: np.ndarray, idx: np.ndarray) -> np.ndarray:
    """CSR -> ``-1``-padded matrix, one row per CSR row."""
    counts = np.diff(ptr)
    width = int(counts.max()) if len(counts) else 0
    out = np.full((len(counts), width), -1, dtype=np.int64)
    rows = csr_rows(ptr)
    cols = np.arange(len(idx)) - np.repeat(ptr[:-1].astype(np.int64), counts)
    out[rows, cols] = idx
    return out


def csr_rows(ptr: np.ndarray) -> np.ndarray:
    """Row index of every entry of a CSR matrix."""
    return np.repeat(np.arange(len(ptr) - 1, dtype=np.int32), np.diff(ptr))


def csr_filter(ptr: np.ndarray, idx: np.ndarray, keep_entry: np.ndarray
               ) -> tuple[np.ndarray, np.ndarray]:
    """Drop entries where ``keep_entry`` is False."""
    rows = csr_rows(ptr)[keep_entry]
    counts = np.bincount(rows, minlength=len(ptr) - 1)
    nptr = np.zeros(len(ptr), dtype=np.int32)
    np.cumsum(counts, out=nptr[1:])
    return nptr, idx[keep_entry]


def csr_select_rows(ptr: np.ndarray, idx: np.ndarray, rows: np.ndarray
                    ) -> tuple[np.ndarray, np.ndarray]:
    """Keep the given rows (in the given order)."""
    if ptr.dtype == np.int32 and idx.dtype == np.int32 and len(rows) > 1024:
        # one pass where numpy made five (a table of 100 boxes: 12 selections of 800,000 rows)
        return select_rows(np.ascontiguousarray(ptr), np.ascontiguousarray(idx),
                           np.ascontiguousarray(rows, dtype=np.int64))
    counts = (ptr[rows + 1] - ptr[rows]).astype(np.int64)
    nptr = np.zeros(len(rows) + 1, dtype=np.int32)
    np.cumsum(counts, out=nptr[1:])
    starts = np.repeat(ptr[rows].astype(np.int64), counts)
    offs = np.arange(int(counts.sum()), dtype=np.int64) - np.repeat(nptr[:-1].astype(np.int64),
                                                                    counts)
    return nptr, idx[starts + offs]


def csr_transpose(ptr: np.ndarray, idx: np.ndarray, ncols: int
                  ) -> tuple[np.ndarray, np.ndarray]:
    """Column -> rows lists (rows ascending within each column)."""
    rows = csr_rows(ptr)
    # numpy sorts 16-bit keys stably by radix sort, in linear time
    keys = idx.astype(np.uint16) if ncols <= 1 << 16 else idx
    order = np.argsort(keys, kind="stable")
    counts = np.bincount(idx, minlength=ncols)
    tptr = np.zeros(ncols + 1, dtype=np.int32)
    np.cumsum(counts, out=tptr[1:])
    return tptr, rows[order].astype(np.int32)


def op_label(schema_names, objects, schema: int, args) -> str:
    """An operator as IPC prints it: ``(name arg ...)``."""
    return "(" + " ".join([schema_names[schema], *(objects[a] for a in args if a >= 0)]) + ")"


@dataclass
class GroundTask:
    """A STRIPS task over dense fact ids 0..n_facts-1, unit costs."""

    facts: list[str]
    init: np.ndarray          # int32 ids of the facts true initially
    goal: np.ndarray          # int32 ids of the goal facts
    pre_ptr: np.ndarray
    pre_idx: np.ndarray
    add_ptr: np.ndarray
    add_idx: np.ndarray
    del_ptr: np.ndarray
    del_idx: np.ndarray
    op_schema: np.ndarray     # int32: index into schema_names
    op_args: np.ndarray       # int32 (n_ops, max arity), -1 padded: indices into objects
    schema_names: tuple[str, ...]
    objects: tuple[str, ...]
    relaxed_unsolvable: bool = False
    stats: dict = field(default_factory=dict)
    # order in which successors are generated: a permutation of the operator ids (None: by
    # id). Fast Downward generates them sorted by precondition; bench/fd_sas.py uses this.
    succ_rank: np.ndarray | None = None

    @property
    def n_facts(self) -> int:
        return len(self.facts)

    @property
    def n_ops(self) -> int:
        return len(self.op_schema)

    def op_name(self, i: int) -> str:
        return op_label(self.schema_names, self.objects, self.op_schema[i], self.op_args[i])

    def op_step(self, i: int) -> tuple[str, tuple[str, ...]]:
        """Operator ``i`` as (schema name, object arguments)."""
        return (self.schema_names[self.op_schema[i]],
                tuple(self.objects[a] for a in self.op_args[i] if a >= 0))

    def op_facts(self, i: int) -> tuple[list[str], list[str], list[str]]:
        """Readable (pre, add, del) of operator ``i``, for debugging and tests."""
        def part(ptr, idx):
            return [self.facts[f] for f in idx[ptr[i]:ptr[i + 1]]]
        return (part(self.pre_ptr, self.pre_idx), part(self.add_ptr, self.add_idx),
                part(self.del_ptr, self.del_idx))


def select_ops(task: GroundTask, ops: np.ndarray) -> GroundTask:
    """``task`` with only the operators ``ops`` (ascending ids), in the same successor
    order: a stage of a goal agenda searched over some of them (utamp.search.agenda). Its
    operator ``i`` is ``task``'s ``ops[i]``."""
    ops = np.asarray(ops, dtype=np.int64)
    pre = csr_select_rows(task.pre_ptr, task.pre_idx, ops)
    add = csr_select_rows(task.add_ptr, task.add_idx, ops)
    dele = csr_select_rows(task.del_ptr, task.del_idx, ops)
    rank = None
    if task.succ_rank is not None:
        order = np.argsort(np.asarray(task.succ_rank)[ops], kind="stable")
        rank = np.empty(len(ops), dtype=np.asarray(task.succ_rank).dtype)
        rank[order] = np.arange(len(ops))
    return dataclasses.replace(task, pre_ptr=pre[0], pre_idx=pre[1], add_ptr=add[0],
                               add_idx=add[1], del_ptr=dele[0], del_idx=dele[1],
                               op_schema=task.op_schema[ops], op_args=task.op_args[ops],
                               succ_rank=rank, relaxed_unsolvable=False, stats={})
