"""utamp.execution: plan -> TAMP actions (moveF, grasp, moveH, release) -> trajectories."""

from .solution import Solution, plan_holds, plan_solution
from .solve import SCENE_ENCODING, solve_scene
from .tamp import TampAction, tamp_actions
from .trajectory import Trajectory, spline_trajectory

__all__ = ["SCENE_ENCODING", "Solution", "TampAction", "Trajectory", "plan_holds",
           "plan_solution", "solve_scene", "spline_trajectory", "tamp_actions"]
