"""Kernels of the ground task's compilation and pruning (utamp.search.ground): loops over
every operator that numpy could only write as arrays of operators x effects x
preconditions, or as padded copies of every operator."""

from __future__ import annotations

import numpy as np

from .compiled import njit


@njit(cache=True)
def drop_adds_in_pre(adds, pres):
    """``adds`` (a -1-padded row of add effects per operator) with each add that is also
    one of the operator's ``pres`` (-1-padded) set to -1: it changes nothing."""
    out = adds.copy()
    for o in range(adds.shape[0]):
        for i in range(adds.shape[1]):
            a = adds[o, i]
            if a < 0:
                continue
            for j in range(pres.shape[1]):
                if pres[o, j] == a:
                    out[o, i] = -1
                    break
    return out


@njit(cache=True, inline="always")
def same_row(ptr, idx, a, b):
    """Are CSR rows ``a`` and ``b`` of (``ptr``, ``idx``) the same entries in order?"""
    if ptr[a + 1] - ptr[a] != ptr[b + 1] - ptr[b]:
        return False
    for k in range(ptr[a + 1] - ptr[a]):
        if idx[ptr[a] + k] != idx[ptr[b] + k]:
            return False
    return True


@njit(cache=True, inline="always")
def _mix(h, ptr, idx, o):
    h ^= np.uint64(ptr[o + 1] - ptr[o] + 1)
    h *= np.uint64(0x100000001B3)
    for k in range(ptr[o], ptr[o + 1]):
        h ^= np.uint64(idx[k] + 2)
        h *= np.uint64(0x100000001B3)
    return h


@njit(cache=True)
def first_of_equal_ops(pre_ptr, pre_idx, add_ptr, add_idx, del_ptr, del_idx):
    """The operators (ascending) no earlier operator equals in preconditions, adds and
    deletes (each a sorted CSR row): hashed, sorted by hash stably, and each compared in
    full with the earlier ones of its hash."""
    n = pre_ptr.shape[0] - 1
    h = np.empty(n, dtype=np.uint64)
    for o in range(n):
        x = np.uint64(0xCBF29CE484222325)
        x = _mix(x, pre_ptr, pre_idx, o)
        x = _mix(x, add_ptr, add_idx, o)
        x = _mix(x, del_ptr, del_idx, o)
        h[o] = x ^ (x >> np.uint64(29))
    order = np.argsort(h, kind="mergesort")
    keep = np.ones(n, dtype=np.bool_)
    start = 0
    while start < n:
        end = start + 1
        while end < n and h[order[end]] == h[order[start]]:
            end += 1
        for i in range(start + 1, end):          # equal hashes: against each earlier one
            a = order[i]
            for j in range(start, i):
                b = order[j]
                if keep[b] and same_row(pre_ptr, pre_idx, a, b) and \
                        same_row(add_ptr, add_idx, a, b) and same_row(del_ptr, del_idx, a, b):
                    keep[a] = False
                    break
        start = end
    return np.flatnonzero(keep)


@njit(cache=True)
def select_rows(ptr, idx, rows):
    """The CSR rows ``rows`` (in that order) of (``ptr``, ``idx``): (new ptr, new idx)."""
    nptr = np.zeros(rows.shape[0] + 1, dtype=np.int32)
    for k in range(rows.shape[0]):
        r = rows[k]
        nptr[k + 1] = nptr[k] + ptr[r + 1] - ptr[r]
    nidx = np.empty(nptr[rows.shape[0]], dtype=idx.dtype)
    for k in range(rows.shape[0]):
        r = rows[k]
        base = nptr[k]
        for j in range(ptr[r + 1] - ptr[r]):
            nidx[base + j] = idx[ptr[r] + j]
    return nptr, nidx
