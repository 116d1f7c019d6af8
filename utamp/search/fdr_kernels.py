"""numba kernels of the finite-domain translation: one pass per operator, flat arrays only.

A U-TAMP task has 10^5 ground operators of 20-30 literals each; the translation's per
operator work (conditions, effects, their renaming, the causal graph's arcs) is a handful
of small loops per operator, which numpy could only express through large temporaries.
Effects are rows ``(var, pre, post, cvar, cval)``; prevail conditions ``(var, val)``.
"""

from __future__ import annotations

import numpy as np

from .compiled import njit


@njit(cache=True, inline="always")
def _row_less(rows, a, b):
    for k in range(rows.shape[1]):
        if rows[a, k] != rows[b, k]:
            return rows[a, k] < rows[b, k]
    return False


@njit(cache=True, inline="always")
def _sort_unique(rows, n, order, buf):
    """Sort the first ``n`` rows lexicographically, drop repeats; the new count.

    Insertion sort of row indices (``order``, scratch of at least ``n``), then one copy
    through ``buf`` (scratch rows): rows are short and the first column nearly always
    decides, so moving indices instead of rows is what makes this cheap.
    """
    for i in range(n):
        order[i] = i
    for i in range(1, n):
        x = order[i]
        kx = rows[x, 0]
        j = i
        while j > 0:
            y = order[j - 1]
            ky = rows[y, 0]
            if kx > ky or (kx == ky and not _row_less(rows, x, y)):
                break
            order[j] = y
            j -= 1
        order[j] = x
    m = 0
    w = rows.shape[1]
    for i in range(n):
        r = order[i]
        if m > 0:
            same = True
            for k in range(w):
                if rows[r, k] != buf[m - 1, k]:
                    same = False
                    break
            if same:
                continue
        for k in range(w):
            buf[m, k] = rows[r, k]
        m += 1
    for i in range(m):
        for k in range(w):
            rows[i, k] = buf[i, k]
    return m


@njit(cache=True, inline="always")
def _put(rows, i, var, pre, post, cvar, cval):
    """Effect row ``i`` of ``rows``: (var, pre, post, cvar, cval)."""
    rows[i, 0] = var
    rows[i, 1] = pre
    rows[i, 2] = post
    rows[i, 3] = cvar
    rows[i, 4] = cval


@njit(cache=True)
def translate_rows(P, NEG, A, D, var_of, val_of, rng, f2m_ptr, f2m, n_mutex):
    """Per ground action: status (0 an operator, 1 dropped: violates a mutex group or has
    no effect, 2 must be multiplied out), its effects and its prevail conditions."""
    n = P.shape[0]
    nv = rng.shape[0]
    we = A.shape[1] + D.shape[1]
    wc = P.shape[1] + NEG.shape[1]
    status = np.zeros(n, np.int64)
    e_cnt = np.zeros(n, np.int64)
    p_cnt = np.zeros(n, np.int64)
    effs = np.empty((n, max(we, 1), 5), np.int32)
    prvs = np.empty((n, max(wc, 1), 2), np.int32)
    mstamp = np.full(max(n_mutex, 1), -1, np.int64)
    mfact = np.full(max(n_mutex, 1), -1, np.int64)
    cstamp = np.full(nv, -1, np.int64)
    cval = np.zeros(nv, np.int64)
    astamp = np.full(nv, -1, np.int64)
    estamp = np.full(nv, -1, np.int64)
    cvars = np.empty(max(wc, 1), np.int64)
    order = np.empty(max(we, wc, 1), np.int64)
    ebuf = np.empty((max(we, 1), 5), np.int32)
    pbuf = np.empty((max(wc, 1), 2), np.int32)
    for r in range(n):
        bad = False
        nc = 0
        for j in range(P.shape[1]):
            f = P[r, j]
            if f < 0:
                continue
            for k in range(f2m_ptr[f], f2m_ptr[f + 1]):
                m = f2m[k]
                if mstamp[m] == r and mfact[m] != f:
                    bad = True
                mstamp[m] = r
                mfact[m] = f
            v = var_of[f]
            if cstamp[v] != r:
                cstamp[v] = r
                cval[v] = val_of[f]
                cvars[nc] = v
                nc += 1
        if not bad:
            for j in range(NEG.shape[1]):
                f = NEG[r, j]
                if f < 0:
                    continue
                for i in range(P.shape[1]):
                    if P[r, i] == f:
                        bad = True
        if bad:
            status[r] = 1
            continue
        multi = False
        for j in range(NEG.shape[1]):
            f = NEG[r, j]
            if f < 0:
                continue
            v = var_of[f]
            if cstamp[v] == r:
                continue  # already constrained to another value
            if rng[v] == 2:
                cstamp[v] = r
                cval[v] = 1 - val_of[f]
                cvars[nc] = v
                nc += 1
            else:
                multi = True
        if multi:
            status[r] = 2
            continue
        ne = 0
        for j in range(A.shape[1]):
            f = A[r, j]
            if f < 0:
                continue
            v = var_of[f]
            astamp[v] = r
            pre = cval[v] if cstamp[v] == r else -1
            if pre != val_of[f]:
                _put(effs[r], ne, v, pre, val_of[f], -1, -1)
                ne += 1
        for j in range(D.shape[1]):
            f = D[r, j]
            if f < 0:
                continue
            v = var_of[f]
            if astamp[v] == r:
                continue  # an add on the variable overrides the delete
            d = val_of[f]
            none = rng[v] - 1
            if cstamp[v] == r:
                if cval[v] == d:
                    _put(effs[r], ne, v, d, none, -1, -1)
                    ne += 1
            elif rng[v] == 2:
                _put(effs[r], ne, v, -1, none, -1, -1)
                ne += 1
            else:  # "if v = d then v := none of those"
                _put(effs[r], ne, v, -1, none, v, d)
                ne += 1
        if ne == 0:
            status[r] = 1
            continue
        ne = _sort_unique(effs[r], ne, order, ebuf)
        e_cnt[r] = ne
        for i in range(ne):
            estamp[effs[r, i, 0]] = r
        npv = 0
        for i in range(nc):
            v = cvars[i]
            if estamp[v] != r:
                prvs[r, npv, 0] = v
                prvs[r, npv, 1] = cval[v]
                npv += 1
        p_cnt[r] = _sort_unique(prvs[r], npv, order, pbuf)
    return status, e_cnt, effs, p_cnt, prvs


