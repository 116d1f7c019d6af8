"""Execute a Solution's TAMP actions in a kinematic world and verify them.

At every trajectory sample the hand (palm, fingers) and the held object are checked against
every other solid box (objects, supports, tabletop parts, the table): a collision is an
interior overlap deeper than ``tolerance``, so touching is allowed. At ``grasp`` the hand
must sit on the object exactly as the grasp parts say; at ``release`` the object must rest
on the support's top face with its centre over the support and overlap nothing. At the end
the scene, perceived again, must satisfy the goal's geometric facts. The report names the
first failing action, the check, the objects and the sample time.

This is the verification core of the simulator (issue 5): no pictures, disturbances or
falling yet.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field

import numpy as np

from ..domains.problem import paper_notation
from ..execution import Solution
from ..geometry import Box, Pose, grasp_pose, perceive
from ..geometry.collision import boxes_overlap
from .hand import hand_parts

TOLERANCE = 1e-3   # metres of interpenetration that still count as touching


@dataclass(frozen=True)
class Failure:
    action: int        # index into solution.actions
    step: str          # the plan step, paper notation
    check: str         # "collision" | "grasp" | "placement" | "goal" | "plan"
    objects: tuple[str, ...]
    t: float | None
    detail: str

    def __str__(self) -> str:
        at = f" at t={self.t:.2f}" if self.t is not None else ""
        return (f"action {self.action} ({self.step}){at}: {self.check} failed: {self.detail} "
                f"[{', '.join(self.objects)}]")


@dataclass
class Report:
    ok: bool
    failure: Failure | None = None
    samples: int = 0
    seconds: float = 0.0
    checks: dict = field(default_factory=dict)


def _solids(solution: Solution) -> dict[str, Box]:
    boxes = {b.name: b for b in solution.scene.boxes if b.kind != "space"}
    for t in solution.scene.of_kind("table"):
        boxes[t.name] = t.box()
    return boxes


class _World:
    """Poses of the solid boxes, with their centres and bounding radii as arrays so that
    each query first culls by bounding spheres (numpy, all boxes at once); only the few
    that pass get the exact separating-axis test."""

    def __init__(self, solids: dict[str, Box]):
        self.solids = solids
        self.names = list(solids)
        self.poses = {n: b.pose for n, b in solids.items()}
        self.centers = np.array([self.poses[n].position for n in self.names])
        self.radii = np.array([np.linalg.norm(solids[n].size) / 2 for n in self.names])

    def move(self, name: str, pose: Pose) -> None:
        self.poses[name] = pose
        self.centers[self.names.index(name)] = pose.position

    def hits(self, pose: Pose, size, skip: set[str]) -> list[str]:
        r = float(np.linalg.norm(size)) / 2
        near = np.linalg.norm(self.centers - pose.position, axis=1) < self.radii + r
        out = []
        for j in np.flatnonzero(near):
            n = self.names[j]
            if n not in skip and boxes_overlap(pose, size, self.poses[n],
                                               self.solids[n].size, margin=TOLERANCE):
                out.append(n)
        return out


def execute(solution: Solution, progress=None) -> Report:
    """Run and check every TAMP action of ``solution`` (see the module docstring).

    ``progress(done, total)``, if given, is called after every action."""
    t0 = time.perf_counter()
    solids = _solids(solution)
    W = _World(solids)
    world = W.poses
    size = {n: b.size for n, b in solids.items()}
    steps = [paper_notation(s) for s in solution.plan]
    samples = 0
    held: tuple[str, Pose] | None = None   # object and its pose in the hand frame

    def fail(i, a, check, objs, t, detail):
        return Report(False, Failure(i, steps[a.step] if a.step < len(steps) else "?", check,
                                     tuple(objs), t, detail), samples,
                      time.perf_counter() - t0)

    for i, (a, traj) in enumerate(zip(solution.actions, solution.trajectories, strict=True)):
        if progress is not None and i:
            progress(i, len(solution.actions))
        if a.kind in ("moveF", "moveH"):
            parts = hand_parts(a.grasp, size.get(a.obj, np.full(3, 0.08)))
            for k in range(len(traj.times)):
                samples += 1
                hand = traj.pose(k)
                skip = set()
                for p in parts:
                    hit = W.hits(hand @ p.offset, p.size, skip)
                    if hit:
                        return fail(i, a, "collision", [f"hand {p.name}", *hit],
                                    float(traj.times[k]),
                                    f"the {p.name} enters {', '.join(hit)}")
                if held is not None:
                    obj_pose = hand @ held[1]
                    hit = W.hits(obj_pose, size[held[0]], {held[0]})
                    if hit:
                        return fail(i, a, "collision", [held[0], *hit],
                                    float(traj.times[k]),
                                    f"the held {held[0]} enters {', '.join(hit)}")
        elif a.kind == "grasp":
            if held is not None:
                return fail(i, a, "grasp", [a.obj, held[0]], None,
                            f"the hand already holds {held[0]}")
            if a.obj not in world:
                return fail(i, a, "grasp", [a.obj], None, f"{a.obj} does not exist")
            expected = world[a.obj] @ grasp_pose(*a.grasp, size[a.obj])
            if not expected.isclose(a.hand_end, atol=1e-6):
                return fail(i, a, "grasp", [a.obj], None,
                            "the hand is not on the grasp parts "
                            f"{'/'.join(a.grasp)} of {a.obj}")
            held = (a.obj, a.hand_end.inverse() @ world[a.obj])
            samples += 1
        elif a.kind == "release":
            if held is None or held[0] != a.obj:
                return fail(i, a, "placement", [a.obj], None, f"{a.obj} is not held")
            pose = a.hand_end @ held[1]
            msg = _placement_problem(a.obj, pose, size[a.obj], a.support, W)
            if msg:
                return fail(i, a, "placement", [a.obj, a.support], None, msg)
            W.move(a.obj, pose)
            held = None
            samples += 1
    # the goal, perceived again
    boxes = [Box(b.name, b.size, world.get(b.name, b.pose), b.kind)
             for b in solution.scene.boxes]
    facts = set(perceive(boxes, solution.scene.robot_base).pddl())
    missing = [g for g in solution.task.goal_atoms
               if g.startswith("(oc ") and "hand" not in g and g not in facts]
    if missing:
        last = solution.actions[-1] if solution.actions else None
        return Report(False, Failure(len(solution.actions) - 1, steps[last.step] if last
                                     else "-", "goal", (), None,
                                     f"not perceived at the end: {', '.join(missing)}"),
                      samples, time.perf_counter() - t0)
    return Report(True, None, samples, time.perf_counter() - t0)


def _placement_problem(name: str, pose: Pose, size, support: str, W: _World) -> str | None:
    """Why ``name`` at ``pose`` is not stably placed on ``support`` (None when it is)."""
    world, solids = W.poses, W.solids
    others = W.hits(pose, size, {name})
    if others:
        return f"{name} would overlap {', '.join(others)}"
    sup = solids.get(support)
    if sup is None:  # a container space: the object must stand on something below it
        return None
    top = float((world[support].position + np.abs(world[support].rotation) @ sup.size
                 / 2)[2])
    bottom = float((pose.position - np.abs(pose.rotation) @ np.asarray(size) / 2)[2])
    if abs(bottom - top) > TOLERANCE:
        return f"{name}'s bottom is {bottom - top:+.3f} m off {support}'s top face"
    local = world[support].inverse().apply(pose.position)
    if np.any(np.abs(local[:2]) > sup.size[:2] / 2 + 1e-9):
        return f"{name}'s centre of mass is not over {support}"
    return None
