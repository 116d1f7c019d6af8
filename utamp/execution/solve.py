"""``solve_scene``: a scene in; the paper's method's plan, its TAMP actions and trajectories
out (perception, the PDDL task, the search, then ``solution.plan_solution``)."""

from __future__ import annotations

import time

from ..errors import PDDLError
from ..geometry import Pose
from ..scene.model import Scene
from ..search import solve
from .problem import utamp_task
from .solution import Solution, plan_solution


class GeneratedTaskError(RuntimeError):
    """The PDDL utamp wrote from a scene does not parse: a bug of utamp's (the CLI's exit
    35), never the user's input error."""


# The scene pipeline plans on STRIPS by default although "fdr" searches far less (FD's
# counts; docs/benchmarks.md): measured with 20 pushed runs each (bench/run_sim.py), the
# plans "fdr" finds for dinner-for-two pick a cabbage next to the turnips' cells, and a push
# that leaves a turnip sticking into the cell beside it, which perception (spaces relate by
# centroid) still reads as free, puts a finger into it: 2 of 20 runs reached the goal; the
# "strips" plans reached it on 20 of 20. See docs/sim.md, "Disturbances".
SCENE_ENCODING = "strips"


def solve_scene(scene: Scene, *, time_limit: float | None = None, samples: int = 50,
                progress: bool = False, goal_atoms: tuple[str, ...] | None = None,
                hand: Pose | None = None, retreat: Pose | None = None,
                known: tuple[str, ...] = (), encoding: str = SCENE_ENCODING,
                held: tuple[str, tuple[str, str, str]] | None = None,
                denied: tuple = ()) -> Solution:
    """Perceive, plan, and turn the plan into TAMP actions and trajectories (``samples``
    per motion). ``goal_atoms``, ``hand``, ``retreat`` and ``known`` continue from an
    executed state: the goal of the first plan, the hand where it is, the pre-pose to back
    off through, the facts perception cannot see (``utamp_task``), and ``held``: the
    object in the hand and its grasp sides; ``denied``: what the arm was found unable to
    do (``utamp.domains.vocabulary.denied`` facts). ``encoding`` is the
    planner's (:func:`utamp.search.solve`); see ``SCENE_ENCODING`` for the default.
    ``time_limit`` counts from the call: perception and the search share it.

    This is the "utamp" method of the run layer's registry (:mod:`utamp.run.methods`),
    where the other methods (the agnostic baseline) are chosen."""
    t0 = time.perf_counter()
    task = utamp_task(scene, goal_atoms, known, held, tuple(denied))
    t1 = time.perf_counter()
    if time_limit is not None and t1 - t0 >= time_limit:   # the limit covers perception
        out = plan_solution(scene, task, None, status="timeout")
        out.stats.update(reason="the time limit was reached while perceiving",
                         perceive_s=t1 - t0, plan_length=0)
        return out
    try:
        res = solve(task.domain, task.problem,
                    time_limit=None if time_limit is None else time_limit - (t1 - t0),
                    progress=progress, encoding=encoding)
    except PDDLError as exc:      # the task is utamp's text: its error is utamp's bug
        raise GeneratedTaskError(f"the task utamp built for scene {scene.name!r} does not "
                                 f"parse: {exc.message}") from None
    t2 = time.perf_counter()
    out = plan_solution(scene, task, res.steps if res.solved else None, hand=hand,
                        retreat=retreat, samples=samples, status=res.status, held=held)
    out.stats.update(res.stats, perceive_s=t1 - t0, execution_s=time.perf_counter() - t2,
                     plan_length=len(res.plan))
    return out
