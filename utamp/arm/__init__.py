"""A real arm under the floating hand: the Franka Emika Panda of ``pybullet_data``, placed at
the scene's robot base, with inverse kinematics for the hand poses a plan fixes
(docs/arm.md). Needs ``pip install 'utamp[arm]'`` (pybullet); without it
:func:`available` says why and nothing else changes."""

from __future__ import annotations

import importlib.util
import os
import sys


def available() -> str | None:
    """None when the arm can be loaded, else what to install."""
    if importlib.util.find_spec("pybullet") is None:
        return "pip install 'utamp[arm]' (pybullet)"
    return None


def import_pybullet():
    """pybullet, imported with its C library's "pybullet build time" line kept off
    stdout, where a plan or a report is being written."""
    if "pybullet" in sys.modules:
        return sys.modules["pybullet"]
    sys.stdout.flush()
    saved, null = os.dup(1), os.open(os.devnull, os.O_WRONLY)
    try:
        os.dup2(null, 1)
        import pybullet
    finally:
        os.dup2(saved, 1)
        os.close(saved)
        os.close(null)
    return pybullet
