"""Build the kernel families ahead of time (numba's ``pycc``): ``pip install`` runs it
through setup.py, ``utamp warm-up`` when no usable build exists.

Each family (:data:`utamp.search.compiled.EXPORTS`) becomes one extension module holding
every exported signature, the kernels those call, and ``digest()``: the digest of the
source it was built from, which the loader compares before using it. The machine code is
numba's own, from the same Python source, for this machine's CPU (``host``): the plans and
expansions are the JIT's (tests/test_compiled.py compares them).
"""

from __future__ import annotations

import importlib
import importlib.machinery
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import TextIO


def _numba_type(t: str, kt, sc):
    from numba import types

    from .search.compiled import split_top
    t = t.strip()
    if t == "KT":
        return kt
    if t == "SC":
        return sc
    if t == "none":
        return types.none
    if t.startswith("("):
        parts = split_top(t[1:-1])
        return types.Tuple([_numba_type(p, kt, sc) for p in parts])
    scalars = {"i32": types.int32, "i64": types.int64, "u64": types.uint64,
               "f64": types.float64, "b1": types.boolean}
    if "[" in t:
        base, dims = t.split("[", 1)
        return types.Array(scalars[base], dims.count(":"), "C")
    return scalars[t]


def build_family(family: str, out_dir: Path, stream: TextIO | None = None) -> Path:
    """Compile ``family`` into ``out_dir``; returns the module's path. Needs numba and a C
    compiler; raises what they raise."""
    os.environ["UTAMP_KERNELS"] = "jit"        # the kernel modules give numba's dispatchers
    from numba import types
    from numba.pycc import CC

    from .search import compiled as C
    from .search.heuristic import KernelTask, Scratch
    for key, cls in (("KT", KernelTask), ("SC", Scratch)):
        if len(cls._fields) != C.TUPLE_FIELDS[key]:
            raise RuntimeError(f"{cls.__name__} has {len(cls._fields)} fields; "
                               f"utamp.search.compiled.TUPLE_FIELDS says {C.TUPLE_FIELDS[key]}")
    i32 = types.Array(types.int32, 1, "C")
    kt = types.NamedUniTuple(i32, len(KernelTask._fields), KernelTask)
    sc = types.NamedUniTuple(i32, len(Scratch._fields), Scratch)
    t0 = time.perf_counter()
    cc = CC(C.module_name(family))
    out_dir = Path(out_dir).resolve()
    cc.output_dir = str(out_dir)
    cc.target_cpu = "host"
    cc.verbose = False
    n = 0
    for modname, kernels in C.EXPORTS[family].items():
        mod = importlib.import_module(modname)
        for kernel, sigs in kernels.items():
            fn = getattr(mod, kernel).py_func
            for i, sig in enumerate(sigs):
                args, ret = C.split_signature(sig)
                ret_t = _numba_type(ret, kt, sc)
                nb_sig = ret_t(*[_numba_type(a, kt, sc) for a in args])
                cc.export(C.export_name(modname, kernel, i), nb_sig)(fn)
                n += 1
    digest = C.source_digest(family)
    cc.export("digest", types.int64())(_constant(digest))
    if stream is not None:
        print(f"utamp: compiling the {family} kernels ahead of time ({n} signatures), "
              f"about {25 if family == 'search' else 10} s ...", file=stream, flush=True)
    out_dir.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory() as tmp:   # numba's pycc works in the current folder
        here = os.getcwd()
        os.chdir(tmp)
        try:
            cc.compile()
        finally:
            os.chdir(here)
    path = Path(cc.output_dir) / cc.output_file
    if stream is not None:
        print(f"utamp: {family} kernels built in {time.perf_counter() - t0:.1f} s: {path}",
              file=stream, flush=True)
    return path


def _constant(value: int):
    def digest():
        return value
    return digest


def build_parallel(families, out_dir: Path, stream: TextIO | None = sys.stderr,
                   pythonpath: str | None = None) -> dict[str, str]:
    """Build ``families`` into ``out_dir``, each in its own process at once (numba compiles
    on one thread); family -> the module's path, or why it failed (then the JIT runs that
    family: slower to start, same results)."""
    from .search.compiled import module_name
    out_dir = Path(out_dir).resolve()
    out_dir.mkdir(parents=True, exist_ok=True)
    env = dict(os.environ)
    if pythonpath:
        env["PYTHONPATH"] = pythonpath + os.pathsep + env.get("PYTHONPATH", "")
    procs = []
    for fam in families:
        procs.append((fam, subprocess.Popen(
            [sys.executable, "-m", "utamp.build_kernels", fam, str(out_dir)], env=env,
            stdout=subprocess.DEVNULL, stderr=None if stream is not None else subprocess.DEVNULL)))
    out = {}
    for fam, p in procs:
        path = next((out_dir / (module_name(fam) + suffix)
                     for suffix in importlib.machinery.EXTENSION_SUFFIXES[:1]), None)
        if p.wait() == 0 and path is not None and path.exists() and path.stat().st_size:
            out[fam] = str(path)
        else:
            out[fam] = f"failed (exit {p.returncode})"
            if stream is not None:
                print(f"utamp: the {fam} kernels could not be built ahead of time; numba "
                      f"compiles them at first use instead", file=stream, flush=True)
    return out


def writable_target() -> Path:
    """The package folder when a file can be made there, else the user's cache folder
    (:func:`utamp.search.compiled.build_folder`), where the loader looks too."""
    from .search import compiled as C
    probe = C.ROOT / f".utamp-write-probe-{os.getpid()}"
    try:
        probe.touch()
        probe.unlink()
        return C.ROOT
    except OSError:
        return C.build_folder()


def main(argv: list[str]) -> int:
    """``python -m utamp.build_kernels FAMILY OUT_DIR``: one family, progress on stderr."""
    family, out_dir = argv
    try:
        build_family(family, Path(out_dir), sys.stderr)
    except Exception as exc:     # no compiler, no numba: one line, the caller falls back
        first = str(exc).strip().splitlines()[0] if str(exc).strip() else ""
        print(f"utamp: building the {family} kernels failed: {type(exc).__name__}: {first}",
              file=sys.stderr, flush=True)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
