"""The kernels ahead of time or just in time: the one ``njit`` every kernel module uses.

A process that plans once should not pay numba's import and cache load (~1 s) before its
first step, nor a user's first run the ~30 s compile. So ``pip install`` builds each kernel
family into an extension module with numba's ahead-of-time compiler (:mod:`utamp.build_kernels`;
``utamp._aot_search``, ``utamp._aot_arm``), from the same source and with the same numba,
and this module hands the kernel modules those compiled functions in place of numba's
dispatchers. numba is then never imported.

The JIT path stays, for development and where no build exists: a family falls back to it
when its module is missing, cannot load, or was built from other source (an edited
kernel: the module carries a digest of its family's source files). ``UTAMP_KERNELS=jit``
forces it, ``=aot`` demands the build (an error if it cannot be used).

A compiled function takes exactly the types it was built for (:data:`EXPORTS`); it is
wrapped so that any other call (another dtype, a strided array) goes to numba's dispatcher
instead, which is always right, merely slower. ``UTAMP_KERNELS_STRICT=1`` (the tests) makes
such a call an error, so that a missing signature is found and added, not hidden.
"""

from __future__ import annotations

import importlib
import importlib.util
import os
import sys
import time
import zlib
from pathlib import Path

import numpy as np

# family -> its modules -> kernel -> signatures. A signature is the argument types, "->",
# the return type. Arrays are C-contiguous: i32[:] 1-D, f64[:,:] 2-D; KT and SC are the
# search's named tuples of int32 arrays (utamp.search.heuristic.KernelTask and Scratch).
EXPORTS: dict[str, dict[str, dict[str, tuple[str, ...]]]] = {
    "search": {
        "utamp.search.heuristic": {
            "_undominated": ("i64[:], i64[:], i64[:], i64[:], i64 -> b1[:]",),
            "evaluate": ("u64[:], i64, b1, KT, SC, i64[:,:] -> (i64, i64)",),
            # FD's heap and its switch from buckets: Python calls them in the tests alone
            "_std_push": ("i64[:], i64, i64 -> i64",),
            "_std_pop": ("i64[:], i64 -> (i64, i64)",),
            "_to_heap": ("i32[:], i32[:], i32[:], i64[:], i64, i64[:], i64 -> i64",),
        },
        "utamp.search.lazy_search": {
            "search_kernel": ("KT, SC, i64[:,:], i64, b1, u64[:], u64[:,:], i32[:], i32[:], "
                              "i32[:,:], i32[:,:], i32[:,:], i32[:,:], i32[:,:,:], i32[:], "
                              "i64[:], i64[:,:], i64, u64[:], i32[:], i32[:], i64, i64 -> i64",),
            "_successor": ("u64[:], i64, u64[:], KT -> none",),
            "creating_ops": ("u64[:,:], KT, i32[:] -> none",),
            "rehash": ("u64[:,:], i64, i32[:] -> none",),
        },
        "utamp.search.neighbourhood": {
            "neighbourhood_plan": ("u64[:], i32[:], i64, KT, SC, u64[:,:], i32[:], i32[:], "
                                   "i32[:], i32[:], i32[:], i32[:], i32[:], i32[:], i32[:], "
                                   "i64[:] -> i64",),
        },
        "utamp.search.prune_kernels": {
            "drop_adds_in_pre": ("i64[:,:], i64[:,:] -> i64[:,:]",),
            "first_of_equal_ops": ("i32[:], i32[:], i32[:], i32[:], i32[:], i32[:] -> i64[:]",),
            "select_rows": ("i32[:], i32[:], i64[:] -> (i32[:], i32[:])",),
        },
        "utamp.search.relations": {
            "join_rows": ("i32[:,:], i64[:], i32[:,:], i64[:], i64[:], i64 -> i32[:,:]",),
        },
        "utamp.search.shorten": {
            "eliminate": ("u64[:], i32[:], i32[:], i32[:], i32[:], i32[:], i32[:], i32[:], i32[:] "
                          "-> b1[:]",),
        },
        "utamp.search.fdr_kernels": {
            "translate_rows": ("i64[:,:], i64[:,:], i64[:,:], i64[:,:], i64[:], i64[:], i64[:], "
                               "i64[:], i64[:], i64 -> (i64[:], i64[:], i32[:,:,:], i64[:], "
                               "i32[:,:,:])",),
            "dtg_reachable": ("i64[:,:], i64[:], i64[:], i64[:] -> b1[:]",),
            "rename_ops": ("i64[:], i64[:,:], i64[:], i64[:,:], i64[:], i64[:], i64[:] -> "
                           "(b1[:], i32[:], i64[:,:], i32[:], i64[:,:])",),
            "causal_weights": ("i64[:], i64[:,:], i64[:], i64[:,:], i64 -> i64[:,:]",),
            "gather_rows": ("i64[:], i32[:,:], i64[:], i64[:] -> (i32[:], i64[:,:])",
                            "i64[:], i64[:,:], i64[:], i64[:] -> (i32[:], i64[:,:])"),
            "reorder_ops": ("i64[:], i64[:,:], i64[:], i64[:,:], i64[:] -> "
                            "(b1[:], i64[:], i64[:,:], i64[:], i64[:,:])",),
            "strips_arrays": ("i64[:], i64[:,:], i64[:], i64[:,:], i64[:] -> "
                              "(i32[:], i32[:], i32[:], i32[:], i32[:], i32[:])",),
            "variable_order": ("i64[:,:], b1[:] -> i64[:]",),
        },
    },
    "arm": {
        "utamp.arm.kernels": {
            "forward": ("f64[:,:,:], f64[:,:], f64[:,:], f64[:], f64[:,:,:] -> f64[:,:]",),
            "solve": ("f64[:,:,:], f64[:,:], f64[:,:], f64[:], f64[:], f64[:,:], f64[:], i64, "
                      "f64 -> (f64[:], f64, f64)",),
            "solve_seeds": ("f64[:,:,:], f64[:,:], f64[:,:], f64[:], f64[:], f64[:,:], f64[:,:], "
                            "i64, f64, f64, f64 -> (f64[:], f64, f64)",),
            "solve_batch": ("f64[:,:,:], f64[:,:], f64[:,:], f64[:], f64[:], f64[:,:,:], "
                            "i64[:,:], b1[:,:], i64[:], f64[:,:], f64[:], f64[:,:], i64, f64, "
                            "f64, f64, i64, i64 -> (f64[:,:], f64[:], f64[:], b1[:])",),
            "track": ("f64[:,:,:], f64[:,:], f64[:,:], f64[:], f64[:], f64[:,:,:], f64[:], i64, "
                      "f64, i64, f64, f64 -> (f64[:,:], f64[:], f64[:])",),
            "tool_poses": ("f64[:,:,:], f64[:,:], f64[:,:], f64[:,:] -> f64[:,:,:]",),
            "link_sweeps": ("f64[:,:,:], f64[:,:], f64[:,:], f64[:,:], f64[:] -> f64[:]",),
        },
    },
}