@njit(cache=True)
def dtg_reachable(eff, eff_pre, init, offs):
    """Values reachable in each variable's domain transition graph, as a flat bool array:
    repeat over the arcs (pre -> post; pre -1: from any value) until nothing changes."""
    reach = np.zeros(offs[-1], np.bool_)
    for v in range(init.shape[0]):
        reach[offs[v] + init[v]] = True
    changed = True
    while changed:
        changed = False
        for i in range(eff.shape[0]):
            v = eff[i, 0]
            to = offs[v] + eff[i, 2]
            if reach[to]:
                continue
            p = eff_pre[i]
            if p < 0 or reach[offs[v] + p]:
                reach[to] = True
                changed = True
    return reach


@njit(cache=True, inline="always")
def _used(rows, n):
    """The first ``n`` rows: a view where little is left unused (a copy of 10^6 effect rows
    costs more than the slack), a copy where more than a tenth would be."""
    if 10 * n < 9 * rows.shape[0]:
        return rows[:n].copy()
    return rows[:n]


@njit(cache=True)
def rename_ops(prv_ptr, prv, eff_ptr, eff, offs, flat, new_var):
    """Operators after simplification: ``flat`` maps each (var, val) to its new value
    (-1 never true, -2 always true: its variable is gone). Returns (keep, prv_ptr, prv,
    eff_ptr, eff) of the operators kept, effects and prevail conditions sorted; an
    operator's rows are written in place of its old ones, never more of them."""
    n = prv_ptr.shape[0] - 1
    nv = new_var.shape[0]
    we = 1
    wc = 1
    for o in range(n):
        we = max(we, eff_ptr[o + 1] - eff_ptr[o])
        wc = max(wc, prv_ptr[o + 1] - prv_ptr[o] + eff_ptr[o + 1] - eff_ptr[o])
    keep = np.zeros(n, np.bool_)
    out_e = np.empty((max(eff.shape[0], 1), 5), np.int64)
    out_p = np.empty((max(prv.shape[0] + eff.shape[0], 1), 2), np.int64)
    eptr = np.zeros(n + 1, np.int32)
    pptr = np.zeros(n + 1, np.int32)
    cstamp = np.full(nv, -1, np.int64)
    cval = np.zeros(nv, np.int64)
    estamp = np.full(nv, -1, np.int64)
    cvars = np.empty(wc, np.int64)
    order = np.empty(max(we, wc), np.int64)
    ebuf = np.empty((we, 5), np.int64)
    pbuf = np.empty((wc, 2), np.int64)
    a = 0  # effect rows written
    b = 0  # prevail rows written
    k = 0  # operators kept
    for o in range(n):
        bad = False
        nc = 0
        for i in range(prv_ptr[o], prv_ptr[o + 1]):
            v = prv[i, 0]
            if cstamp[v] != o:
                cstamp[v] = o
                cval[v] = prv[i, 1]
                cvars[nc] = v
                nc += 1
        for i in range(eff_ptr[o], eff_ptr[o + 1]):
            v = eff[i, 0]
            if eff[i, 1] >= 0 and cstamp[v] != o:
                cstamp[v] = o
                cval[v] = eff[i, 1]
                cvars[nc] = v
                nc += 1
        for j in range(nc):
            v = cvars[j]
            if flat[offs[v] + cval[v]] == -1:
                bad = True
        if bad:
            continue
        ne = 0
        for i in range(eff_ptr[o], eff_ptr[o + 1]):
            v = eff[i, 0]
            post = flat[offs[v] + eff[i, 2]]
            if post == -2:
                continue
            pre = -1 if eff[i, 1] < 0 else flat[offs[v] + eff[i, 1]]
            if pre == post:
                continue
            cv, cx = -1, -1
            if eff[i, 3] >= 0:
                c = eff[i, 3]
                if cstamp[c] == o and cval[c] != eff[i, 4]:
                    continue  # contradicts the operator's own conditions
                x = flat[offs[c] + eff[i, 4]]
                if x == -1:
                    continue
                if x >= 0:
                    cv, cx = new_var[c], x
            _put(out_e, a + ne, new_var[v], pre, post, cv, cx)
            ne += 1
        if ne == 0:
            continue
        ne = _sort_unique(out_e[a:a + ne], ne, order, ebuf)
        for i in range(a, a + ne):
            estamp[out_e[i, 0]] = o
        a += ne
        npv = 0
        for j in range(nc):
            v = cvars[j]
            x = flat[offs[v] + cval[v]]
            if x >= 0 and estamp[new_var[v]] != o:
                out_p[b + npv, 0] = new_var[v]
                out_p[b + npv, 1] = x
                npv += 1
        b += _sort_unique(out_p[b:b + npv], npv, order, pbuf)
        keep[o] = True
        k += 1
        eptr[k] = a
        pptr[k] = b
    return keep, pptr[:k + 1], _used(out_p, b), eptr[:k + 1], _used(out_e, a)


