"""Forward and inverse kinematics of a serial chain (utamp.arm.chain) in numba.

Inverse kinematics is damped least squares on the geometric Jacobian, inside the joint
limits: a joint at a limit that the step would push further is held there and the step
solved again without it. Along a trajectory every sample starts from the previous
sample's answer, so the arm moves continuously and a sample costs a few iterations; a
pybullet call per iteration cost 3.4 ms a sample, against microseconds here.

All functions take the chain's arrays (origins, axes, tip, lower, upper) and work in the
arm base's frame. Everything here is allocation-light and per-state Python-free.
"""

from __future__ import annotations

import numpy as np

from ..search.compiled import njit  # the ahead-of-time build, or numba's JIT

DAMPING = 1e-6          # lambda^2 of the damped least squares
MAX_STEP = 0.3          # radians: the largest joint step of one iteration (2-norm)
ROT_SCALE = 0.1         # metres per radian when position and rotation errors are summed


@njit(cache=True, inline="always")
def _mul(A, B, out):
    """out = A @ B for rigid 4x4 transforms (the last row is 0 0 0 1), no allocation."""
    for r in range(3):
        a0, a1, a2 = A[r, 0], A[r, 1], A[r, 2]
        for c in range(4):
            out[r, c] = a0 * B[0, c] + a1 * B[1, c] + a2 * B[2, c]
        out[r, 3] += A[r, 3]
    out[3, 0], out[3, 1], out[3, 2], out[3, 3] = 0.0, 0.0, 0.0, 1.0


@njit(cache=True)
def _fk(origins, axes, tip, q, frames, A, out):
    """The tool's transform at ``q`` into ``out``; ``frames[i]`` gets joint i's frame
    (after its rotation), all in the base frame. ``A``: a 4x4 scratch. Rigid transforms
    multiplied by hand (their last row is 0 0 0 1), no allocation: the IK's inner loop."""
    n = q.shape[0]
    for i in range(n):
        G, F = origins[i], frames[i]
        if i == 0:
            A[:3, :] = G[:3, :]
        else:
            _mul(frames[i - 1], G, A)
        # F = A @ (the rotation by q[i] about axes[i])
        x, y, z = axes[i, 0], axes[i, 1], axes[i, 2]
        cq, sq = np.cos(q[i]), np.sin(q[i])
        t = 1.0 - cq
        m00, m01, m02 = t * x * x + cq, t * x * y - sq * z, t * x * z + sq * y
        m10, m11, m12 = t * x * y + sq * z, t * y * y + cq, t * y * z - sq * x
        m20, m21, m22 = t * x * z - sq * y, t * y * z + sq * x, t * z * z + cq
        for r in range(3):
            a0, a1, a2 = A[r, 0], A[r, 1], A[r, 2]
            F[r, 0] = a0 * m00 + a1 * m10 + a2 * m20
            F[r, 1] = a0 * m01 + a1 * m11 + a2 * m21
            F[r, 2] = a0 * m02 + a1 * m12 + a2 * m22
            F[r, 3] = A[r, 3]
        F[3, 0], F[3, 1], F[3, 2], F[3, 3] = 0.0, 0.0, 0.0, 1.0
    _mul(frames[n - 1], tip, out)


@njit(cache=True)
def forward(origins, axes, tip, q, frames):
    """The tool's transform at ``q``; ``frames[i]`` gets joint i's frame (after its
    rotation), all in the base frame."""
    out = np.empty((4, 4))
    _fk(origins, axes, tip, q, frames, np.empty((4, 4)), out)
    return out


