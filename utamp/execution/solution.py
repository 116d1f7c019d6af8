"""``solve_scene``: a scene in; a plan, its TAMP actions and trajectories out."""

from __future__ import annotations

import time
from dataclasses import dataclass, field

from ..domains.problem import UTampTask, utamp_task
from ..domains.vocabulary import paper_notation
from ..geometry import Pose
from ..scene.model import Scene
from ..search import parse_domain, parse_problem, solve, validate_plan
from ..search.plan import Step, as_steps, ipc_lines
from .tamp import TampAction, tamp_actions
from .trajectory import Trajectory, spline_trajectory


@dataclass
class Solution:
    scene: Scene
    status: str
    steps: list[Step]                        # the symbolic plan
    actions: list[TampAction]
    trajectories: list[Trajectory | None]   # one per action; None for grasp/release
    final_poses: dict[str, Pose]
    task: UTampTask
    stats: dict = field(default_factory=dict)
    # the arm's joint path of each motion, by action index, once executed with an arm
    # (utamp.sim.execute fills it; utamp.arm.follow.JointPath)
    joints: dict = field(default_factory=dict)

    @property
    def solved(self) -> bool:
        return self.status == "solved"

    @property
    def plan(self) -> list[str]:
        """The symbolic plan as IPC lines."""
        return ipc_lines(self.steps)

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


# The scene pipeline plans on STRIPS by default although "fdr" searches far less (FD's
# counts; docs/benchmarks.md): measured with 20 pushed runs each (bench/run_sim.py), the
# plans "fdr" finds for dinner-for-two pick a cabbage next to the turnips' cells, and a push
# that leaves a turnip sticking into the cell beside it, which perception (spaces relate by
# centroid) still reads as free, puts a finger into it: 2 of 20 runs reached the goal; the
# "strips" plans reached it on 20 of 20. See docs/sim.md, "Disturbances".
SCENE_ENCODING = "strips"
METHODS = ("utamp", "agnostic")


def solve_scene(scene: Scene, *, time_limit: float | None = None, samples: int = 50,
                progress: bool = False, goal_atoms: tuple[str, ...] | None = None,
                hand: Pose | None = None, retreat: Pose | None = None,
                known: tuple[str, ...] = (), encoding: str = SCENE_ENCODING,
                held: tuple[str, tuple[str, str, str]] | None = None,
                method: str = "utamp", denied: tuple = ()) -> Solution:
    """Perceive, plan, and turn the plan into TAMP actions and trajectories (``samples``
    per motion). ``goal_atoms``, ``hand``, ``retreat`` and ``known`` continue from an
    executed state: the goal of the first plan, the hand where it is, the pre-pose to back
    off through, the facts perception cannot see (``utamp_task``), and ``held``: the
    object in the hand and its grasp sides; ``denied``: what the arm was found unable to
    do (``utamp.domains.vocabulary.denied`` facts). ``encoding`` is the
    planner's (:func:`utamp.search.solve`); see ``SCENE_ENCODING`` for the default.
    ``time_limit`` counts from the call: perception and the search share it.

    ``method="agnostic"`` plans without the motion-constraint predicates and refines the
    plan in the simulator instead (:mod:`utamp.baselines.agnostic`, the baseline the paper
    compares with); it starts from the scene as it is, so it takes none of the
    continuation arguments."""
    if method not in METHODS:
        raise ValueError(f"unknown method {method!r}: choose one of {', '.join(METHODS)}")
    if method == "agnostic":
        if goal_atoms is not None or hand is not None or held is not None or known or \
                denied:
            raise ValueError("method='agnostic' plans from the scene's own start only")
        from ..baselines.agnostic import solve_agnostic  # the one upward reach: it
        #                                                  refines in the simulator
        return solve_agnostic(scene, time_limit=time_limit, progress=progress)
    t0 = time.perf_counter()
    task = utamp_task(scene, goal_atoms, known, held, tuple(denied))
    t1 = time.perf_counter()
    if time_limit is not None and t1 - t0 >= time_limit:   # the limit covers perception
        out = plan_solution(scene, task, None, status="timeout")
        out.stats.update(reason="the time limit was reached while perceiving",
                         perceive_s=t1 - t0, plan_length=0)
        return out
    res = solve(task.domain, task.problem,
                time_limit=None if time_limit is None else time_limit - (t1 - t0),
                progress=progress, encoding=encoding)
    t2 = time.perf_counter()
    out = plan_solution(scene, task, res.steps if res.solved else None, hand=hand,
                        retreat=retreat, samples=samples, status=res.status, held=held)
    out.stats.update(res.stats, perceive_s=t1 - t0, execution_s=time.perf_counter() - t2,
                     plan_length=len(res.plan))
    return out


def plan_solution(scene: Scene, task: UTampTask, plan: list | None, *,
                  hand: Pose | None = None, retreat: Pose | None = None, samples: int = 50,
                  status: str = "solved",
                  held: tuple[str, tuple[str, str, str]] | None = None) -> Solution:
    """A Solution for a plan already known to reach ``task``'s goal (None: not solved):
    its TAMP actions and trajectories. ``plan``: steps, or IPC lines."""
    plan = as_steps(plan or [])
    actions, final = (tamp_actions(scene, plan, hand, retreat, held) if status == "solved"
                      else ([], {}))
    trajs = [spline_trajectory(list(a.via), samples) if a.kind in ("moveF", "moveH")
             else None for a in actions]
    return Solution(scene, status, plan, actions, trajs, final, task, {})


def plan_holds(task: UTampTask, plan: list) -> bool:
    """Does ``plan`` reach ``task``'s goal from its initial state (the lifted validator)?"""
    domain = parse_domain(task.domain)
    return validate_plan(domain, parse_problem(task.problem, domain), plan).valid
