"""The simulator's checks, one per TAMP primitive, over the world execution changes.

A new check is one method of :class:`Checks` and one entry in :data:`CHECKS`, named by
:data:`utamp.domains.vocabulary.PRIMITIVE_CHECKS` for the primitive that calls for it.
``utamp.sim.world`` says what a collision is.
"""

from __future__ import annotations

from collections import Counter

import numpy as np

from ..domains import vocabulary as V
from ..geometry import Box, Pose
from ..geometry.motion import densify
from ..geometry.parts import axis, centroid, normal
from ..scene.model import Scene
from ..search.plan import Step
from .hand import hand_parts
from .report import Failure, Frame
from .walls import container_walls
from .world import TOLERANCE, World, box_corners

__all__ = ["CHECKS", "Checks", "solids_of"]


def solids_of(scene: Scene) -> list[tuple[Box, str]]:
    """What the hand can bump into, with kinds: objects, supports, tables, and the walls
    of solid containers."""
    out = [(i.box(), i.kind) for i in scene.items if i.kind != "space"]
    for s in scene.of_kind("space"):
        if "solid" in s.tags:
            base = np.array(scene.robot_base, float)
            if scene.robot.rail is not None:      # the place on the rail level with it
                base[1] = float(np.clip(s.pose.position[1], *scene.robot.rail))
            out += [(b, "wall") for b in container_walls(s, base)]
    return out


