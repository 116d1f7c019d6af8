"""utamp.run: what to do next, above the simulator and the planners.

Planning methods as a registry (``methods.METHODS``, ``solve_scene(scene, method=...)``),
and the closed loop that executes a solution in the simulator, pushes objects, perceives
again and replans, and plans around what the arm was found unable to do
(``loop.ClosedLoop``, ``execute``).
"""

from .execute import execute
from .methods import METHODS, Method, solve_scene

__all__ = ["METHODS", "Method", "execute", "solve_scene"]
