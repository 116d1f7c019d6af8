"""Execute a Solution's TAMP actions in a 2.5D kinematic world and verify every step.

``execute`` is the entry point; the checks live in :mod:`utamp.sim.checks` (one per TAMP
primitive), the closed loop of pushes and replans in :mod:`utamp.run.loop`, the report's
types in :mod:`utamp.sim.report`. Checks (``utamp.sim.world`` says what a collision is):

- motion: every motion starts where the hand is;
- collision, at every checked sample (``utamp.geometry.motion``: no point moves more than 4 mm
  between two): palm, fingers and the held object against every other solid — objects,
  supports, tables, the walls of solid containers;
- grasp, at ``grasp``: the palm's front face lies on the object's palm-part face and each
  finger's inner face on its finger part's face (within the tolerance); the object then
  moves rigidly with the hand. Whatever rested on it loses its support and falls;
- placement, at ``release``: the object overlaps nothing, its bottom lies on the named
  support's top face (or inside the named space), its centre of mass is over the support,
  and something holds it up; otherwise it falls;
- process, at ``clean``/``cook``: the object is on or in the appliance;
- goal: the final scene, perceived again, has the goal's facts.

With ``disturb`` > 0 objects are pushed between actions (``utamp.sim.disturb``); each time
the scene is perceived again, the tabletop parts made anew and a plan made from there to
the same goal atoms, which is then executed in turn.
"""

from __future__ import annotations

import time
from collections.abc import Callable

import numpy as np

from ..execution import Solution
from ..geometry.motion import RESOLUTION, TOLERANCE
from ..scene.model import Scene
from ..sim.checks import Checks, solids_of
from ..sim.report import Failure, Frame, Report
from .loop import ClosedLoop

__all__ = ["Failure", "Frame", "Report", "execute", "solids_of", "TOLERANCE"]


def execute(scene: Scene, solution: Solution, *, disturb: int = 0, seed: int = 0,
            resolution: float = RESOLUTION, time_limit: float | None = 10.0,
            progress: Callable[[int, int], None] | None = None,
            record: bool = False, arm: bool = True) -> Report:
    """Execute ``solution`` in ``scene`` (usually ``solution.scene``; another scene checks
    the plan against a world that changed after planning) and check every step; see the
    module docstring. ``disturb`` pushes as many objects between actions (``seed``), each
    followed by perception and a new plan (a search of ``time_limit`` seconds; should it
    give up without proving the goal unreachable, the rest of the plan being executed is
    kept when it still holds in the perceived state). ``progress(done,
    total)`` is called after every action; ``record`` keeps every sample as a ``Frame``.
    ``arm``: follow the hand with the scene's arm (utamp.arm.follow) where pybullet is
    installed and the scene has one; the report's ``arm`` says when its checks were
    skipped, and why. Each executed solution's ``joints`` then holds the arm's joint path
    of each of its motions."""
    t0 = time.perf_counter()
    solution.joints.clear()                 # filled again by this execution
    checks = Checks(scene, resolution, record, arm)
    loop = ClosedLoop(scene, solution, checks, progress)
    rng = np.random.default_rng(seed)
    try:
        failure, disturbances, done = loop.run(solution, disturb, rng, time_limit)
    finally:
        if checks.arm is not None:
            checks.arm.close()
    for plan, action, path in checks.joint_paths:      # each executed plan's own
        done[plan].joints[action] = path
    replanning = sum(d.replan.seconds for d in disturbances if d.replan is not None) + \
        sum(r.seconds for r in loop.arm_replans)
    arm = checks.arm.stats() if checks.arm is not None else {
        "model": scene.robot.model, "skipped": checks.arm_skipped}
    return Report(failure is None, failure, checks.samples,
                  time.perf_counter() - t0 - replanning, dict(checks.checks), disturbances,
                  goal_reached=failure is None,
                  final_scene=loop.current_scene(), solutions=done, frames=checks.frames,
                  arm=arm, joint_paths=checks.joint_paths, arm_replans=loop.arm_replans)
