"""utamp.sim: the 2.5D tabletop simulator. It checks a given solution, names the first
failure, disturbs the world and renders what happened; it never plans. Executing a solution
with pushes and replans is the run layer's (:func:`utamp.run.execute`)."""

from .disturb import Disturbance, Replan
from .hand import hand_parts
from .report import Failure, Frame, Report

__all__ = ["Disturbance", "Failure", "Frame", "Replan", "Report", "hand_parts"]


def __getattr__(name: str):
    if name == "execute":      # here before the run layer existed
        raise AttributeError("utamp.sim.execute moved to utamp.run.execute (also "
                             "utamp.execute): executing with replans is above the simulator")
    raise AttributeError(f"module 'utamp.sim' has no attribute {name!r}")
