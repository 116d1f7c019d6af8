"""``Solution``: a plan, its TAMP actions and trajectories. ``plan_solution`` makes one from
a plan already found, ``plan_holds`` checks a plan with the lifted validator. The search
that finds plans is in :mod:`utamp.execution.solve`, so that the simulator can hold
solutions without importing the planner."""

from __future__ import annotations

from dataclasses import dataclass, field

from ..domains.vocabulary import paper_notation
from ..geometry import Pose
from ..scene.model import Scene
from ..search.plan import PlanOutcome, Step, as_steps
from ..search.validate import validate_plan
from .problem import UTampTask
from .tamp import TampAction, tamp_actions
from .trajectory import Trajectory, spline_trajectories


@dataclass
class Solution(PlanOutcome):
    scene: Scene
    status: str
    steps: list[Step]                        # the symbolic plan
    actions: list[TampAction]
    trajectories: list[Trajectory | None]   # one per action; None for grasp/release
    final_poses: dict[str, Pose]
    task: UTampTask
    stats: dict = field(default_factory=dict)
    # the arm's joint path of each motion, by action index, once executed with an arm
    # (utamp.run.execute fills it; utamp.arm.follow.JointPath)
    joints: dict = field(default_factory=dict)

    def paper_plan(self) -> list[str]:
        return [paper_notation(s.name, s.args) for s in self.steps]

    def to_json(self) -> dict:
        stats = {k: (float(v) if hasattr(v, "item") else v) for k, v in self.stats.items()}
        return {"scene": self.scene.name, "status": self.status, "plan": self.plan,
                "paper_notation": self.paper_plan(),
                "tamp_actions": [a.to_json() for a in self.actions],
                "trajectories": [None if t is None else t.to_json()
                                 for t in self.trajectories],
                "joint_trajectories": [self.joints[k].to_json() if k in self.joints
                                       else None for k in range(len(self.actions))],
                "final_poses": {n: {"position": p.position.tolist(), "rpy": list(p.rpy())}
                                for n, p in self.final_poses.items()},
                "stats": stats}


def plan_solution(scene: Scene, task: UTampTask, plan: list | None, *,
                  hand: Pose | None = None, retreat: Pose | None = None, samples: int = 50,
                  status: str = "solved",
                  held: tuple[str, tuple[str, str, str]] | None = None) -> Solution:
    """A Solution for a plan already known to reach ``task``'s goal (None: not solved):
    its TAMP actions and trajectories. ``plan``: steps, or IPC lines."""
    plan = as_steps(plan or [])
    actions, final = (tamp_actions(scene, plan, hand, retreat, held, task.kin == "arm",
                                   task.arm.orders if task.arm is not None else None)
                      if status == "solved" else ([], {}))
    moving = [k for k, a in enumerate(actions) if a.kind in ("moveF", "moveH")]
    trajs: list[Trajectory | None] = [None] * len(actions)
    for k, tr in zip(moving, spline_trajectories([list(actions[k].via) for k in moving],
                                                 samples), strict=True):
        trajs[k] = tr
    return Solution(scene, status, plan, actions, trajs, final, task, {})


def plan_holds(task: UTampTask, plan: list) -> bool:
    """Does ``plan`` reach ``task``'s goal from its initial state (the lifted validator)?"""
    return validate_plan(*task.parsed(), plan).valid
