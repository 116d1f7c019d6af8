"""A U-TAMP plan turned into TAMP actions with real-valued parameters (paper, III-F).

Pick / Pick-space become ``moveF`` (free motion to the grasp, through the pre-grasp pose)
and ``grasp``; Place / Place-space become ``moveH`` (holding, through the pre-place pose)
and ``release``. The hand-object pose 1ξh comes from the grasp parts, the object-support
pose 2ξ1 from the placement parts, the hand's final pose from the kinematic chain. Object
poses are updated along the plan, so a second move of an object starts where the first
left it. ``clean`` and ``cook`` move nothing.

Each pick grips in the jaw order nearer the hand's home orientation (``jaw_order``): the
fingers as the plan names them, or swapped, which a parallel gripper cannot tell apart;
under the arm test, in the order the arm was found to make (``orders``).

Placing into a space: the paper's ``in``/``in`` placement aligns the object with the space;
here the object is also lowered onto the space's floor (centred in its footprint), since a
5 cm block cannot float in the middle of a 10 cm space. The pre-place pose for a space is
the pre-grasp pose of that final object pose (the hand arrives along its approach axis),
because the in/in offset 2p1 is zero and 3 × 0 gives no approach.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..domains import vocabulary as V
from ..geometry import (
    Pose,
    hand_pose_grasping,
    object_pose_placed,
    pre_grasp_pose,
    pre_place_pose,
    rotation_from_rpy,
)
from ..scene.model import Scene
from ..scene.robots import NO_ARM, arm_model


@dataclass(frozen=True)
class TampAction:
    kind: str                 # "moveF" | "grasp" | "moveH" | "release" | "process"
    step: int                 # index of the symbolic plan step it comes from
    obj: str
    support: str
    hand_start: Pose
    hand_end: Pose
    pre: Pose | None = None   # pre-grasp / pre-place pose the motion passes through
    via: tuple[Pose, ...] = ()  # every waypoint of the motion, start and end included
    object_pose: Pose | None = None  # the object's pose when the action ends
    grasp: tuple[str, str, str] | None = None
    placement: tuple[str, str] | None = None

    def to_json(self) -> dict:
        def pose(p):
            return None if p is None else {"position": p.position.tolist(),
                                           "rpy": list(p.rpy())}
        return {"kind": self.kind, "step": self.step, "object": self.obj,
                "support": self.support, "hand_start": pose(self.hand_start),
                "hand_end": pose(self.hand_end), "pre": pose(self.pre),
                "via": [pose(p) for p in self.via],
                "object_pose": pose(self.object_pose),
                "grasp": list(self.grasp) if self.grasp else None,
                "placement": list(self.placement) if self.placement else None}


def ready_hand(model: str) -> Pose:
    """Where arm ``model``'s ready pose holds utamp's hand, in the base's frame (its file in
    utamp/scene/robots/); the floating hand ("none") starts where the Panda's would."""
    m = arm_model("panda" if model == NO_ARM else model)
    # rounded at 1e-12 so that quarter turns are exact (cos(pi) leaves 1e-16 residues)
    return Pose(m.ready_hand, np.round(rotation_from_rpy(*m.ready_hand_rpy), 12) + 0.0)


# the Panda's: 31 cm in front of the base, 51 cm up, palm down
READY_HAND = ready_hand("panda")


def home_pose(scene: Scene) -> Pose:
    """Where the hand starts: where the arm's ready pose holds it, the base at the robot
    base turned to face the scene (``Scene.base_yaw``); with or without an arm, so plans
    and trajectories do not depend on whether pybullet is installed."""
    return (Pose(scene.robot_base, rotation_from_rpy(0.0, 0.0, scene.base_yaw))
            @ ready_hand(scene.robot.model))


SAFE_CLEARANCE = 0.1  # metres above the tallest box top for travelling between places


