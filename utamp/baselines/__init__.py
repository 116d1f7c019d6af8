"""Planning methods utamp is compared with, built from its own parts: the constraint-agnostic
baseline (:mod:`utamp.baselines.agnostic`). They sit above the simulator, which they use to
refine their plans."""

from .agnostic import Learned, Settings, solve_agnostic

__all__ = ["Learned", "Settings", "solve_agnostic"]