@njit(cache=True)
def _error(goal, T, e):
    """``e``: the position error, then the rotation vector (axis times angle, stable near
    0 and pi) of goal's rotation times T's transposed; returns their sum, the rotation
    weighted by ROT_SCALE. Scalars only."""
    e[0] = goal[0, 3] - T[0, 3]
    e[1] = goal[1, 3] - T[1, 3]
    e[2] = goal[2, 3] - T[2, 3]
    g = goal
    r00 = g[0, 0] * T[0, 0] + g[0, 1] * T[0, 1] + g[0, 2] * T[0, 2]
    r01 = g[0, 0] * T[1, 0] + g[0, 1] * T[1, 1] + g[0, 2] * T[1, 2]
    r02 = g[0, 0] * T[2, 0] + g[0, 1] * T[2, 1] + g[0, 2] * T[2, 2]
    r10 = g[1, 0] * T[0, 0] + g[1, 1] * T[0, 1] + g[1, 2] * T[0, 2]
    r11 = g[1, 0] * T[1, 0] + g[1, 1] * T[1, 1] + g[1, 2] * T[1, 2]
    r12 = g[1, 0] * T[2, 0] + g[1, 1] * T[2, 1] + g[1, 2] * T[2, 2]
    r20 = g[2, 0] * T[0, 0] + g[2, 1] * T[0, 1] + g[2, 2] * T[0, 2]
    r21 = g[2, 0] * T[1, 0] + g[2, 1] * T[1, 1] + g[2, 2] * T[1, 2]
    r22 = g[2, 0] * T[2, 0] + g[2, 1] * T[2, 1] + g[2, 2] * T[2, 2]
    c = min(1.0, max(-1.0, (r00 + r11 + r22 - 1.0) / 2.0))
    angle = np.arccos(c)
    w0, w1, w2 = r21 - r12, r02 - r20, r10 - r01
    if angle < 1e-7:
        e[3], e[4], e[5] = w0 / 2.0, w1 / 2.0, w2 / 2.0
    elif angle < np.pi - 1e-4:
        f = angle / (2.0 * np.sin(angle))
        e[3], e[4], e[5] = w0 * f, w1 * f, w2 * f
    else:
        # near pi: the axis from the diagonal of (R + I) / 2, its sign from the skew part
        if r00 >= r11 and r00 >= r22:
            a0 = np.sqrt(max(0.0, (r00 + 1.0) / 2.0))
            a1, a2 = (r01 + r10) / (4.0 * a0), (r02 + r20) / (4.0 * a0)
        elif r11 >= r22:
            a1 = np.sqrt(max(0.0, (r11 + 1.0) / 2.0))
            a0, a2 = (r10 + r01) / (4.0 * a1), (r12 + r21) / (4.0 * a1)
        else:
            a2 = np.sqrt(max(0.0, (r22 + 1.0) / 2.0))
            a0, a1 = (r20 + r02) / (4.0 * a2), (r21 + r12) / (4.0 * a2)
        norm = np.sqrt(a0 * a0 + a1 * a1 + a2 * a2)
        a0, a1, a2 = a0 / norm, a1 / norm, a2 / norm
        if a0 * w0 + a1 * w1 + a2 * w2 < 0.0:
            a0, a1, a2 = -a0, -a1, -a2
        e[3], e[4], e[5] = a0 * angle, a1 * angle, a2 * angle
    return np.sqrt(e[0] ** 2 + e[1] ** 2 + e[2] ** 2) + ROT_SCALE * np.sqrt(
        e[3] ** 2 + e[4] ** 2 + e[5] ** 2)


@njit(cache=True, inline="always")
def _jacobian(axes, frames, p, J):
    """The geometric Jacobian at the tool point ``p``, into ``J`` (scalars only)."""
    for i in range(frames.shape[0]):
        F, u = frames[i], axes[i]
        a0 = F[0, 0] * u[0] + F[0, 1] * u[1] + F[0, 2] * u[2]
        a1 = F[1, 0] * u[0] + F[1, 1] * u[1] + F[1, 2] * u[2]
        a2 = F[2, 0] * u[0] + F[2, 1] * u[1] + F[2, 2] * u[2]
        d0, d1, d2 = p[0] - F[0, 3], p[1] - F[1, 3], p[2] - F[2, 3]
        J[0, i] = a1 * d2 - a2 * d1
        J[1, i] = a2 * d0 - a0 * d2
        J[2, i] = a0 * d1 - a1 * d0
        J[3, i], J[4, i], J[5, i] = a0, a1, a2


