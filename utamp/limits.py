"""Time and memory limits that bind a whole run of the ``utamp`` command.

The planner's own checks (grounding between joins, translation between stages, the search
between chunks of expansions) stop a run cleanly and keep its statistics, but compiled
code cannot be interrupted from Python, and numba's start-up, parsing, scene loading and
perception do not read the clock. So the console script, given a limit, forks: the child
does the work; the parent, which never imports numpy or numba, watches the child's clock
and resident memory and ends it when a limit passes. Fast Downward's driver runs its
components as child processes under limits in the same way.

The parent ends the child ``GRACE_S`` after the time limit (the child's own check comes
first when it can), and as soon as the child's resident set passes the memory limit,
measured every ``POLL_S`` seconds from ``/proc`` (Linux; elsewhere only the time limit is
watched). A run it ends leaves no output: the files the command was told to write are
removed, with any temporary file the child was writing.
"""

from __future__ import annotations

import os
import signal
import sys
import time
from collections.abc import Callable
from pathlib import Path

from . import errors as E

POLL_S = 0.005      # the watch's period: 5 ms of allocation is far below 100 MB
GRACE_S = 0.25      # the child's own time check gets this long to report first
INTERRUPT_WAIT_S = 1.0

_PAGE = os.sysconf("SC_PAGE_SIZE") if hasattr(os, "sysconf") else 4096


def rss_bytes(pid: int | None = None) -> int | None:
    """Resident set size of process ``pid`` (default: this one), or None where /proc is
    not readable (not Linux, or the process has ended)."""
    try:
        with open(f"/proc/{pid or 'self'}/statm", "rb") as fh:
            return int(fh.read().split()[1]) * _PAGE
    except (OSError, ValueError, IndexError):
        return None


def process_start() -> float:
    """The ``time.perf_counter()`` value at which this process was started (exec'd), from
    /proc (10 ms resolution), so a time limit counts Python's own start-up too; now, where
    /proc cannot say."""
    now = time.perf_counter()
    try:
        with open("/proc/self/stat", "rb") as fh:
            fields = fh.read().rsplit(b")", 1)[1].split()
        ticks = int(fields[19])                  # field 22: starttime, in clock ticks
        age = time.clock_gettime(time.CLOCK_BOOTTIME) - ticks / os.sysconf("SC_CLK_TCK")
    except (OSError, ValueError, IndexError, AttributeError):
        return now
    return now - age if 0.0 <= age < 60.0 else now


def can_supervise() -> bool:
    return hasattr(os, "fork") and hasattr(os, "waitpid")


def temp_name(target: Path) -> str:
    """The prefix of the temporary files this process writes for ``target``; the parent
    removes ``<prefix>*.tmp`` of a child it ended."""
    return f".{target.name}.{os.getpid()}."


def supervised(work: Callable[[], int], *, started: float, time_limit: float | None,
               memory_mb: float | None, outputs: list[str]) -> int:
    """Run ``work()`` in a child process under the limits and return its exit code, or
    22/23/130 with one line on stderr when the parent had to end it. ``started`` is the
    ``time.perf_counter()`` value the time limit counts from; ``outputs`` the files the
    run may write (removed when it is ended)."""
    sys.stdout.flush()
    sys.stderr.flush()
    pid = os.fork()
    if pid == 0:                                  # the child: do the work, never return
        code = 1
        try:
            signal.signal(signal.SIGINT, interrupt_once)
            code = work()
        except SystemExit as exc:
            code = exc.code if isinstance(exc.code, int) else E.EXIT_USAGE
        finally:
            try:
                sys.stdout.flush()
                sys.stderr.flush()
            finally:
                os._exit(code)
    return _watch(pid, started, time_limit, memory_mb, outputs)


_INTERRUPTED: list[float] = []
DOUBLE_S = 0.2      # a second SIGINT this soon after the first is the same Ctrl-C


