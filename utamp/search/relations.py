"""Small relational algebra on integer numpy tables, the engine under the grounder.

A table is an ``(rows, columns)`` int array of object indices. Joins are hash-free: rows are
turned into order-preserving int64 keys (exact, with rank compression where ``N**k`` would
overflow), then matched with ``searchsorted``; a join of int32 tables whose keys fit runs
as one kernel (:func:`join_rows`). No Python loop runs per row.
"""

from __future__ import annotations

import numpy as np

from .compiled import njit

_LIMIT = np.int64(1) << np.int64(62)


def joint_keys(tables: list[np.ndarray], radix: int) -> list[np.ndarray]:
    """Lexicographic-order-preserving int64 keys, comparable across all ``tables``.

    All tables must have the same number of columns; equal rows get equal keys.
    """
    ncols = tables[0].shape[1]
    sizes = [t.shape[0] for t in tables]
    if ncols == 0:
        return [np.zeros(s, dtype=np.int64) for s in sizes]
    allrows = np.concatenate(tables, axis=0).astype(np.int64, copy=False)
    key = allrows[:, 0].copy()
    bound = radix
    r = np.int64(max(radix, 1))
    for c in range(1, ncols):
        if bound * radix >= _LIMIT:  # compress to dense ranks first: exact, order kept
            uniq, key = np.unique(key, return_inverse=True)
            key = key.astype(np.int64).ravel()
            bound = len(uniq)
        key = key * r + allrows[:, c]
        bound *= radix
    out, start = [], 0
    for s in sizes:
        out.append(key[start:start + s])
        start += s
    return out


def unique_rows(rows: np.ndarray, radix: int) -> np.ndarray:
    """Distinct rows in lexicographic order."""
    if rows.shape[0] <= 1:
        return rows
    (k,) = joint_keys([rows], radix)
    _, idx = np.unique(k, return_index=True)
    return rows[idx]


def member(rows: np.ndarray, table: np.ndarray, radix: int) -> np.ndarray:
    """Boolean mask: which of ``rows`` occur in ``table``."""
    if rows.shape[0] == 0:
        return np.zeros(0, dtype=bool)
    if table.shape[0] == 0:
        return np.zeros(rows.shape[0], dtype=bool)
    kr, kt = joint_keys([rows, table], radix)
    return np.isin(kr, kt)


def lookup(rows: np.ndarray, table: np.ndarray, radix: int) -> np.ndarray:
    """Index of each row in the lexicographically sorted unique ``table``, or -1."""
    if rows.shape[0] == 0:
        return np.zeros(0, dtype=np.int64)
    if table.shape[0] == 0:
        return np.full(rows.shape[0], -1, dtype=np.int64)
    kt, kr = joint_keys([table, rows], radix)
    pos = np.searchsorted(kt, kr)
    pos_c = np.minimum(pos, len(kt) - 1)
    return np.where(kt[pos_c] == kr, pos_c, -1)


@njit(cache=True)
def join_rows(left, lcols, right, rcols, extra, radix):
    """The rows of ``left`` joined with those of ``right`` whose columns ``rcols`` equal
    its ``lcols`` (none: every pair), each extended by the right row's ``extra`` columns:
    left rows in order, each one's partners in ``right``'s order. Keys are the columns in
    base ``radix`` (the caller checks they fit 62 bits). One call where numpy took some
    fifteen, each with its own overhead (the grounder's joins are mostly small)."""
    nl, nr = left.shape[0], right.shape[0]
    kl = np.zeros(nl, np.int64)
    kr = np.zeros(nr, np.int64)
    for c in range(lcols.shape[0]):
        for i in range(nl):
            kl[i] = kl[i] * radix + left[i, lcols[c]]
        for i in range(nr):
            kr[i] = kr[i] * radix + right[i, rcols[c]]
    order = np.argsort(kr, kind="mergesort")
    skr = kr[order]
    lo = np.searchsorted(skr, kl, side="left")
    hi = np.searchsorted(skr, kl, side="right")
    total = 0
    for i in range(nl):
        total += hi[i] - lo[i]
    w = left.shape[1]
    out = np.empty((total, w + extra.shape[0]), dtype=left.dtype)
    p = 0
    for i in range(nl):
        for j in range(lo[i], hi[i]):
            r = order[j]
            for c in range(w):
                out[p, c] = left[i, c]
            for c in range(extra.shape[0]):
                out[p, w + c] = right[r, extra[c]]
            p += 1
    return out


def join(left: np.ndarray, left_vars: list[int], right: np.ndarray, right_vars: list[int],
         radix: int) -> tuple[np.ndarray, list[int]]:
    """Natural join on the variables the two column lists share (a product if none)."""
    shared = [v for v in right_vars if v in left_vars]
    extra = [i for i, v in enumerate(right_vars) if v not in left_vars]
    out_vars = left_vars + [right_vars[i] for i in extra]
    if left.shape[0] == 0 or right.shape[0] == 0:
        return np.zeros((0, len(out_vars)), dtype=left.dtype), out_vars
    if left.dtype == np.int32 and right.dtype == np.int32 and \
            max(radix, 2) ** len(shared) < _LIMIT:
        lcols = np.array([left_vars.index(v) for v in shared], dtype=np.int64)
        rcols = np.array([right_vars.index(v) for v in shared], dtype=np.int64)
        return join_rows(np.ascontiguousarray(left), lcols, np.ascontiguousarray(right), rcols,
                         np.array(extra, dtype=np.int64), np.int64(radix)), out_vars
    if not shared:
        li = np.repeat(np.arange(left.shape[0]), right.shape[0])
        ri = np.tile(np.arange(right.shape[0]), left.shape[0])
    else:
        lcols = [left_vars.index(v) for v in shared]
        rcols = [right_vars.index(v) for v in shared]
        kl, kr = joint_keys([left[:, lcols], right[:, rcols]], radix)
        order = np.argsort(kr, kind="stable")
        skr = kr[order]
        lo = np.searchsorted(skr, kl, side="left")
        hi = np.searchsorted(skr, kl, side="right")
        counts = hi - lo
        total = int(counts.sum())
        li = np.repeat(np.arange(left.shape[0]), counts)
        starts = np.cumsum(counts) - counts
        ri = order[np.repeat(lo, counts) + (np.arange(total) - np.repeat(starts, counts))]
    out = np.empty((li.shape[0], len(out_vars)), dtype=left.dtype)
    out[:, : len(left_vars)] = left[li]
    if extra:
        out[:, len(left_vars):] = right[ri][:, extra]
    return out, out_vars