@njit(cache=True)
def causal_weights(prv_ptr, prv, eff_ptr, eff, n_vars):
    """Dense weights of the causal graph: one per operator, effect and source (prevail
    variables and preconditioned effect variables, with repeats; plus the effect's own
    condition variable), source != target."""
    w = np.zeros((n_vars, n_vars), np.int64)
    for o in range(prv_ptr.shape[0] - 1):
        for i in range(eff_ptr[o], eff_ptr[o + 1]):
            t = eff[i, 0]
            for k in range(prv_ptr[o], prv_ptr[o + 1]):
                s = prv[k, 0]
                if s != t:
                    w[s, t] += 1
            for k in range(eff_ptr[o], eff_ptr[o + 1]):
                if eff[k, 1] >= 0:
                    s = eff[k, 0]
                    if s != t:
                        w[s, t] += 1
            c = eff[i, 3]
            if c >= 0 and c != t:
                w[c, t] += 1
    return w


@njit(cache=True)
def gather_rows(ptr, vals, rows, counts):
    """CSR rows ``rows`` of (ptr, vals) in that order, each cut to its first ``counts[i]``
    entries (``counts`` < 0: whole rows); ``vals`` is 2D. Padded kernel outputs use
    ``ptr[r] = r * width``."""
    m = rows.shape[0]
    nptr = np.zeros(m + 1, np.int32)
    for i in range(m):
        c = counts[i] if counts[i] >= 0 else ptr[rows[i] + 1] - ptr[rows[i]]
        nptr[i + 1] = nptr[i] + c
    out = np.empty((nptr[m], vals.shape[1]), np.int64)
    for i in range(m):
        s = ptr[rows[i]]
        for k in range(nptr[i + 1] - nptr[i]):
            for j in range(vals.shape[1]):
                out[nptr[i] + k, j] = vals[s + k, j]
    return nptr, out