def interrupt_once(*_) -> None:
    """The command's SIGINT handler: note the interrupt and raise KeyboardInterrupt. A
    Ctrl-C at a terminal reaches a watched child twice (from the terminal, and forwarded
    by the parent, which a signal sent to the parent alone needs): the second, within
    ``DOUBLE_S``, must not break the handling of the first. The note lets the command
    report the interrupt when the exception was lost on its way (numpy turns one during
    its import into an ImportError; llvmlite's callbacks swallow it)."""
    now = time.perf_counter()
    if _INTERRUPTED and now - _INTERRUPTED[-1] < DOUBLE_S:
        return
    _INTERRUPTED.append(now)
    raise KeyboardInterrupt


def was_interrupted() -> bool:
    return bool(_INTERRUPTED)


def _watch(pid: int, started: float, time_limit: float | None, memory_mb: float | None,
           outputs: list[str]) -> int:
    interrupted: list[float] = []
    old = {s: signal.getsignal(s) for s in (signal.SIGINT, signal.SIGTERM)}

    def on_interrupt(*_) -> None:
        interrupted.append(time.perf_counter())
        try:
            os.kill(pid, signal.SIGINT)
        except ProcessLookupError:
            pass

    signal.signal(signal.SIGINT, on_interrupt)
    signal.signal(signal.SIGTERM, lambda *_: interrupted.append(-1.0))
    deadline = None if time_limit is None else started + time_limit + GRACE_S
    limit = None if memory_mb is None else memory_mb * 2**20
    peak = 0
    try:
        while True:
            done, status = os.waitpid(pid, os.WNOHANG)
            if done:
                return _child_code(status)
            now = time.perf_counter()
            if interrupted and (interrupted[0] < 0 or now - interrupted[0] > INTERRUPT_WAIT_S):
                _end(pid, outputs)                # the child did not stop on its own
                print("utamp: interrupted", file=sys.stderr)
                return 130 if interrupted[0] >= 0 else 128 + signal.SIGTERM
            if deadline is not None and now > deadline:
                _end(pid, outputs)
                print(f"utamp: out of time: --time-limit {time_limit:g} s reached; the run "
                      f"was stopped {now - started:.2f} s after its start", file=sys.stderr)
                return E.EXIT_OUT_OF_TIME
            if limit is not None:
                rss = rss_bytes(pid) or 0
                peak = max(peak, rss)
                if rss > limit:
                    _end(pid, outputs)
                    print(f"utamp: out of memory: the run's resident memory reached "
                          f"{rss / 2**20:,.0f} MiB, past --memory-limit {memory_mb:g} MB; "
                          f"stopped {now - started:.2f} s after its start", file=sys.stderr)
                    return E.EXIT_OUT_OF_MEMORY
            time.sleep(POLL_S)
    finally:
        for s, handler in old.items():
            signal.signal(s, handler)


def _child_code(status: int) -> int:
    if os.WIFEXITED(status):
        return os.WEXITSTATUS(status)
    sig = os.WTERMSIG(status) if os.WIFSIGNALED(status) else 0
    name = signal.Signals(sig).name if sig in signal.Signals._value2member_map_ else str(sig)
    print(f"utamp: internal error: the planning process ended with signal {name}; "
          "please report it with the command and its input", file=sys.stderr)
    return E.EXIT_CRITICAL


def _end(pid: int, outputs: list[str]) -> None:
    """Kill the child, reap it, and remove what it may have written."""
    try:
        os.kill(pid, signal.SIGKILL)
    except ProcessLookupError:
        pass
    try:
        os.waitpid(pid, 0)
    except ChildProcessError:
        pass
    for out in outputs:
        target = Path(out)
        folder = target.parent if str(target.parent) else Path(".")
        try:
            if target.exists() and not target.resolve().is_file():
                continue                  # a device or a pipe (/dev/null): never removed
            target.unlink(missing_ok=True)
            for tmp in folder.glob(f".{target.name}.{pid}.*.tmp"):
                tmp.unlink(missing_ok=True)
        except OSError:
            pass