# the source files a family's machine code is made from: its kernel modules and what they
# inline (the heuristics' codes); the digest adds the family's signatures above
SOURCES = {
    "search": ("search/heuristic.py", "search/lazy_search.py", "search/fdr_kernels.py",
               "search/registry.py", "search/shorten.py", "search/neighbourhood.py",
               "search/relations.py", "search/prune_kernels.py"),
    "arm": ("arm/kernels.py",),
}
# fields of KernelTask and Scratch (the build checks these against the named tuples)
TUPLE_FIELDS = {"KT": 18, "SC": 18}
FAMILY_OF = {mod: fam for fam, mods in EXPORTS.items() for mod in mods}
ROOT = Path(__file__).resolve().parent.parent           # the utamp package folder
DTYPES = {"i32": np.int32, "i64": np.int64, "u64": np.uint64, "f64": np.float64,
          "b1": np.bool_}


def module_name(family: str) -> str:
    return f"_aot_{family}"


def export_name(module: str, kernel: str, i: int) -> str:
    """The compiled module's name of one signature of one kernel."""
    return f"{module.rsplit('.', 1)[1]}__{kernel.lstrip('_')}__{i}"


def source_digest(family: str) -> int:
    """A digest of the family's source files and signatures (CRC-32 of each, and their
    sizes): the build stores it, the loader compares it, so an edited kernel is never run
    from an older build. (hashlib's import alone would cost 8 ms of every start.)"""
    sig = repr(sorted(EXPORTS[family].items())).encode()
    crc, size = zlib.crc32(sig), len(sig)
    for rel in SOURCES[family]:
        data = (ROOT / rel).read_bytes()
        crc = zlib.crc32(rel.encode() + data, crc)
        size += len(data)
    return (crc << 24) | (size & 0xFFFFFF)