@njit(cache=True)
def reorder_ops(prv_ptr, prv, eff_ptr, eff, new):
    """Variables renumbered by ``new`` (-1: dropped): effects and prevail conditions on
    dropped variables go, effect conditions on them too; order within an operator kept.
    Returns (keep, prv_ptr, prv, eff_ptr, eff) of the operators left with an effect."""
    n = prv_ptr.shape[0] - 1
    keep = np.zeros(n, np.bool_)
    ep = np.zeros(n + 1, np.int64)
    pp = np.zeros(n + 1, np.int64)
    ne = np.empty((eff.shape[0], 5), np.int64)
    npv = np.empty((prv.shape[0], 2), np.int64)
    a = 0
    b = 0
    k = 0
    for o in range(n):
        a0 = a
        for i in range(eff_ptr[o], eff_ptr[o + 1]):
            v = new[eff[i, 0]]
            if v < 0:
                continue
            ne[a, 0] = v
            ne[a, 1] = eff[i, 1]
            ne[a, 2] = eff[i, 2]
            c = eff[i, 3]
            if c >= 0 and new[c] >= 0:
                ne[a, 3] = new[c]
                ne[a, 4] = eff[i, 4]
            else:
                ne[a, 3] = -1
                ne[a, 4] = -1
            a += 1
        if a == a0:
            continue
        for i in range(prv_ptr[o], prv_ptr[o + 1]):
            v = new[prv[i, 0]]
            if v >= 0:
                npv[b, 0] = v
                npv[b, 1] = prv[i, 1]
                b += 1
        keep[o] = True
        k += 1
        ep[k] = a
        pp[k] = b
    return keep, pp[:k + 1], _used(npv, b), ep[:k + 1], _used(ne, a)


@njit(cache=True)
def strips_arrays(prv_ptr, prv, eff_ptr, eff, offset):
    """The search's CSR arrays of a finite-domain task (no conditional effects): each
    value a fact; preconditions = prevail + effect preconditions (sorted); adds = the new
    values in effect order; deletes = the precondition value, or every other value of the
    variable, never an added fact (sorted)."""
    n = prv_ptr.shape[0] - 1
    cap_pre = prv.shape[0] + eff.shape[0]
    cap_del = 0
    for i in range(eff.shape[0]):
        v = eff[i, 0]
        cap_del += 1 if eff[i, 1] >= 0 else offset[v + 1] - offset[v] - 1
    pre_ptr = np.zeros(n + 1, np.int32)
    add_ptr = np.zeros(n + 1, np.int32)
    del_ptr = np.zeros(n + 1, np.int32)
    pre = np.empty(cap_pre, np.int32)
    add = np.empty(eff.shape[0], np.int32)
    dele = np.empty(cap_del, np.int32)
    a = 0
    p = 0
    d = 0
    for o in range(n):
        p0 = p
        for i in range(prv_ptr[o], prv_ptr[o + 1]):
            pre[p] = offset[prv[i, 0]] + prv[i, 1]
            p += 1
        for i in range(eff_ptr[o], eff_ptr[o + 1]):
            if eff[i, 1] >= 0:
                pre[p] = offset[eff[i, 0]] + eff[i, 1]
                p += 1
        p = p0 + _sort_unique_1d(pre[p0:p], p - p0)
        pre_ptr[o + 1] = p
        a0 = a
        for i in range(eff_ptr[o], eff_ptr[o + 1]):
            add[a] = offset[eff[i, 0]] + eff[i, 2]
            a += 1
        add_ptr[o + 1] = a
        d0 = d
        for i in range(eff_ptr[o], eff_ptr[o + 1]):
            v = eff[i, 0]
            if eff[i, 1] >= 0:
                cands_lo = offset[v] + eff[i, 1]
                cands_hi = cands_lo + 1
            else:
                cands_lo = offset[v]
                cands_hi = offset[v + 1]
            for f in range(cands_lo, cands_hi):
                if eff[i, 1] < 0 and f == offset[v] + eff[i, 2]:
                    continue
                added = False
                for j in range(a0, a):
                    if add[j] == f:
                        added = True
                        break
                if not added:
                    dele[d] = f
                    d += 1
        d = d0 + _sort_unique_1d(dele[d0:d], d - d0)
        del_ptr[o + 1] = d
    return pre_ptr, pre[:p].copy(), add_ptr, add, del_ptr, dele[:d].copy()


@njit(cache=True, inline="always")
def _sort_unique_1d(x, n):
    """Sort ``x[:n]`` in place, drop repeats; the new count. A few entries (the usual
    case) are insertion-sorted, which allocates nothing; long rows go to ``np.sort``."""
    if n > 32:
        x[:n] = np.sort(x[:n])
    for i in range(1, n):
        v = x[i]
        j = i
        while j > 0 and x[j - 1] > v:
            x[j] = x[j - 1]
            j -= 1
        x[j] = v
    m = 0
    for i in range(n):
        if m == 0 or x[i] != x[m - 1]:
            x[m] = x[i]
            m += 1
    return m