def motion_waypoints(start: Pose, retreat: Pose | None, pre: Pose, end: Pose,
                     height: float) -> tuple[Pose, ...]:
    """start -> retreat (the last pre-pose) -> up to ``height`` (if below it) -> over
    ``pre`` -> pre -> end. Orientation changes while travelling high; the approach keeps
    pre's."""
    first = retreat if retreat is not None else start
    # from above the travel height (the home pose) the hand travels down and across at
    # once: straight down first would bring it close over the base, where an arm cannot
    # hold it palm down (the Panda folds its elbow to the limit)
    # checked poses' rotations, finite positions: not checked again (the two checks a
    # step were 40% of plan_solution's time on hanoi:9, under cProfile)
    up1 = Pose._of_checked(np.array([first.position[0], first.position[1],
                                     max(float(height), float(first.position[2]))]),
                           first.rotation)
    up2 = Pose._of_checked(np.array([pre.position[0], pre.position[1], float(height)]),
                           pre.rotation)
    pts = [start] + ([retreat] if retreat is not None else []) + [up1, up2, pre, end]
    return tuple(pts)


def _args(step) -> tuple[str, tuple[str, ...]]:
    """A plan step, given as ``Step`` (name, args) or as IPC text, as (name, args)."""
    if isinstance(step, str):
        w = step.strip("()").split()
        return w[0], tuple(w[1:])
    return step[0], tuple(step[1])


def jaw_order(home: Pose, obj: Pose, grasp: tuple[str, str, str], size
              ) -> tuple[str, str, str]:
    """The grasp as the hand makes it: ``grasp`` or its mirror (palm, finger2, finger1),
    whichever holds the hand nearer its home orientation. A parallel gripper is the same
    turned half round its approach axis, and so are utamp's palm and fingers: both grip
    alike. The mirror nearer home keeps an arm's wrist on the side it starts on; for a
    grasp from the front it puts the wrist above the hand, not between the hand and the
    table (docs/arm.md). A tie keeps ``grasp``."""
    mirrored = mirror(grasp)

    def nearness(g) -> float:        # the trace grows as the angle between them shrinks
        return float(np.trace(home.rotation.T @ hand_pose_grasping(obj, g, size).rotation))

    return mirrored if nearness(mirrored) > nearness(grasp) + 1e-9 else grasp


def mirror(grasp: tuple[str, str, str]) -> tuple[str, str, str]:
    """(palm, finger 2, finger 1): the same parallel gripper turned half round its
    approach axis."""
    return grasp[0], grasp[2], grasp[1]


def in_space_pose(space: Pose, space_size: np.ndarray, size: np.ndarray) -> Pose:
    """An object aligned with a space, centred in its footprint, resting on its floor."""
    drop = (space_size[2] - size[2]) / 2.0
    # the space's pose lowered along its own z axis: space @ ((0, 0, -drop), I), the same
    # values, made from a checked pose's parts (the arm pass asks it some 60 times a table)
    return Pose._of_checked(space.position - drop * space.rotation[:, 2], space.rotation.copy())


def tamp_actions(scene: Scene, plan: list[str], hand: Pose | None = None,
                 retreat: Pose | None = None,
                 held: tuple[str, tuple[str, str, str]] | None = None,
                 as_named: bool = False, orders: dict | None = None,
                 ) -> tuple[list[TampAction], dict[str, Pose]]:
    """The TAMP actions of ``plan`` and the object poses at its end. The hand starts at
    ``hand`` (default: ``home_pose``), backing off through ``retreat`` first if given (when
    a plan continues from where another one left the hand), holding ``held`` (object,
    grasp sides) if given. ``as_named``: each grasp made in the finger order the arm test
    found for it (``orders``: per ``arm-pick`` fact, utamp.execution.reach; else as the
    plan names it), not in the jaw order nearer home."""
    cursor = TampCursor(scene, hand, retreat, held, as_named, orders)
    out = [a for k, step in enumerate(plan) for a in cursor.advance(k, step)]
    return out, cursor.object_poses()


