"""Disturbances: an object not in the hand is pushed to a random nearby pose, and the scene
as it now is becomes a new scene to perceive and plan in (the hand empty after a release,
or holding an object after a grasp).

A displacement is a shift of at most ``SHIFT`` metres (uniform over the disc) and a yaw of at
most ``YAW`` degrees, seeded. It is kept only where the object still stands supported at its
height, overlaps no solid and no part of the hand, and, when it stands on a table, stays
within the table; up to ``TRIES`` draws per object. Objects with something resting on
them are not pushed (the top one would have to be carried along)."""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

import numpy as np

from ..geometry import Box, Pose
from ..geometry.collision import boxes_overlap
from ..scene.model import Scene
from .world import TOLERANCE, World, box_corners

SHIFT = 0.05   # metres
YAW = 30.0     # degrees
TRIES = 200


@dataclass(frozen=True)
class Replan:
    status: str         # "solved" | "unsolvable" | ...
    seconds: float      # perceive + plan + motion parameters
    length: int         # symbolic plan length (0 when not solved)
    source: str = "search"   # "search", or "previous plan" (its rest still held)


@dataclass(frozen=True)
class Disturbance:
    number: int                  # 1, 2, ...
    plan: int                    # the plan executing then: index into Report.solutions
    after_action: int            # index of the action after which it happened
    obj: str                     # "" when no object could be pushed anywhere
    shift: tuple[float, float]   # metres
    yaw: float                   # degrees
    replan: Replan | None = None
    at: tuple[float, float] = (0.0, 0.0)   # where the push left the object's centre (x, y)
    holding: str = ""            # the object in the hand during the push ("" : hand empty)

    def __str__(self) -> str:
        if not self.obj:
            return (f"disturbance {self.number}: no object could be pushed after action "
                    f"{self.after_action} of plan {self.plan}")
        s = (f"disturbance {self.number}: {self.obj} pushed by ({self.shift[0]:+.3f}, "
             f"{self.shift[1]:+.3f}) m, yaw {self.yaw:+.1f} deg after action "
             f"{self.after_action} of plan {self.plan}"
             + (f" (the hand holding {self.holding})" if self.holding else ""))
        if self.replan is not None:
            r = self.replan
            s += (f"; replanned in {r.seconds:.3f}s: {r.status}" +
                  (f", {r.length} steps" if r.status == "solved" else "") +
                  (f" (the search timed out; kept the {r.length} remaining steps of the "
                   "previous plan, still valid)" if r.source != "search" else ""))
        return s


def scene_now(scene: Scene, poses: dict[str, Pose], pinned: tuple[Box, ...]) -> Scene:
    """``scene`` with its objects at ``poses`` and the tabletop parts ``pinned`` kept by
    name; the other tabletop parts are generated again (dynamic parts)."""
    items = tuple(dataclasses.replace(i, pose=poses[i.name]) if i.name in poses else i
                  for i in scene.items)
    return dataclasses.replace(scene, items=items, pinned_parts=pinned)


def _on_table(world: World, name: str, supports: list[str], tables: list[str]) -> bool:
    """Are the object's bottom corners all inside the footprint of a table it stands on?"""
    i = world.index[name]
    c = box_corners(world.poses[name].position, world.poses[name].rotation, world.size[i])
    bottom = c[np.argsort(c[:, 2])[:4]]
    for t in tables:
        if t in supports:
            shape = world.shapes[world.index[t]]
            return all(shape.point_query(tuple(p[:2])).distance <= 1e-9 for p in bottom)
    return True


def displace(world: World, hand: list[tuple[Pose, np.ndarray]],
             rng: np.random.Generator) -> tuple[str, tuple[float, float], float] | None:
    """Push one object (chosen by ``rng``) as the module docstring says; the world is
    changed in place. Returns the object, its shift and yaw (degrees), or None when no
    object can be pushed anywhere."""
    tables = [n for n, k in zip(world.names, world.kind, strict=True) if k == "table"]
    objects = [n for n, k in zip(world.names, world.kind, strict=True)
               if k == "object" and world.active[world.index[n]] and not world.resting_on(n)]
    for name in rng.permutation(objects):
        name = str(name)
        start = world.poses[name]
        size = world.size[world.index[name]]
        for _ in range(TRIES):
            r, a = SHIFT * np.sqrt(rng.uniform()), rng.uniform(0.0, 2 * np.pi)
            yaw = rng.uniform(-YAW, YAW)
            c, s = np.cos(np.radians(yaw)), np.sin(np.radians(yaw))
            rz = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
            shift = np.array([r * np.cos(a), r * np.sin(a), 0.0])
            pose = Pose(start.position + shift, rz @ start.rotation)
            if world.overlaps(pose, size, {name}):
                continue
            if any(boxes_overlap(pose, size, hp, hs, margin=TOLERANCE) for hp, hs in hand):
                continue
            world.move(name, pose)
            sup = world.supports_under(name)
            if sup and _on_table(world, name, sup, tables):
                return name, (float(shift[0]), float(shift[1])), float(yaw)
            world.move(name, start)
    return None
