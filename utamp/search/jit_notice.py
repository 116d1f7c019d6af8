"""Saying so when numba compiles the kernels (about 20 s, once), why (no usable
ahead-of-time build: :mod:`.compiled`), and where the compiled kernels are cached.

numba broadcasts a ``numba:compile`` event only for a real compilation, never for a kernel
loaded from its cache; the first such event starts the notice, so a warm run prints
nothing. The CLI turns the notice on (:func:`enable`); as a library utamp stays silent.
"""

from __future__ import annotations

import os
import sys
import threading
import time
from contextlib import contextmanager
from pathlib import Path
from typing import TextIO

EXPECTED_S = 20   # a cold compile on a 2-core machine (docs/benchmarks.md measures it)

_STATE: dict = {"stream": None, "said": False}


def enable(stream: TextIO | None = None) -> None:
    """Print the notice and progress on ``stream`` (stderr) whenever kernels compile."""
    _STATE["stream"] = stream or sys.stderr


def disable() -> None:
    _STATE["stream"] = None


class _Progress:
    """Counts one block's finished compilations; on a terminal a ticker rewrites one line."""

    def __init__(self, stream: TextIO, label: str) -> None:
        self.stream = stream
        self.label = label
        self.tty = hasattr(stream, "isatty") and stream.isatty()
        self.done = 0
        self.t0 = 0.0
        self.stop = threading.Event()
        self.ticker: threading.Thread | None = None

    def start(self) -> None:
        self.t0 = time.perf_counter()
        if not _STATE["said"]:
            _STATE["said"] = True
            loader = sys.modules.get(__package__ + ".compiled")   # loaded: it chose the JIT
            why = loader.family("arm" if self.label == "arm" else "search") if loader else "?"
            print(f"utamp: compiling the planner's kernels, once: ~{EXPECTED_S} s "
                  f"(cached in {cache_folder()}); no ahead-of-time build used: {why}",
                  file=self.stream, flush=True)
        if self.tty:
            self.ticker = threading.Thread(target=self._tick, daemon=True)
            self.ticker.start()

    def _tick(self) -> None:
        while not self.stop.wait(0.5):
            self.stream.write(f"\r  {self.label}: {self.done} kernels, "
                              f"{time.perf_counter() - self.t0:.0f} s")
            self.stream.flush()

    def finish(self) -> None:
        self.stop.set()
        if self.ticker is not None:
            self.ticker.join()
        took = time.perf_counter() - self.t0
        print(("\r" if self.tty else "") + f"utamp: {self.label} kernels compiled: "
              f"{self.done} in {took:.1f} s" + " " * 8, file=self.stream, flush=True)


@contextmanager
def watch(label: str):
    """Around code that may compile kernels (``label``: which). The first compilation of
    the process prints the notice; the block's end, what it compiled. Nothing happens
    unless :func:`enable` was called, or when every kernel comes from the cache."""
    stream = _STATE["stream"]
    if stream is None or "numba" not in sys.modules:
        yield            # nothing can compile: the kernels were built ahead of time
        return
    from numba.core import event

    progress = _Progress(stream, label)

    class Listener(event.Listener):
        def on_start(self, ev) -> None:
            if not progress.t0:
                progress.start()

        def on_end(self, ev) -> None:
            progress.done += 1

    listener = Listener()
    event.register("numba:compile", listener)
    try:
        yield
    finally:
        event.unregister("numba:compile", listener)
        if progress.t0:
            progress.finish()


def cache_folder() -> str:
    """Where numba keeps utamp.search's compiled kernels: ``NUMBA_CACHE_DIR`` when set, else
    the package's ``__pycache__`` when writable, else numba's per-user cache folder (a
    read-only install)."""
    here = Path(__file__).resolve().parent
    if os.environ.get("NUMBA_CACHE_DIR"):
        return os.environ["NUMBA_CACHE_DIR"]
    pycache = here / "__pycache__"
    try:
        pycache.mkdir(exist_ok=True)
        probe = pycache / f".utamp-write-probe-{os.getpid()}"
        probe.touch()
        probe.unlink()
        return str(pycache)
    except OSError:
        from numba.misc.appdirs import AppDirs
        return AppDirs(appname="numba", appauthor=False).user_cache_dir


def _writable(folder: Path) -> bool:
    """Can a file be made in ``folder`` (made first if missing)?"""
    try:
        folder.mkdir(parents=True, exist_ok=True)
        probe = folder / f".utamp-write-probe-{os.getpid()}"
        probe.touch()
        probe.unlink()
        return True
    except OSError:
        return False


def ensure_cache_folder(stream: TextIO | None = None) -> str | None:
    """Before numba is imported: where neither the package's ``__pycache__`` nor numba's
    per-user folder takes a file (a read-only install used by a user without a writable
    home) and ``NUMBA_CACHE_DIR`` is unset, numba would fail with "no locator available";
    the kernels are then cached in a folder of the system's temporary directory,
    ``NUMBA_CACHE_DIR`` is set to it, and that is said once on ``stream`` (stderr).
    Returns the folder chosen, or None when nothing needed choosing."""
    if os.environ.get("NUMBA_CACHE_DIR"):
        return None
    here = Path(__file__).resolve().parent
    if _writable(here / "__pycache__"):
        return None
    home = Path(os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache") / "numba"
    if _writable(home):
        return None
    import tempfile
    folder = Path(tempfile.gettempdir()) / f"utamp-numba-cache-{os.getuid()}"
    if not _writable(folder):
        return None                   # nowhere at all: numba says so itself
    os.environ["NUMBA_CACHE_DIR"] = str(folder)
    print(f"utamp: neither the install ({here}) nor {home} is writable: the compiled "
          f"kernels are cached in {folder} (set NUMBA_CACHE_DIR to choose)",
          file=stream or sys.stderr)
    return str(folder)