@njit(cache=True, inline="always")
def _damped_step(J, e, A, y, dq):
    """dq = J^T (J J^T + DAMPING I)^-1 e: the 6x6 system is symmetric positive definite,
    so a Cholesky factorisation in place of a general solver (no LAPACK call, no
    allocation: the IK's inner loop)."""
    n = J.shape[1]
    for r in range(6):
        for c in range(r + 1):
            acc = 0.0
            for k in range(n):
                acc += J[r, k] * J[c, k]
            A[r, c] = acc
        A[r, r] += DAMPING
    for c in range(6):                      # A = L L^T, L in the lower triangle
        acc = A[c, c]
        for k in range(c):
            acc -= A[c, k] * A[c, k]
        d = np.sqrt(acc)
        A[c, c] = d
        for r in range(c + 1, 6):
            acc = A[r, c]
            for k in range(c):
                acc -= A[r, k] * A[c, k]
            A[r, c] = acc / d
    for r in range(6):                      # L z = e
        acc = e[r]
        for k in range(r):
            acc -= A[r, k] * y[k]
        y[r] = acc / A[r, r]
    for r in range(5, -1, -1):              # L^T y = z
        acc = y[r]
        for k in range(r + 1, 6):
            acc -= A[k, r] * y[k]
        y[r] = acc / A[r, r]
    for k in range(n):
        acc = 0.0
        for r in range(6):
            acc += J[r, k] * y[r]
        dq[k] = acc


@njit(cache=True)
def solve(origins, axes, tip, lower, upper, goal, q0, iterations, tol):
    """Damped least squares from ``q0`` towards the tool pose ``goal`` (4x4): the
    configuration (within the limits), its position error (m) and angle error (rad)."""
    return _solve(origins, axes, tip, lower, upper, goal, q0, iterations, tol, 0)


@njit(cache=True, inline="always")
def _solve(origins, axes, tip, lower, upper, goal, q0, iterations, tol, stall):
    """:func:`solve`, given up when ``stall`` > 0 and the error has not fallen by a tenth
    over the last ``stall`` iterations (a start that creeps along a limit or towards a
    pose out of reach: the pass's restarts, not a trajectory). Its arrays are made once
    a start: the iterations allocate nothing."""
    n = q0.shape[0]
    q = np.minimum(np.maximum(q0.copy(), lower), upper)
    q2 = np.empty(n)
    frames = np.empty((n, 4, 4))
    frames2 = np.empty((n, 4, 4))
    T = np.empty((4, 4))
    T2 = np.empty((4, 4))
    S = np.empty((4, 4))
    e = np.empty(6)
    e2 = np.empty(6)
    J = np.empty((6, n))
    A = np.empty((6, 6))
    y = np.empty(6)
    dq = np.empty(n)
    _fk(origins, axes, tip, q, frames, S, T)
    err = _error(goal, T, e)
    mark = err
    for it in range(iterations):
        if np.sqrt(e[0] ** 2 + e[1] ** 2 + e[2] ** 2) < tol and \
                np.sqrt(e[3] ** 2 + e[4] ** 2 + e[5] ** 2) < tol:
            break
        if stall > 0 and it > 0 and it % stall == 0:
            if err > 0.9 * mark:
                break
            mark = err
        _jacobian(axes, frames, T[:3, 3], J)
        for _pass in range(3):        # hold joints the step pushes past a limit
            _damped_step(J, e, A, y, dq)
            again = False
            for i in range(n):
                if (q[i] <= lower[i] and dq[i] < 0.0) or (q[i] >= upper[i] and dq[i] > 0.0):
                    if J[0, i] != 0.0 or J[3, i] != 0.0 or J[4, i] != 0.0 or J[5, i] != 0.0:
                        for r in range(6):
                            J[r, i] = 0.0
                        again = True
            if not again:
                break
        norm = 0.0
        for i in range(n):
            norm += dq[i] * dq[i]
        norm = np.sqrt(norm)
        if norm > MAX_STEP:
            for i in range(n):
                dq[i] *= MAX_STEP / norm
        accepted = False
        for _half in range(5):
            for i in range(n):
                q2[i] = min(max(q[i] + dq[i], lower[i]), upper[i])
            _fk(origins, axes, tip, q2, frames2, S, T2)
            err2 = _error(goal, T2, e2)
            if err2 < err:            # the trial's arrays become the kept ones
                q, q2 = q2, q
                T, T2 = T2, T
                frames, frames2 = frames2, frames
                e, e2 = e2, e
                err = err2
                accepted = True
                break
            for i in range(n):
                dq[i] *= 0.5
        if not accepted:
            break
    pe = np.sqrt(e[0] ** 2 + e[1] ** 2 + e[2] ** 2)
    ae = np.sqrt(e[3] ** 2 + e[4] ** 2 + e[5] ** 2)
    return q, pe, ae


