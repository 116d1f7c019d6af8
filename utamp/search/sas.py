"""Read a Fast Downward translator output (``output.sas``) as a utamp ground task.

FD's translator turns PDDL into a finite-domain (SAS+) task whose variable and operator
numbering decide every tie in FD's search: the order successors are generated in (FD sorts
operators by their preconditions) and which best supporter h_FF picks. Read here, each
variable value becomes a fact, operators keep FD's order, effects keep the file's order and
successors are generated in FD's order, so utamp's search on it expands exactly the states
FD's does (checked in tests and in bench/fd_sas.py). Planning researchers can so compare
search implementations on identical input: ``utamp plan --sas output.sas``.

Supported: version 3 files without axioms or conditional effects, unit or any costs read
as unit (utamp's search is unit-cost), which is what FD writes for STRIPS input.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ..errors import PDDLError, UnsupportedFeature
from .task import GroundTask, csr_from_padded


def read_sas(path: str | Path) -> GroundTask:
    """Parse ``path``; a malformed file raises PDDLError naming the line (exit 31)."""
    path = Path(path)
    try:
        data = path.read_bytes()
        if path.suffix == ".gz":
            import gzip
            import zlib
            try:
                data = gzip.decompress(data)
            except (OSError, EOFError, zlib.error) as exc:
                raise PDDLError(f"cannot read SAS file: not gzip data ({exc})",
                                str(path)) from None
        lines = data.decode("utf-8").splitlines()
    except OSError as exc:
        raise PDDLError(f"cannot read SAS file: {exc.strerror or exc}", str(path)) from None
    except UnicodeDecodeError as exc:
        line = data.count(b"\n", 0, exc.start) + 1
        col = exc.start - (data.rfind(b"\n", 0, exc.start) + 1) + 1
        raise PDDLError(f"not SAS text: byte 0x{data[exc.start]:02x} is not UTF-8",
                        str(path), line, col) from None
    where = [0]  # the line being read, for the error message
    try:
        return _parse(lines, str(path), where)
    except (ValueError, IndexError) as exc:
        raise PDDLError(f"malformed SAS file: {exc}", str(path),
                        max(1, min(where[0], len(lines))), 1) from None


def _parse(lines: list[str], path: str, where: list[int]) -> GroundTask:
    pos = 0

    def nxt() -> str:
        nonlocal pos
        pos += 1
        where[0] = pos
        return lines[pos - 1].strip()

    def expect(word: str) -> None:
        got = nxt()
        if got != word:
            raise ValueError(f"expected {word!r}, found {got!r}")

    def count(what: str) -> int:
        """A count on a line of its own: never negative, never more than lines are left."""
        n = int(nxt())
        if not 0 <= n <= len(lines) - pos:
            raise ValueError(f"{what} count {n} is out of range")
        return n

    def var(v: int) -> int:
        if not 0 <= v < nvars:
            raise ValueError(f"variable {v} is out of range 0..{nvars - 1}")
        return v

    def value(v: int, x: int, any_ok: bool = False) -> int:
        if not (0 <= x < sizes[var(v)] or (any_ok and x == -1)):
            raise ValueError(f"value {x} of variable {v} is out of range 0..{sizes[v] - 1}")
        return x

    def pair() -> tuple[int, int]:
        v, x = map(int, nxt().split())
        return var(v), value(v, x)

    expect("begin_version")
    version = nxt()
    if version != "3":
        raise ValueError(f"SAS version {version!r}: only version 3 (FD's translator since "
                         "2014) is read")
    expect("end_version")
    expect("begin_metric")
    if nxt() not in ("0", "1"):
        raise ValueError("the metric line must be 0 (unit cost) or 1 (action costs)")
    expect("end_metric")
    nvars = count("variable")
    offset, names = [], []
    for _ in range(nvars):
        expect("begin_variable")
        nxt()
        nxt()
        rng = count("value")
        if rng < 1:
            raise ValueError("a variable needs at least one value")
        offset.append(len(names))
        names.extend(nxt() for _ in range(rng))
        expect("end_variable")
    sizes = np.diff([*offset, len(names)])
    for _ in range(count("mutex group")):
        expect("begin_mutex_group")
        for _ in range(count("mutex fact")):
            pair()
        expect("end_mutex_group")
    expect("begin_state")
    init = [offset[v] + value(v, int(nxt())) for v in range(nvars)]
    expect("end_state")
    expect("begin_goal")
    goal = [offset[v] + val for v, val in (pair() for _ in range(count("goal")))]
    expect("end_goal")
    pres, adds, dels, keys, op_names = [], [], [], [], []
    for _ in range(count("operator")):
        expect("begin_operator")
        op_names.append(nxt())
        cond = [pair() for _ in range(count("prevail condition"))]
        add, dele, set_vars = [], [], set()
        for _ in range(count("effect")):
            parts = list(map(int, nxt().split()))
            if parts[0] != 0:
                raise UnsupportedFeature("unsupported SAS feature: conditional effects",
                                         path, pos, 1)
            v, pre, post = parts[1:]
            if v in set_vars:   # which value would win is not defined: FD's translator
                raise ValueError(f"operator {op_names[-1]!r} sets variable {v} twice")
            set_vars.add(v)
            value(v, pre, any_ok=True)
            value(v, post)
            if pre != -1:
                cond.append((v, pre))
                dele.append(offset[v] + pre)
            else:
                dele.extend(offset[v] + x for x in range(sizes[v]) if x != post)
            add.append(offset[v] + post)
        nxt()  # the cost: utamp's search counts every operator as 1
        expect("end_operator")
        keys.append(sorted(cond))
        pres.append([offset[v] + val for v, val in cond])
        adds.append(add)
        dels.append([d for d in dele if d not in add])
    if count("axiom") != 0:
        raise UnsupportedFeature("unsupported SAS feature: axioms", path, pos, 1)

    def pad(rows):
        w = max((len(r) for r in rows), default=0)
        m = np.full((len(rows), w), -1, dtype=np.int64)
        for i, r in enumerate(rows):
            m[i, : len(r)] = r
        return m

    (pp, pi), (dp, di) = (csr_from_padded(pad(x)) for x in (pres, dels))
    # effects keep the file's order: it is the order FD builds its unary operators in
    ap = np.zeros(len(adds) + 1, dtype=np.int32)
    np.cumsum([len(a) for a in adds], out=ap[1:])
    ai = np.array([f for a in adds for f in a], dtype=np.int32)
    order = sorted(range(len(keys)), key=lambda i: (keys[i], i))  # FD's successor generator
    rank = np.empty(len(keys), dtype=np.int64)
    rank[order] = np.arange(len(keys))
    n = len(op_names)
    return GroundTask(facts=names, init=np.array(init, np.int32),
                      goal=np.array(sorted(goal), np.int32), pre_ptr=pp, pre_idx=pi,
                      add_ptr=ap, add_idx=ai, del_ptr=dp, del_idx=di,
                      op_schema=np.arange(n, dtype=np.int32),
                      op_args=np.zeros((n, 0), np.int32), schema_names=tuple(op_names),
                      objects=(), succ_rank=rank,
                      stats={"reachable_actions": n, "source": "sas"})
