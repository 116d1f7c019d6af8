"""utamp.sim: the 2.5D tabletop simulator. ``execute`` runs a Solution, checks every
sample, pushes objects and replans on request; ``render`` draws and exports what happened."""

from .disturb import Disturbance, Replan
from .hand import hand_parts
from .verify import Failure, Frame, Report, execute

__all__ = ["Disturbance", "Failure", "Frame", "Replan", "Report", "execute", "hand_parts"]