@njit(cache=True)
def solve_seeds(origins, axes, tip, lower, upper, goal, seeds, iterations, tol, ptol, atol):
    """:func:`solve` from each row of ``seeds`` in turn, until one reaches the goal within
    ``ptol`` and ``atol``: that answer, or the one that came closest."""
    best_q = seeds[0].copy()
    best_p, best_a = np.inf, np.inf
    for s in range(seeds.shape[0]):
        q, pe, ae = solve(origins, axes, tip, lower, upper, goal, seeds[s], iterations, tol)
        if pe + ROT_SCALE * ae < best_p + ROT_SCALE * best_a:
            best_q, best_p, best_a = q, pe, ae
        if pe <= ptol and ae <= atol:
            break
    return best_q, best_p, best_a


@njit(cache=True)
def solve_batch(origins, axes, tip, lower, upper, goals, seed_of, flip, need, hints, rest,
                restarts, iterations, tol, ptol, atol, stall, mirror_restarts):
    """:func:`solve_seeds` for every goal of ``goals`` (M, 4, 4) in turn, each seeded by
    the answers of earlier goals: the columns of ``seed_of[i]`` name them (-1: none), each
    tried when it reached its own goal, with its last joint turned half round where
    ``flip[i]`` says so (the same hand pose turned about the tool axis: a mirrored grasp);
    then ``hints[i]`` (a row of NaN: none), ``rest``, and the ``restarts``. Goal ``i`` is
    skipped (``done[i]`` false) when goal ``need[i]`` (>= 0) was not reached. Returns the
    configurations, position and angle errors, and which goals were solved. ``stall``:
    as in :func:`_solve` (0: never given up early). A goal whose mirror (a ``flip`` seed)
    was asked and not reached gets only ``mirror_restarts`` of the restarts: the two
    differ by half a turn of the last joint, so a configuration reaching one reaches the
    other unless that joint is within half a turn of both its limits; the unreached
    poses were four fifths of the pass's iterations, each running every restart."""
    M, n, K = goals.shape[0], rest.shape[0], seed_of.shape[1]
    Q = np.empty((M, n))
    pe = np.full(M, np.inf)
    ae = np.full(M, np.inf)
    done = np.zeros(M, np.bool_)
    ok = np.zeros(M, np.bool_)
    seed = np.empty(n)
    last = n - 1
    for i in range(M):
        if need[i] >= 0 and not ok[need[i]]:
            continue
        done[i] = True
        best = np.inf
        R = restarts.shape[0]
        for c in range(K):
            j = seed_of[i, c]
            if j >= 0 and flip[i, c] and done[j] and not ok[j]:
                R = min(R, mirror_restarts)
        for s in range(K + 2 + R):
            if s < K:
                j = seed_of[i, s]
                if j < 0 or not ok[j]:
                    continue
                seed[:] = Q[j]
                if flip[i, s]:
                    v = seed[last] + np.pi
                    if v > upper[last]:
                        v -= 2.0 * np.pi
                    seed[last] = v
            elif s == K:
                if np.isnan(hints[i, 0]):
                    continue
                seed[:] = hints[i]
            elif s == K + 1:
                seed[:] = rest
            else:
                seed[:] = restarts[s - K - 2]
            q, p, a = _solve(origins, axes, tip, lower, upper, goals[i], seed, iterations,
                             tol, stall)
            if p + ROT_SCALE * a < best:
                best = p + ROT_SCALE * a
                Q[i], pe[i], ae[i] = q, p, a
            if p <= ptol and a <= atol:
                ok[i] = True
                break
    return Q, pe, ae, done