class Checks:
    """The world as execution leaves it, and one check per TAMP primitive.

    Each check has the signature ``check(i, action, trajectory, hand) -> (failure or None,
    hand)``; :data:`CHECKS` maps the check names of
    :data:`utamp.domains.vocabulary.PRIMITIVE_CHECKS` to them.
    """

    def __init__(self, scene: Scene, resolution: float, record: bool, arm: bool = True):
        self.scene = scene
        self.spaces = [i.box() for i in scene.items if i.kind == "space"]
        self.world = World(solids_of(scene), self.spaces)
        self._regions(scene)
        self.resolution, self.record = resolution, record
        self.samples = 0
        self.checks: Counter = Counter()
        self.frames: list[Frame] = []
        self.snapshot = self._snapshot()
        self.facts: set[str] = set()        # what perception cannot see: cleaned, cooked
        self.held: tuple[str, Pose] | None = None   # object and its pose in the hand frame
        # the last grasp and the size it opened the fingers to (they stay so after release)
        self.opening: tuple[tuple[str, str, str] | None, np.ndarray] = (None, np.full(3, 0.08))
        self.plan_no = 0
        self.plan: list[Step] = []
        self.steps: list[str] = []          # the plan in paper notation, for messages
        self.arm, self.arm_skipped = _arm_for(scene, solids_of(scene)) if arm else \
            (None, "not asked for (--no-arm)")
        self.joint_paths: list[tuple[int, int, object]] = []   # (plan, action, JointPath)

    def start_plan(self, number: int, plan: list[Step]) -> None:
        """Messages from now on name steps of ``plan`` (number ``number``)."""
        self.plan_no, self.plan = number, list(plan)
        self.steps = [V.paper_notation(s.name, s.args) for s in plan]

    def _regions(self, scene: Scene) -> None:
        """The tabletop parts: regions of the tables, named supports but not solids."""
        items = {i.name for i in scene.items}
        self.regions = {b.name: b for b in scene.boxes if b.name not in items}

    def _snapshot(self) -> dict[str, Pose]:
        w = self.world
        return {n: w.poses[n] for n in w.names if w.kind[w.index[n]] == "object"
                and w.active[w.index[n]]}

    def fail(self, i: int, a, check: str, objs, t, detail: str) -> Failure:
        step = self.steps[a.step] if a is not None and a.step < len(self.steps) else "start"
        return Failure(i, step, check, tuple(objs), t, detail, self.plan_no)

    # -- actions ------------------------------------------------------------------------

    def motion(self, i: int, a, traj, hand: Pose) -> tuple[Failure | None, Pose]:
        self.checks["motion"] += 1
        if not Pose(traj.positions[0], traj.rotations[0]).isclose(hand, atol=1e-6):
            return self.fail(i, a, "motion", [], 0.0, "the motion does not start where "
                             "the hand is"), hand
        w = self.world
        size = w.size[w.index[a.obj]] if a.obj in w.index else np.full(3, 0.08)
        grasp = self.opening[0] if self.held else a.grasp
        if self.held is None and grasp is not None:
            # an empty hand keeps the fingers as wide as the last release left them, and
            # opens them to the next object's width before it sets off: never narrower
            # than what it let go of (a smaller object next to a larger one, Hanoi); they
            # reach no deeper than they did at the release nor than they will when they
            # close (hand_parts: the fingers reach at most the object's depth): they
            # leave a short box on a stack without entering the box below it, and come
            # down on one without entering the table
            last, opened = self.opening
            k, d = axis(grasp[1]), axis(grasp[0])
            size = size.copy()
            size[k] = max(size[k], float(opened[axis(last[1])]) if last else float(opened[k]))
            if last:
                size[d] = min(size[d], float(opened[axis(last[0])]))
        parts = hand_parts(grasp, size)
        offsets = [(p.offset, p.size, f"hand {p.name}") for p in parts]
        if self.held is not None:
            offsets.append((self.held[1], size, self.held[0]))
        reach = max(float(np.abs(o.position).sum() + np.linalg.norm(s) / 2)
                    for o, s, _ in offsets)
        sizes = np.stack([s for _, s, _ in offsets])
        if self.arm is not None:      # the motion as the arm makes it (utamp.arm.follow)
            return self._arm_move(i, a, hand, offsets, sizes, reach, grasp, size)
        d = densify(traj, reach, self.resolution)
        P, R, hit = self._hand_hit(d, offsets, sizes)
        n = hit.sample + 1 if hit else len(d.times)
        self._count(i, d, P, R, n, len(offsets), grasp)
        if hit:
            return self.fail(i, a, "collision", [offsets[hit.part][2], hit.other],
                             float(d.times[hit.sample]), self._hit_text(hit, offsets)), hand
        return None, d.pose(len(d.times) - 1)

    def _hand_hit(self, d, offsets, sizes):
        """Every moving part's pose at every sample of ``d`` (K, parts, ...) and the
        first collision of one of them."""
        off_r = np.stack([o.rotation for o, _, _ in offsets])
        off_p = np.stack([o.position for o, _, _ in offsets])
        R = d.rotations[:, None] @ off_r[None]
        P = d.positions[:, None, :] + (d.rotations[:, None] @ off_p[None, :, :, None])[..., 0]
        hit = self.world.first_hit(P, R, sizes) if len(d.times) else None
        return P, R, hit

    def _hit_text(self, hit, offsets) -> str:
        who = offsets[hit.part][2]
        return (f"{'the held ' if self.held and who == self.held[0] else 'the '}"
                f"{who} enters {hit.other} by {hit.depth * 1000:.1f} mm")

    def _count(self, i, d, P, R, n, parts, grasp, path=None) -> None:
        self.samples += n
        self.checks["collision"] += n * parts
        if self.record:
            for k in range(n):
                held = None
                if self.held is not None:
                    held = (self.held[0], Pose(P[k, -1], R[k, -1]))
                arm = (path.q[k], path.base[k]) if path is not None and k < len(path.q) \
                    else (None, None)
                self.frames.append(Frame(self.plan_no, i, d.pose(k), grasp, held,
                                         self.snapshot, *arm))

    def _arm_move(self, i, a, hand, offsets, sizes, reach, grasp, size):
        """A motion made by the arm: the first route whose hand, held object and links
        collide with nothing (utamp.arm.follow.plan_motion), checked like the floating
        hand's along the path the arm makes; when none is found, a fixed pose out of reach
        is reported as such."""
        from ..arm.follow import ArmFailure
        f = self._arm_gripper(i, a)
        if f is not None:
            return f, hand
        opening = None if grasp is None else float(np.asarray(size)[axis(grasp[1])])

        def clash(m):
            _, _, hit = self._hand_hit(m.trajectory, offsets, sizes)
            n = hit.sample + 1 if hit else len(m.trajectory.times)
            link = self.arm.check_links(m, opening, n)
            if link is not None:
                return link
            if hit:
                return ArmFailure("collision", hit.sample, self._hit_text(hit, offsets),
                                  (offsets[hit.part][2], hit.other))
            return None

        moved = self.arm.plan_motion(a.via, reach, self.resolution, clash)
        d = moved.trajectory
        P, R = (self._hand_hit(d, offsets, sizes)[:2] if self.record else (None, None))
        self.joint_paths.append((self.plan_no, i, moved.path))
        f = moved.failure
        n = len(d.times) if f is None else (f.sample or 0) + 1
        self._count(i, d, P, R, n, len(offsets), grasp, moved.path)
        self.checks["arm"] += n
        self.checks["reach"] += 2
        if f is not None:
            # a fixed pose out of reach says so (the motion's end, before it ran)
            fixed = self._arm_fixed_poses(i, a)
            if fixed is not None:
                return fixed, hand
            more = f" (a detour in joint space failed too: {moved.others})" \
                if moved.others else ""
            return self.fail(i, a, f.check, f.objects or [a.obj],
                             float(d.times[n - 1]) if len(d.times) else None,
                             f.detail + more), hand
        self.arm.commit(moved)
        return None, d.pose(len(d.times) - 1)

    def _arm_gripper(self, i: int, a) -> Failure | None:
        """Before a motion: the boxes where the world has them, and for a grasp, the
        gripper opening wide enough."""
        arm, w = self.arm, self.world
        arm.sync(w.poses, {m: bool(w.active[w.index[m]]) for m in w.names})
        if a.kind == "moveF" and a.grasp is not None and a.obj in w.index:
            g = arm.gripper(float(w.size[w.index[a.obj]][axis(a.grasp[1])]), a.obj)
            if g is not None:
                return self.fail(i, a, g.check, g.objects, None, g.detail)
        return None

    def _arm_fixed_poses(self, i: int, a) -> Failure | None:
        """After a motion failed: whether its fixed poses (pre-grasp and grasp, or
        pre-place and place) are within reach at all, so the report names the pose rather
        than the sample where following it stopped. A motion that succeeds passed through
        both."""
        labels = ("pre-grasp", "grasp") if a.kind == "moveF" else ("pre-place", "place")
        for label, pose in zip(labels, (a.pre, a.hand_end), strict=True):
            if pose is None:
                continue
            f = self.arm.check_pose(label, pose)
            if f is not None:
                return self.fail(i, a, f.check, [a.obj], None, f.detail)
        return None

    def grasp(self, i: int, a, traj, hand: Pose) -> tuple[Failure | None, Pose]:
        return self._grasp(i, a, hand), hand

    def _grasp(self, i: int, a, hand: Pose) -> Failure | None:
        w = self.world
        self.checks["grasp"] += 1
        if self.held is not None:
            return self.fail(i, a, "grasp", [a.obj, self.held[0]], None,
                             f"the hand already holds {self.held[0]}")
        if a.obj not in w.index or w.kind[w.index[a.obj]] != "object":
            return self.fail(i, a, "grasp", [a.obj], None, f"{a.obj} is not an object")
        size = w.size[w.index[a.obj]]
        msg = _contact_problem(hand, a.grasp, a.obj, w.poses[a.obj], size)
        if msg:
            return self.fail(i, a, "grasp", [a.obj], None, msg)
        above = w.resting_on(a.obj)
        w.set_active(a.obj, False)
        self.held = (a.obj, hand.inverse() @ w.poses[a.obj])
        self.opening = (a.grasp, size)
        self.snapshot = self._snapshot()
        for o in above:
            self.checks["support"] += 1
            if not w.supports_under(o):
                return self.fail(i, a, "fall", [o, a.obj], None, f"{o} loses its support "
                                 f"when {a.obj} is picked up, and falls")
        return None

    def placement(self, i: int, a, traj, hand: Pose) -> tuple[Failure | None, Pose]:
        return self._release(i, a, hand), hand

    def _release(self, i: int, a, hand: Pose) -> Failure | None:
        w = self.world
        self.checks["placement"] += 1
        if self.held is None or self.held[0] != a.obj:
            return self.fail(i, a, "placement", [a.obj], None, f"{a.obj} is not held")
        name, size = a.obj, w.size[w.index[a.obj]]
        pose = hand @ self.held[1]
        others = w.overlaps(pose, size, {name})
        if others:
            return self.fail(i, a, "placement", [name, *others], None,
                             f"{name} would overlap {', '.join(others)}")
        msg = self._on_named_support(name, pose, size, a.support)
        if msg:
            return self.fail(i, a, "placement", [name, a.support], None, msg)
        w.move(name, pose)
        w.set_active(name, True)
        self.checks["support"] += 1
        if not w.supports_under(name):
            return self.fail(i, a, "fall", [name], None, f"nothing holds {name} up where it "
                             "is released, and it falls")
        self.held = None
        self.snapshot = self._snapshot()
        return None

    def _on_named_support(self, name: str, pose: Pose, size, support: str) -> str | None:
        w = self.world
        space = next((s for s in self.spaces if s.name == support), None)
        if space is not None:
            return None if space.contains(pose.position) else \
                f"{name}'s centre is not inside {support}"
        if support in w.index:
            top, sup_pose, sup_size = w.top(support), w.poses[support], \
                w.size[w.index[support]]
        elif support in self.regions:
            r = self.regions[support]
            sup_pose, sup_size = r.pose, r.size
            top = float(box_corners(r.pose.position, r.pose.rotation, r.size)[:, 2].max())
        else:
            return f"{support} is not in the scene"
        bottom = float(box_corners(pose.position, pose.rotation, np.asarray(size))[:, 2].min())
        if abs(bottom - top) > TOLERANCE:
            return f"{name}'s bottom is {bottom - top:+.3f} m off {support}'s top face"
        # over the support's upward face: the centre in the support's frame, along the
        # two axes that lie level (a support on its side has its own z level)
        local = sup_pose.inverse().apply(pose.position)
        up = int(np.argmax(np.abs(sup_pose.rotation.T @ np.array([0.0, 0.0, 1.0]))))
        level = [j for j in range(3) if j != up]
        if np.any(np.abs(local[level]) > np.asarray(sup_size)[level] / 2 + 1e-9):
            return f"{name}'s centre of mass is not over {support}"
        return None

    def process(self, i: int, a, traj, hand: Pose) -> tuple[Failure | None, Pose]:
        """The object must be on or in the appliance; the step's effects on what
        perception cannot see are those utamp.pddl gives the action."""
        self.checks["process"] += 1
        step = self.plan[a.step]  # the plan step, not the action made from it, is checked
        r = V.read_step(step.name, step.args)
        obj, where = r.obj, r.support
        w = self.world
        inside = any(s.name == where and s.contains(w.poses[obj].position)
                     for s in self.spaces)
        if not inside and where not in w.supports_under(obj):
            return self.fail(i, a, "process", [obj, where], None,
                             f"{obj} is neither in nor on {where}"), hand
        adds, dels = V.effects(step.name, step.args)
        for f in dels:
            if f.pred not in V.PERCEIVED:
                self.facts.discard(str(f))
        for f in adds:
            if f.pred not in V.PERCEIVED:
                self.facts.add(str(f))
        return None, hand


