"""The arm following utamp's hand: inverse kinematics at every sample of a motion, each
seeded from the one before, and the checks a real arm adds to the floating hand's.

- **reach**: a pose the plan fixes (grasp, pre-grasp, place, pre-place) or a sample of a
  motion that no configuration within the joint limits reproduces to 1 mm and 1 degree;
- **joint-limit**: the arm, following the hand continuously, runs a joint into its limit
  and can follow no further;
- **jump**: following would need the arm to change configuration between two samples (a
  joint turning more than ``JUMP`` between samples at most 4 mm apart);
- **arm-collision**: a link of the arm (the URDF's collision meshes, fingers excepted)
  enters the table, a support or an object by more than the simulator's tolerance;
- **gripper**: the object is wider across its finger parts than the gripper opens.

Collisions are queried wherever the motion since the last query may have moved some point
of the arm by ``ARM_RESOLUTION``: each link is rigid, so its points move at most as far as
its frame's origin plus the angle it turned times its radius (utamp.arm.kernels.
link_sweeps), plus the rail's travel. The Panda's checked links are at least 5.4 cm thick
(the narrowest width of their collision meshes, link 7's; tests/test_arm.py measures it),
so with 4 cm between queries and 1 mm of tolerance no solid thicker than a millimetre can
be passed through unseen: a part a thick and a solid w thick overlap by more than t at
some query whenever a + w - 2t >= s (utamp.geometry.motion).

With a rail (scene ``[robot] rail``), the base slides along the world's y between the
rail's bounds and stays level with the hand: at each sample its y is the hand's, clipped.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from scipy.spatial.transform import Rotation, Slerp

from ..geometry import Box, Pose
from ..geometry.motion import RESOLUTION, TOLERANCE, Trajectory
from ..scene.model import Scene
from . import kernels as K
from .robot import (
    ANGLE_TOL,
    ITERATIONS,
    POSITION_TOL,
    SOLVE_TOL,
    RobotArm,
    angle_between,
    fmt_length,
)

JUMP = 0.25              # radians between two samples at most 4 mm apart
ARM_RESOLUTION = 0.04    # metres any point of the arm may move between collision queries
TRACK_ITERATIONS = 30    # a sample starts next to its answer: a few iterations suffice
TRACK_STRIDE = 5         # solved every 5th sample (2 cm), the others checked in between
CHECK_TOL = POSITION_TOL / 2   # ... and solved too where they miss by half a millimetre
DESCENT_SEEDS = 40       # random seeds for the configurations at a motion's end ...
DESCENT_CANDIDATES = 4   # ... and how many distinct ones the descent is tried from
MAX_CANDIDATES = 9       # the plan's path and up to 8 detours
DETOUR_RISE = 0.15       # metres above the travel height for the detour through the top
PAD_REACH = 0.02         # the grasp target lies 2 cm past the hand frame's origin


@dataclass(frozen=True)
class ArmFailure:
    check: str                      # "reach" | "joint-limit" | "jump" | "arm-collision" |
    #                                 "gripper"
    sample: int | None              # index into the motion's samples, when in a motion
    detail: str
    objects: tuple[str, ...] = ()


@dataclass(frozen=True)
class JointPath:
    """The arm's configurations along one motion: joint angles and the base's position
    (it moves only on a rail) at each sample time in [0, 1]."""

    times: np.ndarray       # (K,)
    q: np.ndarray           # (K, 7) radians
    base: np.ndarray        # (K, 3) metres

    def to_json(self) -> dict:
        return {"t": self.times.tolist(), "q": self.q.tolist(),
                "base_position": self.base.tolist()}


@dataclass(frozen=True)
class ArmMotion:
    """A motion as the arm makes it: the hand's trajectory (what the simulator checks),
    the joint path that makes it, and the first sample the arm cannot make, if any (the
    trajectory then stops before it)."""

    trajectory: Trajectory
    path: JointPath
    failure: ArmFailure | None
    route: str = "plan"     # "plan": the plan's path; "joint" or "joint, high": a detour
    others: str = ""        # when it fails: how the first detour tried failed too


def _line(waypoints, resolution: float, reach: float) -> tuple[np.ndarray, np.ndarray]:
    """Straight lines through ``waypoints`` (orientation spherical-linear between
    them), sampled at most ``resolution`` apart, each waypoint once."""
    P, R = [waypoints[0].position], [waypoints[0].rotation]
    for a, b in zip(waypoints[:-1], waypoints[1:], strict=True):
        ang = angle_between(a.rotation, b.rotation)
        n = max(1, int(np.ceil(max(np.linalg.norm(b.position - a.position),
                                   ang * reach) / resolution)))
        if np.linalg.norm(b.position - a.position) < 1e-12 and ang < 1e-12:
            continue
        s = np.arange(1, n + 1) / n
        P.append(a.position + s[:, None] * (b.position - a.position))
        if ang < 1e-12:                              # most lines keep the orientation
            R.append(np.broadcast_to(b.rotation, (n, 3, 3)))
        else:
            rots = Slerp([0.0, 1.0], Rotation.from_matrix(np.stack([a.rotation,
                                                                    b.rotation])))
            R.append(rots(s).as_matrix())
    return np.vstack([p.reshape(-1, 3) for p in P]), np.concatenate(
        [r.reshape(-1, 3, 3) for r in R])


class Arm:
    """One arm at the scene's robot base, with its configuration carried from motion to
    motion, and (given the simulator's solids) the collision world beside it."""

    def __init__(self, scene: Scene, solids: list[tuple[Box, str]] | None = None):
        self.scene = scene
        self.rail = scene.robot.rail
        self.panda = RobotArm.shared(scene.robot_base, scene.base_yaw, scene.robot.model)
        self.fixed_base = scene.robot_base.copy()
        self.obstacles = None
        if solids is not None:
            from .obstacles import Obstacles
            self.obstacles = Obstacles(self.panda, solids)
        self.q: np.ndarray | None = None
        self._synced: dict[str, Pose] = {}      # the pose each box was last put at
        self.ik_s = 0.0
        self.samples = 0
        self.queries = 0
        self.collision_s = 0.0
        self.detours = 0

    def close(self) -> None:
        """The boxes taken out and the Panda given back for the next execution."""
        if self.obstacles is not None:
            self.obstacles.remove()
        self.panda.release()

    # -- the base ------------------------------------------------------------------------

    def bases(self, positions: np.ndarray) -> np.ndarray:
        """The base's position for hand positions (K, 3)."""
        out = np.repeat(self.fixed_base[None], len(positions), axis=0)
        if self.rail is not None:
            out[:, 1] = np.clip(positions[:, 1], *self.rail)
        return out

    def _goals(self, positions: np.ndarray, rotations: np.ndarray, bases: np.ndarray
               ) -> np.ndarray:
        """Grasp-target goals (K, 4, 4) in each sample's base frame."""
        Rb = self.panda.base.rotation
        off = self.panda.hand_to_target.position
        tgt = positions + rotations @ off
        G = np.zeros((len(positions), 4, 4))
        G[:, :3, :3] = Rb.T @ rotations
        G[:, :3, 3] = (tgt - bases) @ Rb
        G[:, 3, 3] = 1.0
        return G

    def _at(self, base: np.ndarray) -> None:
        if self.rail is not None:
            self.panda.move_base(base)

    # -- poses ---------------------------------------------------------------------------

    def _reach(self, label: str, hand: Pose, seed: np.ndarray | None):
        """IK with restarts for ``hand``, the base where it stands for it: the result,
        and the failure naming ``label`` when it is not reached."""
        t0 = time.perf_counter()
        self._at(self.bases(hand.position[None])[0])
        res = self.panda.ik(hand, seed)
        self.ik_s += time.perf_counter() - t0
        return res, None if res.reached else ArmFailure("reach", None,
                                                       f"{label} {res.reason}")

    def check_pose(self, label: str, hand: Pose) -> ArmFailure | None:
        """Can the arm put the hand at ``hand`` at all (restarts, no continuity)?"""
        return self._reach(label, hand, self.q)[1]

    def start(self, hand: Pose) -> ArmFailure | None:
        """The configuration the arm starts in: the IK of the hand's first pose."""
        res, failure = self._reach("the start pose", hand, None)
        self.q = res.q
        return failure

    def gripper(self, width: float, obj: str) -> ArmFailure | None:
        if width <= 2 * self.panda.finger_travel + 1e-9:
            return None
        opens = fmt_length(2 * self.panda.finger_travel)
        return ArmFailure("gripper", None, f"{obj} is {fmt_length(width)} across its "
                          f"finger parts; the gripper opens to {opens}",
                          (obj,))

    # -- motions -------------------------------------------------------------------------

    def plan_motion(self, via: tuple[Pose, ...], reach: float,
                    resolution: float = RESOLUTION,
                    clash: Callable[[ArmMotion], ArmFailure | None] | None = None
                    ) -> ArmMotion:
        """The arm's motion through a TAMP motion's waypoints (utamp.execution.tamp:
        start, [retreat], up, over, pre, end), tried in turn until one is made without a
        failure and without ``clash`` (the simulator's collision checks of the hand, the
        held object and the links along a candidate):

        1. the plan's own path: the arm follows the hand along the straight lines;
        2. detours: it follows the rise and the descent (where the hand's orientation is
           fixed) and travels in joint space between the configuration above the start
           and one above the pre-pose from which the descent can be followed (the
           configurations at the end tried by their distance from the joint limits),
           directly or through a configuration holding the hand higher.

        The hand's path then differs from the plan's while travelling; the trajectory
        returned is the one the arm makes. When every candidate fails, the plan's own
        path is returned with its failure, and the first detour's in ``others``.
        ``reach``: how far the moving parts extend from the hand frame; samples are
        ``resolution`` apart for any point of them."""
        t0 = time.perf_counter()
        first: ArmMotion | None = None
        tried = 0
        try:
            for m in self._candidates(tuple(via), reach, resolution):
                tried += 1
                if m.failure is None and clash is not None:
                    c0 = time.perf_counter()
                    hit = clash(m)
                    t0 += time.perf_counter() - c0       # counted as collision time
                    if hit is not None:
                        m = ArmMotion(m.trajectory, m.path, hit, m.route)
                if m.failure is None:
                    if m.route != "plan":
                        self.detours += 1
                    self.samples += len(m.path.q)
                    return m
                if first is None:
                    first = m
                elif not first.others:
                    first = ArmMotion(first.trajectory, first.path, first.failure,
                                      first.route, f"{m.failure.check}: {m.failure.detail}")
                if tried >= MAX_CANDIDATES:
                    break
            assert first is not None
            self.samples += len(first.path.q)
            return first
        finally:
            self.ik_s += time.perf_counter() - t0

    def _candidates(self, via, reach, resolution):
        """The plan's own path, then the detours (see :meth:`plan_motion`)."""
        assert self.q is not None, "start() first"
        P, R = _line(via, resolution, reach)
        Q, f = self._track(P, R, self.q)
        yield self._motion([(P[:len(Q)], R[:len(Q)], Q)], f, reach)
        if len(via) < 5:
            return
        rise, descend = via[:-3], via[-3:]
        P1, R1 = _line(rise, resolution, reach)
        Q1, f1 = self._track(P1, R1, self.q)
        if f1 is not None:
            return
        P3, R3 = _line(descend, resolution, reach)
        high = Pose(np.array([*(P1[-1][:2] + P3[0][:2]) / 2.0,
                              max(P1[-1][2], P3[0][2]) + DETOUR_RISE]), R1[-1])
        for Q3 in self._descents(P3, R3):
            direct = self._travel(Q1[-1], Q3[0], P1[-1], P3[0], reach, resolution)
            yield self._motion([(P1, R1, Q1), direct, (P3, R3, Q3)], None, reach, "joint")
            self._at(self.bases(high.position[None])[0])
            mid = self.panda.ik(high, Q1[-1])
            if mid.reached:
                up = self._travel(Q1[-1], mid.q, P1[-1], high.position, reach, resolution,
                                  last=True)
                down = self._travel(mid.q, Q3[0], high.position, P3[0], reach, resolution)
                yield self._motion([(P1, R1, Q1), up, down, (P3, R3, Q3)], None, reach,
                                   "joint, high")

    def _descents(self, P, R):
        """Descents (over the pre-pose, the pre-pose, the end) the arm can follow, found
        backwards from IK solutions at the end, those farthest from a joint limit first."""
        c = self.panda.chain
        end = Pose(P[-1], R[-1])
        self._at(self.bases(P[-1:])[0])
        goal = self.panda.local_goal(end)
        rng = np.random.default_rng(1)
        found: list[np.ndarray] = []
        for s in [self.panda.rest] + [rng.uniform(c.lower, c.upper) for _ in range(DESCENT_SEEDS)]:
            q, pe, ae = K.solve(c.origins, c.axes, c.tip, c.lower, c.upper, goal, s,
                                ITERATIONS, SOLVE_TOL)
            if pe <= POSITION_TOL and ae <= ANGLE_TOL and not any(
                    np.abs(q - g).max() < 1e-2 for g in found):
                found.append(q)
        found.sort(key=lambda q: -float(np.min(np.minimum(q - c.lower, c.upper - q))))
        for q_end in found[:DESCENT_CANDIDATES]:
            Q, f = self._track(P[::-1], R[::-1], q_end)
            if f is None:
                yield Q[::-1].copy()

    def _track(self, P, R, q0) -> tuple[np.ndarray, ArmFailure | None]:
        """Follow hand poses (K, 3), (K, 3, 3) from ``q0``: the configurations up to the
        first that fails, and why it fails."""
        c = self.panda.chain
        bases = self.bases(P)
        goals = self._goals(P, R, bases)
        Q, pe, ae = K.track(c.origins, c.axes, c.tip, c.lower, c.upper, goals, q0,
                            TRACK_ITERATIONS, SOLVE_TOL, TRACK_STRIDE, CHECK_TOL, ANGLE_TOL)
        steps = np.abs(np.diff(np.vstack([q0[None], Q]), axis=0)).max(axis=1)
        bad = np.flatnonzero((pe > POSITION_TOL) | (ae > ANGLE_TOL) | (steps > JUMP))
        if not len(bad):
            return Q, None
        k = int(bad[0])
        return Q[:k], self._explain(k, Q, pe, ae, steps, P, R, q0)

    def _travel(self, qa, qb, pa, pb, reach, resolution, last: bool = False):
        """Joint-space interpolation from ``qa`` (above the start) to ``qb`` (above the
        pre-pose), in steps no point of the moving parts takes longer than
        ``resolution``; the base slides between its two places on a rail."""
        c = self.panda.chain
        ends = np.stack([qa, qb])
        # the hand and what it holds ride on the last link: its radius grows to cover them
        radii = self.panda.radii.copy()
        radii[-1] = max(radii[-1], self.panda.tool_offset + reach + PAD_REACH)
        bound = float(K.link_sweeps(c.origins, c.axes, c.tip, ends, radii)[1])
        ba, bb = self.bases(np.stack([pa, pb]))
        bound += float(np.linalg.norm(bb - ba))
        n = max(2, int(np.ceil(bound / resolution)) + 1)
        s = np.linspace(0.0, 1.0, n)[1:None if last else -1, None]
        Q = qa + s * (qb - qa)
        B = ba + s * (bb - ba)
        T = K.tool_poses(c.origins, c.axes, c.tip, Q)
        Rb, inv = self.panda.base.rotation, self.panda.hand_to_target.inverse()
        R = Rb @ T[:, :3, :3] @ inv.rotation
        P = B + (T[:, :3, 3] @ Rb.T) + R @ inv.position
        return P, R, Q, B

    def _motion(self, parts, failure, reach, route: str = "plan") -> ArmMotion:
        """Segments (positions, rotations, configurations[, bases]) joined into the
        hand's trajectory and the arm's joint path; times by the hand's path length."""
        P = np.concatenate([p[0][:len(p[2])] for p in parts])
        R = np.concatenate([p[1][:len(p[2])] for p in parts])
        Q = np.concatenate([p[2] for p in parts])
        B = np.concatenate([p[3] if len(p) > 3 else self.bases(p[0][:len(p[2])])
                            for p in parts])
        if len(P) > 1:
            d = np.linalg.norm(np.diff(P, axis=0), axis=1) + 1e-9
            t = np.concatenate([[0.0], np.cumsum(d)]) / d.sum()
        else:
            t = np.zeros(len(P))
        if failure is not None and failure.sample is not None:
            failure = ArmFailure(failure.check, min(failure.sample, max(len(P) - 1, 0)),
                                 failure.detail, failure.objects)
        return ArmMotion(Trajectory(t, P, R), JointPath(t, Q, B), failure, route)

    def commit(self, motion: ArmMotion) -> None:
        """The arm is now where ``motion`` ends."""
        if len(motion.path.q):
            self.q = motion.path.q[-1].copy()

    def _explain(self, k, Q, pe, ae, steps, positions, rotations, q0) -> ArmFailure:
        q = Q[k]
        prev = Q[k - 1] if k else q0
        if steps[k] > JUMP and pe[k] <= POSITION_TOL and ae[k] <= ANGLE_TOL:
            j = int(np.argmax(np.abs(q - prev)))
            return ArmFailure("jump", k, f"the arm changes configuration between "
                              f"two samples: {self.panda.chain.names[j]} turns "
                              f"{np.rad2deg(steps[k]):.0f} deg")
        hand = Pose(positions[k], rotations[k])
        self._at(self.bases(positions[k:k + 1])[0])
        lim = self.panda.at_limits(q)
        elsewhere = self.panda.ik(hand, q)      # restarts: is the pose reachable at all?
        short = f"{fmt_length(pe[k])} and {np.rad2deg(ae[k]):.0f} deg short of the pose"
        if lim:
            more = ("; another configuration reaches it, but not continuously"
                    if elsewhere.reached else "")
            return ArmFailure("joint-limit", k, f"following the hand runs "
                              f"{' and '.join(lim)} into {'its' if len(lim) == 1 else 'their'} "
                              f"limit{'s' if len(lim) > 1 else ''}, {short}{more}")
        if elsewhere.reached:
            return ArmFailure("jump", k, f"the arm cannot follow the hand "
                              f"continuously ({short}); another configuration reaches it")
        return ArmFailure("reach", k, f"the motion's pose is {elsewhere.reason}")

    def check_links(self, motion: ArmMotion, opening: float | None, upto: int
                    ) -> ArmFailure | None:
        """Collisions of the arm's links along ``motion`` up to sample ``upto``."""
        if self.obstacles is None or upto <= 0:
            return None
        t0 = time.perf_counter()
        c = self.panda.chain
        Q, B = motion.path.q[:upto], motion.path.base[:upto]
        sweep = K.link_sweeps(c.origins, c.axes, c.tip, Q, self.panda.radii)
        sweep[1:] += np.linalg.norm(np.diff(B, axis=0), axis=1)
        try:
            hit = self._collisions(Q, B, sweep, opening, motion.path.times)
        finally:
            self.collision_s += time.perf_counter() - t0
        return None if hit is None else hit[0]

    def _collisions(self, Q, bases, sweep, opening, times
                    ) -> tuple[ArmFailure, int] | None:
        ob = self.obstacles
        if ob is None or not len(Q):
            return None
        acc = np.inf                       # query the first sample, then by travel
        last = len(Q) - 1
        for k in range(len(Q)):
            acc += sweep[k]
            if acc < ARM_RESOLUTION and k != last:
                continue
            acc = 0.0
            self._at(bases[k])
            self.panda.set_q(Q[k], opening)
            self.queries += 1
            hit = ob.deepest(TOLERANCE)
            if hit is not None:
                return ArmFailure("arm-collision", k, f"the arm's {hit.link} enters "
                                  f"{hit.other} by {hit.depth * 1000:.1f} mm at "
                                  f"t={times[k]:.3f}", (hit.link, hit.other)), k
        return None

    def stats(self) -> dict:
        return {"model": self.scene.robot.model, "skipped": None,
                "rail": list(self.rail) if self.rail else None, "ik_s": self.ik_s,
                "collision_s": self.collision_s, "samples": self.samples,
                "collision_queries": self.queries, "detours": self.detours}

    def sync(self, poses: dict[str, Pose], active: dict[str, bool]) -> None:
        """Objects where the simulator's world has them; a held one out of the way."""
        ob = self.obstacles
        if ob is None:
            return
        for name, pose in poses.items():
            if name in ob.bodies:
                if self._synced.get(name) is not pose:      # poses are never changed
                    ob.move(name, pose.position, pose.rotation)  # in place, only replaced
                    self._synced[name] = pose
                ob.enable(name, active.get(name, True))
