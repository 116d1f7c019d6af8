"""Builds the planner's and the arm's kernels ahead of time at install (numba's pycc: about
30 s on two cores; progress with ``pip install -v``). Without a C compiler the install
still succeeds and numba compiles the kernels at first use (docs/install.md)."""

import sys
from pathlib import Path

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

HERE = Path(__file__).resolve().parent
FAMILIES = ("search", "arm")


class BuildKernels(build_ext):
    """The extension modules are numba's output, not C sources: utamp.build_kernels."""

    def build_extensions(self):
        sys.path.insert(0, str(HERE))
        from utamp.build_kernels import build_parallel
        out_dir = Path(self.get_ext_fullpath("utamp._aot_search")).resolve().parent
        print(f"utamp: building the kernels ahead of time into {out_dir} (about 30 s)",
              file=sys.stderr, flush=True)
        built = build_parallel(FAMILIES, out_dir, sys.stderr, pythonpath=str(HERE))
        for fam, where in built.items():
            path = Path(self.get_ext_fullpath(f"utamp._aot_{fam}"))
            if not path.exists():
                path.write_bytes(b"")    # a placeholder the loader skips: the JIT runs it
            print(f"utamp: {fam} kernels: {where}", file=sys.stderr, flush=True)


setup(ext_modules=[Extension(f"utamp._aot_{fam}", sources=[]) for fam in FAMILIES],
      cmdclass={"build_ext": BuildKernels})