class TampCursor:
    """Where a plan has left the world, the hand and the travel height, one step at a
    time: :func:`tamp_actions` runs it over a whole plan; a caller trying steps one by one
    (the agnostic baseline's refinement) copies it instead of starting again."""

    def __init__(self, scene: Scene, hand: Pose | None = None, retreat: Pose | None = None,
                 held: tuple[str, tuple[str, str, str]] | None = None,
                 as_named: bool = False, orders: dict | None = None):
        self.as_named = as_named
        self.orders = orders or {}
        boxes = {b.name: b for b in scene.boxes}
        self.objects = {n for n, b in boxes.items() if b.kind == "object"}
        self.world = {n: b.pose for n, b in boxes.items()}
        self.size = {n: b.size for n, b in boxes.items()}
        self.home = home_pose(scene)
        self.hand = self.home if hand is None else hand
        self.retreat, self.held = retreat, held
        height = max(float(b.pose.position[2] + np.abs(b.pose.rotation[2]) @ b.size / 2)
                     for b in boxes.values()) + SAFE_CLEARANCE
        self.height = height

    def copy(self) -> TampCursor:
        c = object.__new__(TampCursor)
        c.__dict__.update(self.__dict__, world=dict(self.world))
        return c

    def object_poses(self) -> dict[str, Pose]:
        return {n: p for n, p in self.world.items() if n in self.objects}

    def advance(self, k: int, step) -> list[TampAction]:
        """The TAMP actions of ``step`` (number ``k`` of its plan), from where the cursor
        is; the cursor moves on past it."""
        world, size, hand, retreat, held = (self.world, self.size, self.hand, self.retreat,
                                            self.held)
        name, a = _args(step)
        r = V.read_step(name, a)
        o1, o2, g, pl = r.obj, r.support, r.grasp, r.placement
        if not r.roles.primitives:        # settle: the goal is met where it stands
            return []
        if r.roles.picks:
            if not self.as_named:
                g = jaw_order(self.home, world[o1], g, size[o1])
            elif self.orders:
                g = self.orders.get(V.arm_pick(o1, o2, *pl, g[0], g[1]), g)
            end = hand_pose_grasping(world[o1], g, size[o1])
            pre = pre_grasp_pose(world[o1], g, size[o1])
            via = motion_waypoints(hand, retreat, pre, end, self.height)
            self.hand, self.held, self.retreat = end, (o1, g), pre
            return [TampAction("moveF", k, o1, o2, hand, end, pre, via, world[o1], g, pl),
                    TampAction("grasp", k, o1, o2, end, end, None, (), world[o1], g, pl)]
        if r.roles.places:
            if held is None or held[0] != o1:
                raise ValueError(f"step {k + 1} {step}: places {o1}, which is not held")
            g = held[1]
            if pl != V.IN_SPACE:
                target = object_pose_placed(world[o2], pl, size[o1], size[o2])
                pre = pre_place_pose(world[o2], pl, g, size[o1], size[o2])
            else:
                target = in_space_pose(world[o2], size[o2], size[o1])
                pre = pre_grasp_pose(target, g, size[o1])
            end = hand_pose_grasping(target, g, size[o1])
            via = motion_waypoints(hand, retreat, pre, end, self.height)
            world[o1] = target
            self.hand, self.held, self.retreat = end, None, pre
            # a stack built by the plan may rise above every box of the start: travel
            # above it from now on (a 10-block tower in blocks-world)
            top = float(target.position[2] + np.abs(target.rotation[2]) @ size[o1] / 2)
            self.height = max(self.height, top + SAFE_CLEARANCE)
            return [TampAction("moveH", k, o1, o2, hand, end, pre, via, target, g, pl),
                    TampAction("release", k, o1, o2, end, end, None, (), target, g, pl)]
        # clean, cook: a process on an object where it stands
        return [TampAction("process", k, o1, o2, hand, hand, None, (), world[o1])]