def _arm_for(scene: Scene, solids) -> tuple[object | None, str | None]:
    """The scene's arm, or None and why its checks are skipped."""
    if scene.robot.model == "none":
        return None, "the scene has no arm ([robot] model = \"none\")"
    from ..arm import available
    why = available()
    if why is not None:
        return None, f"pybullet is not installed: {why}"
    from ..arm.follow import Arm
    return Arm(scene, solids), None


# each hand part's contact face, as (part index, axis, sign) in the part's frame
_CONTACT_FACES = ((0, 2, 1.0), (1, 1, 1.0), (2, 1, -1.0))   # palm +z, finger1 +y, finger2 -y


def _contact_problem(hand: Pose, grasp: tuple[str, str, str], name: str, obj: Pose,
                     size: np.ndarray) -> str | None:
    """Why the hand does not hold ``name`` by ``grasp`` (None when it does): the palm's
    front face must lie on the object's palm-part face and each finger's inner face on its
    finger part's face, facing it, within TOLERANCE, and inside the face. Independent of
    ``grasp_pose``: only the box's faces and the hand's boxes are used."""
    parts = hand_parts(grasp, size)
    for (k, ax, sign), face in zip(_CONTACT_FACES, grasp, strict=True):
        part = parts[k]
        hp = hand @ part.offset
        n_h = sign * hp.rotation[:, ax]
        c_h = hp.position + n_h * part.size[ax] / 2.0
        n_o = obj.rotation @ normal(face)
        c_o = obj.apply(centroid(face, size))
        if float(n_h @ n_o) > -1.0 + 1e-6:
            return f"the {part.name} does not face {name}'s {face} face"
        gap = float((c_h - c_o) @ n_o)
        if abs(gap) > TOLERANCE:
            where = "short of" if gap > 0 else "inside"
            return f"the {part.name} is {abs(gap) * 1000:.1f} mm {where} {name}'s {face} face"
        local = np.abs(obj.rotation.T @ (c_h - c_o))
        local[axis(face)] = 0.0
        if np.any(local > size / 2.0 + 1e-9):
            return f"the {part.name} is beside {name}'s {face} face, not on it"
    return None


# check name (utamp.domains.vocabulary.PRIMITIVE_CHECKS) -> the check
CHECKS = {"motion": Checks.motion, "grasp": Checks.grasp, "placement": Checks.placement,
          "process": Checks.process}