def build_folder() -> Path:
    """Where ``utamp warm-up`` builds the modules when the package folder is read-only."""
    base = os.environ.get("XDG_CACHE_HOME") or str(Path.home() / ".cache")
    return Path(base) / "utamp" / f"aot-py{sys.version_info[0]}{sys.version_info[1]}"


def mode() -> str:
    """``jit``, ``aot`` or ``auto`` (the default: the build where it is usable)."""
    m = os.environ.get("UTAMP_KERNELS", "auto").strip().lower() or "auto"
    if m not in ("auto", "aot", "jit"):
        raise ValueError(f"UTAMP_KERNELS={m!r}: say auto, aot or jit")
    return m


def strict() -> bool:
    return os.environ.get("UTAMP_KERNELS_STRICT", "") not in ("", "0")


# family -> the loaded module, or the reason it is not used (a str); and seconds it took
_LOADED: dict[str, object] = {}
LOAD_S: dict[str, float] = {}


def _find(family: str):
    """The family's compiled module if one loads and matches the source (the package's
    own, else ``utamp warm-up``'s in the user's cache folder), else why not."""
    name = module_name(family)
    why = []
    for folder in (ROOT, build_folder()):
        path = next((folder / (name + sfx) for sfx in importlib.machinery.EXTENSION_SUFFIXES
                     if (folder / (name + sfx)).exists()), None)
        if path is None or path.stat().st_size == 0:   # 0 bytes: setup.py's placeholder
            continue
        spec = importlib.util.spec_from_file_location(f"utamp.{name}", path)
        try:
            mod = importlib.util.module_from_spec(spec)
            spec.loader.exec_module(mod)
        except Exception as exc:   # an ABI or CPU the build does not fit: use the JIT
            why.append(f"{path} does not load ({type(exc).__name__}: {exc})")
            continue
        if int(mod.digest()) != source_digest(family):
            why.append(f"{path} was built from other source (utamp warm-up rebuilds it)")
            continue
        return mod
    return why[0] if why else ("not built (pip install builds it where it finds a C "
                               "compiler; utamp warm-up too)")


def family(fam: str):
    """The family's compiled module, or a str saying why the JIT runs it instead."""
    if fam not in _LOADED:
        m = mode()
        if m == "jit":
            _LOADED[fam] = "UTAMP_KERNELS=jit"
        else:
            t0 = time.perf_counter()
            found = _find(fam)
            LOAD_S[fam] = time.perf_counter() - t0
            if m == "aot" and isinstance(found, str):
                raise RuntimeError(f"UTAMP_KERNELS=aot but the {fam} kernels' build: {found}")
            _LOADED[fam] = found
    return _LOADED[fam]


def uses_aot(fam: str) -> bool:
    return not isinstance(family(fam), str)


def status() -> dict[str, str]:
    """Each family and how its kernels run, for ``utamp warm-up`` and ``--json``."""
    out = {}
    for fam in EXPORTS:
        f = family(fam)
        out[fam] = f"ahead of time ({f.__file__})" if not isinstance(f, str) else f"JIT: {f}"
    return out


# what a scalar argument may be given as so that numba's dispatcher would type it alike
SCALAR_KINDS = {"i64": (int, np.integer), "f64": (float, int, np.floating, np.integer),
                "b1": (bool, np.bool_)}


def _parse_type(t: str):
    """(dtype, ndim) of an array argument, "KT"/"SC" for the named tuples, the accepted
    Python types of a scalar."""
    t = t.strip()
    if t in ("KT", "SC"):
        return t
    if "[" in t:
        base, dims = t.split("[", 1)
        return np.dtype(DTYPES[base]), dims.count(":")
    return SCALAR_KINDS[t]


def split_signature(sig: str) -> tuple[list[str], str]:
    """(argument types, return type) of ``"a, b -> r"``."""
    args, ret = sig.split("->")
    return split_top(args), ret.strip()


def split_top(s: str) -> list[str]:
    """Split on the commas outside brackets and parentheses."""
    out, depth, cur = [], 0, ""
    for ch in s:
        depth += (ch in "([") - (ch in ")]")
        if ch == "," and depth == 0:
            out.append(cur.strip())
            cur = ""
        else:
            cur += ch
    if cur.strip():
        out.append(cur.strip())
    return out


def _array_ok(a, dtype, ndim) -> bool:
    return (type(a) is np.ndarray and a.dtype == dtype and a.ndim == ndim
            and a.flags.c_contiguous)


