"""utamp.sim: execute a Solution kinematically and verify it (the simulator's core)."""

from .hand import hand_parts
from .verify import Failure, Report, execute

__all__ = ["Failure", "Report", "execute", "hand_parts"]
