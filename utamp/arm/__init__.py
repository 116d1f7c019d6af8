"""A real arm under the floating hand: the Franka Emika Panda of ``pybullet_data``, placed at
the scene's robot base, with inverse kinematics for the hand poses a plan fixes
(docs/arm.md). Needs ``pip install 'utamp[arm]'`` (pybullet); without it
:func:`available` says why and nothing else changes."""

from __future__ import annotations

import contextlib
import importlib.util
import os
import sys


def available() -> str | None:
    """None when the arm can be loaded, else what to install."""
    if importlib.util.find_spec("pybullet") is None:
        return "pip install 'utamp[arm]' (pybullet)"
    return None


@contextlib.contextmanager
def quiet_pybullet():
    """File descriptors 1 and 2 sent to /dev/null meanwhile: pybullet's C library writes a
    "pybullet build time" line to stderr when it connects, which a ``--quiet`` run and a
    one-line error must not show."""
    sys.stdout.flush()
    sys.stderr.flush()
    saved = [os.dup(1), os.dup(2)]
    null = os.open(os.devnull, os.O_WRONLY)
    try:
        os.dup2(null, 1)
        os.dup2(null, 2)
        yield
    finally:
        os.dup2(saved[0], 1)
        os.dup2(saved[1], 2)
        for fd in (*saved, null):
            os.close(fd)