_INT32 = np.dtype(np.int32)


def _tuple_ok(t, n) -> bool:
    """A named tuple of ``n`` contiguous int32 arrays (KernelTask, Scratch)."""
    return (isinstance(t, tuple) and len(t) == n
            and all(_array_ok(a, _INT32, 1) for a in t))


def _checked(qualname: str, compiled: list, sigs: tuple[str, ...], jit_fallback):
    """A wrapper that calls the compiled signature the arguments match, else the JIT."""
    plans = []
    n_kt, n_sc = TUPLE_FIELDS["KT"], TUPLE_FIELDS["SC"]
    for fn, sig in zip(compiled, sigs, strict=True):
        args, _ = split_signature(sig)
        plans.append((fn, [_parse_type(a) for a in args]))

    def fits(checks, argv) -> bool:
        if len(argv) != len(checks):
            return False
        for a, c in zip(argv, checks, strict=True):
            if type(c) is tuple and type(c[0]) is type:      # a scalar
                if not isinstance(a, c) or (a is True or a is False) and bool not in c:
                    return False
            elif c == "KT":
                if not _tuple_ok(a, n_kt):
                    return False
            elif c == "SC":
                if not _tuple_ok(a, n_sc):
                    return False
            elif not _array_ok(a, c[0], c[1]):
                return False
        return True

    if len(plans) == 1:
        fn0, checks0 = plans[0]

        def call(*argv):
            if fits(checks0, argv):
                return fn0(*argv)
            return _mismatch(qualname, argv, jit_fallback)
    else:
        def call(*argv):
            for fn, checks in plans:
                if fits(checks, argv):
                    return fn(*argv)
            return _mismatch(qualname, argv, jit_fallback)
    call.__name__ = qualname.rsplit(".", 1)[1]
    call.__qualname__ = call.__name__
    call.__doc__ = f"{qualname}, compiled ahead of time ({', '.join(sigs)})"
    call.aot = True
    return call


def _describe(a) -> str:
    if isinstance(a, np.ndarray):
        return f"{a.dtype}[{a.ndim}d{'' if a.flags.c_contiguous else ', strided'}]"
    if isinstance(a, tuple):
        return f"tuple({len(a)})"
    return type(a).__name__


def _mismatch(qualname: str, argv, jit_fallback):
    if strict():
        raise TypeError(f"{qualname}: no compiled signature for "
                        f"({', '.join(_describe(a) for a in argv)}); add it to "
                        f"utamp.search.compiled.EXPORTS")
    return jit_fallback()(*argv)


def njit(*args, **kwargs):
    """numba's ``njit`` for a kernel module: the compiled function when the kernel is an
    export of a built family, the Python function for a kernel only other kernels call
    (never run in that process: the compiled code holds its own copy), else numba's."""
    def decorate(fn):
        fam = FAMILY_OF.get(fn.__module__)
        if fam is None or not uses_aot(fam):
            return _jit(fn, kwargs)
        sigs = EXPORTS[fam][fn.__module__].get(fn.__name__)
        if sigs is None:
            return _not_exported(fn)
        mod = family(fam)
        compiled = [getattr(mod, export_name(fn.__module__, fn.__name__, i))
                    for i in range(len(sigs))]
        cache: dict = {}

        def jit_fallback():
            if "fn" not in cache:
                cache["fn"] = _jit(fn, kwargs)
            return cache["fn"]
        return _checked(f"{fn.__module__}.{fn.__name__}", compiled, sigs, jit_fallback)

    if len(args) == 1 and callable(args[0]) and not kwargs:
        return decorate(args[0])
    return decorate


def _jit(fn, kwargs):
    from .jit_notice import ensure_cache_folder
    ensure_cache_folder()     # before numba is imported (a read-only install)
    from numba import njit as numba_njit
    return numba_njit(**kwargs)(fn)


def _not_exported(fn):
    """A kernel that only compiled code calls. Called from Python it runs as Python
    (right, slow); under ``UTAMP_KERNELS_STRICT`` that is an error naming it."""
    def call(*argv, **kw):
        if strict():
            raise TypeError(f"{fn.__module__}.{fn.__name__} is called from Python but is "
                            f"not in utamp.search.compiled.EXPORTS")
        return fn(*argv, **kw)
    call.__name__ = fn.__name__
    call.py_func = fn
    return call
