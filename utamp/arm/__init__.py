"""A real arm under the floating hand: the Franka Emika Panda of ``pybullet_data``, placed at
the scene's robot base, with inverse kinematics for the hand poses a plan fixes
(docs/arm.md). Needs ``pip install 'utamp[arm]'`` (pybullet); without it
:func:`available` says why and nothing else changes."""

from __future__ import annotations

import importlib.util


def available() -> str | None:
    """None when the arm can be loaded, else what to install."""
    if importlib.util.find_spec("pybullet") is None:
        return "pip install 'utamp[arm]' (pybullet)"
    return None