@njit(cache=True)
def track(origins, axes, tip, lower, upper, goals, q0, iterations, tol, stride, ptol, atol):
    """Inverse kinematics along ``goals`` from ``q0``, continuously: solved at every
    ``stride``-th goal (and the last) from the previous solution, the goals between given
    the configurations in between (linear in joint space), each then checked by forward
    kinematics and solved again from there where it misses by more than ``ptol`` or
    ``atol``. Returns the configurations and every goal's position and angle errors."""
    K, n = goals.shape[0], q0.shape[0]
    Q = np.empty((K, n))
    pe = np.empty(K)
    ae = np.empty(K)
    frames = np.empty((n, 4, 4))
    e = np.empty(6)
    q = q0.copy()
    last = -1
    k = min(stride - 1, K - 1)
    while last < K - 1:
        q, pe[k], ae[k] = solve(origins, axes, tip, lower, upper, goals[k], q, iterations,
                                tol)
        Q[k] = q
        start = Q[last] if last >= 0 else q0
        for j in range(last + 1, k):
            f = (j - last) / (k - last)
            Q[j] = start + f * (q - start)
            T = forward(origins, axes, tip, Q[j], frames)
            _error(goals[j], T, e)
            pe[j] = np.sqrt(e[0] ** 2 + e[1] ** 2 + e[2] ** 2)
            ae[j] = np.sqrt(e[3] ** 2 + e[4] ** 2 + e[5] ** 2)
            if pe[j] > ptol or ae[j] > atol:
                Q[j], pe[j], ae[j] = solve(origins, axes, tip, lower, upper, goals[j],
                                           Q[j], iterations, tol)
        last = k
        k = min(k + stride, K - 1)
    return Q, pe, ae


@njit(cache=True)
def tool_poses(origins, axes, tip, Q):
    """Forward kinematics of every row of ``Q``: the tool transforms (K, 4, 4)."""
    K, n = Q.shape
    out = np.empty((K, 4, 4))
    frames = np.empty((n, 4, 4))
    for k in range(K):
        out[k] = forward(origins, axes, tip, Q[k], frames)
    return out


@njit(cache=True)
def link_sweeps(origins, axes, tip, Q, radii):
    """For each row of ``Q`` after the first, how far any point of the arm moved since the
    row before, at most: each link is rigid, so none of its points moves more than its
    frame's origin did plus the angle it turned times ``radii[i]`` (the farthest point of
    link i, and of everything fixed to it, from that origin)."""
    K, n = Q.shape
    out = np.zeros(K)
    fa = np.empty((n, 4, 4))
    fb = np.empty((n, 4, 4))
    if K == 0:
        return out
    forward(origins, axes, tip, Q[0], fa)
    for k in range(1, K):
        forward(origins, axes, tip, Q[k], fb)
        worst = 0.0
        for i in range(n):
            d = fb[i, :3, 3] - fa[i, :3, 3]
            tr = 0.0                     # trace of Rb Ra^T, the cosine of the turn
            for r in range(3):
                for col in range(3):
                    tr += fb[i, r, col] * fa[i, r, col]
            c = (tr - 1.0) / 2.0
            turn = np.arccos(min(1.0, max(-1.0, c)))
            worst = max(worst, np.sqrt(d @ d) + turn * radii[i])
        out[k] = worst
        fa[:] = fb
    return out


def warm_up(origins, axes, tip, lower, upper) -> None:
    """Call every kernel once on a chain's own arrays, so that numba compiles (or loads)
    them now: ``utamp warm-up``, and the first arm of a process under the compile notice."""
    q = np.clip(np.zeros(len(lower)), lower, upper)
    frames = np.empty((len(lower), 4, 4))
    goal = forward(origins, axes, tip, q, frames).copy()
    solve(origins, axes, tip, lower, upper, goal, q, 2, 1e-6)
    solve_seeds(origins, axes, tip, lower, upper, goal, q[None], 2, 1e-6, 1e-3, 1e-2)
    solve_batch(origins, axes, tip, lower, upper, goal[None], -np.ones((1, 2), np.int64),
                np.zeros((1, 2), np.bool_), -np.ones(1, np.int64), q[None], q, q[None], 2,
                1e-6, 1e-3, 1e-2, 10, 2)
    track(origins, axes, tip, lower, upper, goal[None], q, 2, 1e-6, 1, 1e-3, 1e-2)
    Q = np.stack([q, q])
    tool_poses(origins, axes, tip, Q)
    link_sweeps(origins, axes, tip, Q, np.ones(len(lower)))