@njit(cache=True)
def variable_order(w, is_goal):
    """Fast Downward's variable order on the dense causal-graph weights ``w``: strongly
    connected components (Tarjan, successors ascending) in topological order; inside a
    component, repeatedly the variable of least incoming weight from unplaced component
    members (arcs into goal variables weigh 100000 more, a second arc), ties to the one
    that reached that weight first (the input order at the start); then only variables
    the goal depends on. Returns the order."""
    n = w.shape[0]
    # --- Tarjan, iterative
    index = np.full(n, -1, np.int64)
    low = np.zeros(n, np.int64)
    onstack = np.zeros(n, np.bool_)
    stack = np.empty(n, np.int64)
    sp = 0
    work_v = np.empty(n, np.int64)
    work_i = np.empty(n, np.int64)
    comp_of = np.full(n, -1, np.int64)
    comps = np.empty(n, np.int64)       # members, component after component
    comp_start = np.zeros(n + 1, np.int64)
    ncomp = 0
    filled = 0
    counter = 0
    for root in range(n):
        if index[root] >= 0:
            continue
        wp = 0
        work_v[0] = root
        work_i[0] = 0
        counter += 1
        index[root] = counter
        low[root] = counter
        stack[sp] = root
        sp += 1
        onstack[root] = True
        wp = 1
        while wp > 0:
            v = work_v[wp - 1]
            i = work_i[wp - 1]
            while i < n and w[v, i] == 0:
                i += 1
            if i < n:
                work_i[wp - 1] = i + 1
                if index[i] < 0:
                    counter += 1
                    index[i] = counter
                    low[i] = counter
                    stack[sp] = i
                    sp += 1
                    onstack[i] = True
                    work_v[wp] = i
                    work_i[wp] = 0
                    wp += 1
                elif onstack[i]:
                    low[v] = min(low[v], index[i])
                continue
            wp -= 1
            if wp > 0:
                u = work_v[wp - 1]
                low[u] = min(low[u], low[v])
            if low[v] == index[v]:
                k = sp - 1
                while stack[k] != v:
                    k -= 1
                for j in range(k, sp):
                    x = stack[j]
                    onstack[x] = False
                    comp_of[x] = ncomp
                    comps[filled] = x
                    filled += 1
                sp = k
                ncomp += 1
                comp_start[ncomp] = filled
    # components were found sinks first: walk them backwards
    order = np.empty(n, np.int64)
    no = 0
    weight = np.zeros(n, np.int64)
    stamp = np.zeros(n, np.int64)
    done = np.zeros(n, np.bool_)
    for c in range(ncomp - 1, -1, -1):
        a, b = comp_start[c], comp_start[c + 1]
        if b - a == 1:
            order[no] = comps[a]
            no += 1
            continue
        for j in range(a, b):
            v = comps[j]
            for u in range(a, b):
                s = comps[u]
                if w[s, v] > 0:
                    weight[v] += w[s, v] + (100000 + w[s, v] if is_goal[v] else 0)
            stamp[v] = j - a
        clock = b - a
        for _ in range(b - a):
            best = -1
            for j in range(a, b):
                v = comps[j]
                if done[v]:
                    continue
                if best < 0 or weight[v] < weight[best] or (
                        weight[v] == weight[best] and stamp[v] < stamp[best]):
                    best = v
            done[best] = True
            order[no] = best
            no += 1
            for t in range(n):
                if w[best, t] == 0 or comp_of[t] != c or done[t]:
                    continue
                reps = 2 if is_goal[t] else 1
                for r in range(reps):
                    d = (100000 + w[best, t]) % 100000 if (is_goal[t] and r == 0) \
                        else w[best, t] % 100000
                    if d == 0:
                        continue
                    weight[t] -= d
                    stamp[t] = clock
                    clock += 1
    # only what the goal depends on
    need = np.zeros(n, np.bool_)
    queue = np.empty(n, np.int64)
    qn = 0
    for v in range(n):
        if is_goal[v]:
            need[v] = True
            queue[qn] = v
            qn += 1
    qi = 0
    while qi < qn:
        v = queue[qi]
        qi += 1
        for s in range(n):
            if w[s, v] > 0 and s != v and not need[s]:
                need[s] = True
                queue[qn] = s
                qn += 1
    out = np.empty(n, np.int64)
    m = 0
    for k in range(no):
        if need[order[k]]:
            out[m] = order[k]
            m += 1
    return out[:m].copy()
