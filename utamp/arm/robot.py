"""An arm of ``utamp/scene/robots/`` in a headless pybullet world, and inverse kinematics
for utamp's hand frame.

Our hand frame (docs/geometry.md): origin at the centre of the palm's contact face,
approach (palm to object) +z, finger 1 on -y, finger 2 on +y. The arm's tool link (the
Panda's ``panda_grasptarget``) has the same axes, its origin ``tool_offset`` from ours (the
Panda's: 2 cm past the contact face along the approach, where the pads hold the object).

The base stands at the scene's ``robot_base`` and faces the tabletop: its yaw turns its +x
towards ``facing`` (the centre of the scene's objects).
"""

from __future__ import annotations

import functools
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..geometry.pose import Pose
from ..geometry.rotations import quaternion_wxyz, rotation_from_rpy
from ..scene.robots import arm_model
from . import kernels as K
from .chain import read_chain

POSITION_TOL = 1e-3                 # a pose counts as reached within 1 mm ...
ANGLE_TOL = np.deg2rad(1.0)         # ... and 1 degree
ITERATIONS = 100               # damped least-squares iterations per seed
SOLVE_TOL = 1e-6               # the solver stops within 1 micrometre and 1 microradian
LIMIT_EPS = 1e-3               # radians: a joint this close to a limit is at it


@dataclass(frozen=True)
class IKResult:
    """A configuration for a hand pose (always within the joint limits), and whether it
    reproduces the pose."""

    q: np.ndarray                   # the joint angles
    reached: bool
    position_error: float           # metres
    angle_error: float              # radians
    reason: str                     # "" when reached, else why not


def _quat_xyzw(R: np.ndarray) -> list[float]:
    """pybullet's quaternion (x, y, z, w) of a rotation matrix."""
    w, x, y, z = quaternion_wxyz(R).tolist()
    return [x, y, z, w]


def _matrix(q_xyzw) -> np.ndarray:
    from scipy.spatial.transform import Rotation
    return Rotation.from_quat(q_xyzw).as_matrix()


def angle_between(Ra: np.ndarray, Rb: np.ndarray) -> float:
    c = (np.trace(Ra.T @ Rb) - 1.0) / 2.0
    return float(np.arccos(np.clip(c, -1.0, 1.0)))


@functools.cache
def arm_chain(model: str = "panda"):
    """An arm's chain from its URDF, base link to tool link (no pybullet client needed)."""
    import pybullet_data
    m = arm_model(model)
    return read_chain(Path(pybullet_data.getDataPath()) / m.urdf, m.base_link, m.tool_link)


_WARM: set[str] = set()


def warm_kernels(model: str = "panda") -> None:
    """The arm's numba kernels compiled (or loaded from the cache) once a process, under
    the compile notice the CLI shows (``utamp.search.jit_notice``, label "arm")."""
    if model in _WARM:
        return
    from ..search import jit_notice
    c = arm_chain(model)
    with jit_notice.watch("arm"):
        K.warm_up(c.origins, c.axes, c.tip, c.lower, c.upper)
    _WARM.add(model)


def hand_to_tool(model: str = "panda") -> Pose:
    """The arm's tool frame in utamp's hand frame (same axes, shifted)."""
    return Pose(arm_model(model).tool_offset, np.eye(3))


def skeleton(q: np.ndarray, base: np.ndarray, yaw: float, model: str = "panda"
             ) -> np.ndarray:
    """The arm as points (world frame) for pictures: its base, every joint's origin and
    the tool link, for configuration ``q`` with the base at ``base`` turned by ``yaw``."""
    c = arm_chain(model)
    frames = np.empty((len(c.names), 4, 4))
    tool = K.forward(c.origins, c.axes, c.tip, np.asarray(q, float), frames)
    local = np.vstack([np.zeros(3), frames[:, :3, 3], tool[:3, 3]])
    return np.asarray(base, float) + local @ rotation_from_rpy(0.0, 0.0, yaw).T


class RobotArm:
    """One arm (``model``, a file of utamp/scene/robots/): its kinematic chain (numba,
    utamp.arm.kernels) and, for the collision shapes, a pybullet client of its own
    (``DIRECT``: no window)."""

    def __init__(self, base: np.ndarray, facing: np.ndarray | None = None,
                 yaw: float | None = None, model: str = "panda") -> None:
        """At ``base``, its +x turned towards ``facing`` or by ``yaw`` radians."""
        import pybullet_data

        from . import quiet_pybullet
        with quiet_pybullet():
            import pybullet as pb
        self.pb = pb
        self.model = arm_model(model)
        self.rest = self.model.rest
        self.finger_travel = self.model.finger_travel
        self.hand_to_target = hand_to_tool(model)
        self._hand_offset = float(np.linalg.norm(self.hand_to_target.position))
        self._tool_m = self.hand_to_target.matrix()
        self.chain = arm_chain(model)
        self.n_joints = len(self.chain.names)
        warm_kernels(model)
        self.lower, self.upper = self.chain.lower, self.chain.upper
        with quiet_pybullet():
            self.client = pb.connect(pb.DIRECT)
        pb.setAdditionalSearchPath(pybullet_data.getDataPath(), physicsClientId=self.client)
        base = np.asarray(base, float)
        if yaw is None:
            d = (np.zeros(2) if facing is None else np.asarray(facing, float)[:2] - base[:2])
            yaw = float(np.arctan2(d[1], d[0])) if np.hypot(*d) > 1e-9 else 0.0
        self.yaw = float(yaw)
        self._set_base(Pose(base, rotation_from_rpy(0.0, 0.0, yaw)))
        # self-collision on (pybullet leaves out each link's parent); utamp.arm.obstacles
        # ignores the pairs that touch by construction. No visual shapes: nothing here
        # draws with pybullet, and reading the meshes was 0.3 s of the 0.33 s load
        self.robot = pb.loadURDF(self.model.urdf, base.tolist(), _quat_xyzw(self.base.rotation),
                                 useFixedBase=True, flags=pb.URDF_USE_SELF_COLLISION
                                 | pb.URDF_IGNORE_VISUAL_SHAPES, physicsClientId=self.client)
        self.links: dict[str, int] = {}
        self.joints: list[int] = []
        self.fingers: list[int] = []
        for j in range(pb.getNumJoints(self.robot, physicsClientId=self.client)):
            info = pb.getJointInfo(self.robot, j, physicsClientId=self.client)
            self.links[info[12].decode()] = j
            if info[1].decode() in self.chain.names:
                self.joints.append(j)
            elif (info[1].decode() in self.model.finger_joints if self.model.finger_joints
                  else info[2] == pb.JOINT_PRISMATIC):
                self.fingers.append(j)
        self.target = self.links[self.model.tool_link]
        self._base_inertia = np.array(pb.getDynamicsInfo(self.robot, -1,
                                                         physicsClientId=self.client)[3])
        self._base_quat = _quat_xyzw(self.base.rotation)
        self._frames = np.empty((self.n_joints, 4, 4))
        self._restarts = np.zeros((0, self.n_joints))
        self._fingers_at: float | None = None     # the opening pybullet's fingers are at
        self.radii = self._link_radii()
        # the reach: from the shoulder (joint 2, on joint 1's axis) along every link to
        # the grasp target, an upper bound on how far the target can be from it
        tool = K.forward(*self._arrays(), np.zeros(self.n_joints), self._frames)
        pts = [self._frames[i, :3, 3] for i in range(1, self.n_joints)] + [tool[:3, 3]]
        self.shoulder = self._frames[1, :3, 3].copy()
        self.tool_offset = float(np.linalg.norm(tool[:3, 3] - self._frames[-1, :3, 3]))
        self.reach = float(np.linalg.norm(np.diff(np.array(pts), axis=0), axis=1).sum())
        # the last joint's origin lies on its axis: fixed in the tool's frame whatever the
        # joints, and at most reach - tool_offset from the shoulder (the links between)
        self.wrist_in_tool = tool[:3, :3].T @ (self._frames[-1, :3, 3] - tool[:3, 3])
        H = self.hand_to_target                       # and so in utamp's hand frame
        self._wrist_in_hand = H.position + H.rotation @ self.wrist_in_tool

    _pool: dict[str, list[RobotArm]] = {}

    @classmethod
    def shared(cls, base: np.ndarray, yaw: float, model: str = "panda") -> RobotArm:
        """An arm turned by ``yaw`` at ``base``, reused if one was released (turned and
        moved there): loading the Panda's URDF costs 70 ms, a fifth of checking a paper
        task. Give it back with :meth:`release`."""
        free = cls._pool.setdefault(model, [])
        if free:
            arm = free.pop()
            arm.place(np.asarray(base, float), float(yaw))
            arm.set_q(arm.rest)
            return arm
        return cls(base, yaw=yaw, model=model)

    def release(self) -> None:
        """Back to the pool of :meth:`shared` (bodies added beside it removed first)."""
        RobotArm._pool.setdefault(self.model.name, []).append(self)

    def place(self, position: np.ndarray, yaw: float) -> None:
        """The base at ``position``, turned by ``yaw`` radians (what the arm's answers
        depend on; its reach and links are the same whatever the turn)."""
        if yaw == self.yaw:
            self.move_base(position)
            return
        self.yaw = yaw
        self._set_base(Pose(np.asarray(position, float), rotation_from_rpy(0.0, 0.0, yaw)))
        self._base_quat = _quat_xyzw(self.base.rotation)
        self._push_base()

    def close(self) -> None:
        self.pb.disconnect(self.client)

    def _set_base(self, base: Pose) -> None:
        self.base = base
        self._base_inv = None            # the goal of an IK asks for it: made when asked
        # (the feasibility pass moves a rail's base for each collision query, not IK)

    @property
    def _base_inv_m(self) -> np.ndarray:
        if self._base_inv is None:
            self._base_inv = self.base.inverse().matrix()
        return self._base_inv

    def move_base(self, position: np.ndarray) -> None:
        """Put the base at ``position`` (a rail moves it), its rotation kept. pybullet
        places a base by its inertial frame, which the URDF puts 5 cm above the link's."""
        position = np.asarray(position, float)
        b = self.base.position
        if position[0] == b[0] and position[1] == b[1] and position[2] == b[2]:
            return                              # (np.array_equal: 30 us a pose)
        self._set_base(Pose._of_checked(position, self.base.rotation))   # rotation kept
        self._push_base()

    def _push_base(self) -> None:
        """pybullet's copy of the base where :attr:`base` is (by its inertial frame)."""
        com = self.base.position + self.base.rotation @ self._base_inertia
        self.pb.resetBasePositionAndOrientation(self.robot, com.tolist(), self._base_quat,
                                                physicsClientId=self.client)

    def _link_radii(self) -> np.ndarray:
        """For each joint's frame, the farthest corner of the bounding boxes of the links
        it carries rigidly (the last one: the flange, hand and fingers) from its origin,
        at the ready pose with the fingers open: a bound for utamp.arm.kernels."""
        pb, c = self.pb, self.client
        self.set_q(self.rest, 2 * self.finger_travel)
        K.forward(*self._arrays(), self.rest, self._frames)
        carried: list[list[int]] = [[j] for j in self.joints]
        carried[-1] += [j for j in self.links.values() if j > self.joints[-1]]
        out = np.zeros(self.n_joints)
        for i, links in enumerate(carried):
            origin = self.base.apply(self._frames[i, :3, 3])
            for j in links:
                lo, hi = (np.array(v) for v in pb.getAABB(self.robot, j, physicsClientId=c))
                corners = np.array([[x, y, z] for x in (lo[0], hi[0]) for y in (lo[1], hi[1])
                                    for z in (lo[2], hi[2])])
                out[i] = max(out[i], float(np.linalg.norm(corners - origin, axis=1).max()))
        return out

    def set_q(self, q: np.ndarray, opening: float | None = None) -> None:
        """pybullet's copy of the arm at ``q`` (fingers ``opening`` apart, if given)."""
        idx = self.joints
        vals = [[v] for v in np.asarray(q, float).tolist()]
        if opening is not None:
            at = self.model.finger_values(opening)
            if at != self._fingers_at:          # the fingers stay put through a motion
                idx = self.joints + self.fingers
                vals += [[at]] * len(self.fingers)
                self._fingers_at = at
        self.pb.resetJointStatesMultiDof(self.robot, idx, vals, physicsClientId=self.client)

    def target_pose(self, q: np.ndarray) -> Pose:
        """Forward kinematics: where the grasp target is at ``q`` (world frame)."""
        T = K.forward(*self._arrays(), np.asarray(q, float), self._frames)
        # a product of rotations: a rotation, finite (the check costs 20 us a call here)
        return self.base @ Pose._of_checked(T[:3, 3].copy(), T[:3, :3].copy())

    def pybullet_target_pose(self, q: np.ndarray) -> Pose:
        """The same from pybullet's own forward kinematics (an independent check)."""
        self.set_q(q)
        st = self.pb.getLinkState(self.robot, self.target, computeForwardKinematics=True,
                                  physicsClientId=self.client)
        return Pose(np.array(st[4]), _matrix(st[5]))

    def hand_pose(self, q: np.ndarray) -> Pose:
        """Forward kinematics in utamp's hand frame."""
        return self.target_pose(q) @ self.hand_to_target.inverse()

    def _arrays(self):
        c = self.chain
        return c.origins, c.axes, c.tip

    def local_goal(self, hand: Pose) -> np.ndarray:
        """The grasp target's 4x4 goal in the base frame for utamp's hand at ``hand``."""
        return self._base_inv_m @ hand.matrix() @ self._tool_m

    def wrist_beyond(self, hand: Pose) -> float:
        """How much farther from the shoulder than its links allow the last joint would
        have to be for the hand to be at ``hand`` (> 0: no configuration reaches it)."""
        return float(self.wrist_beyond_many([hand], self.base.position[None])[0])

    def wrist_beyond_many(self, hands: list[Pose], bases: np.ndarray) -> np.ndarray:
        """:meth:`wrist_beyond` for each hand pose, the base at ``bases[i]`` for pose
        ``i``."""
        wrist = (np.array([h.position for h in hands])
                 + np.array([h.rotation for h in hands]) @ self._wrist_in_hand)
        shoulder = np.asarray(bases, float) + self.base.rotation @ self.shoulder
        return np.linalg.norm(wrist - shoulder, axis=1) - (self.reach - self.tool_offset)

    def shoulder_distance(self, hand: Pose) -> float:
        """From the shoulder (joint 2) to where the grasp target must go."""
        return float(np.linalg.norm((hand @ self.hand_to_target).position
                                    - self.base.apply(self.shoulder)))

    def ik(self, hand: Pose, seed: np.ndarray | None = None, restarts: int = 64) -> IKResult:
        """A configuration putting utamp's hand at ``hand`` (world frame), within the joint
        limits, reproducing it to 1 mm and 1 degree. Damped least squares from ``seed``
        (continuity along a trajectory), then from the ready pose, then from ``restarts``
        random configurations (seeded: the same answer every time)."""
        # the seed, the ready pose, the restarts; without a seed the ready pose once (a
        # second solve from the same start gives the same answer)
        first = [self.rest] if seed is None else [np.asarray(seed, float), self.rest]
        seeds = np.concatenate([np.stack(first), self._restart_seeds(restarts)])
        c = self.chain
        q, pe, ae = K.solve_seeds(c.origins, c.axes, c.tip, c.lower, c.upper,
                                  self.local_goal(hand), seeds, ITERATIONS,
                                  SOLVE_TOL, POSITION_TOL, ANGLE_TOL)
        # the kernel's errors are the grasp target's: the hand turns by the same angle, and
        # its origin, fixed in the target's frame, misses by at most the target's miss
        # plus that angle times its distance from the target. Within both tolerances by
        # that bound the pose is reached (what ``result`` would find), without a second
        # forward kinematics in Python; else ``result`` judges it exactly.
        bound = pe + ae * self._hand_offset
        if ae <= ANGLE_TOL * (1 - 1e-6) and bound <= POSITION_TOL * (1 - 1e-6):
            return IKResult(q, True, bound, ae, "")
        return self.result(hand, q)

    def ik_batch(self, hands: list[Pose], bases: np.ndarray, seed_of: np.ndarray,
                 flip: np.ndarray, need: np.ndarray, hints: np.ndarray,
                 restarts: int = 64, stall: int = 0, mirror_restarts: int | None = None,
                 arrays: tuple[np.ndarray, np.ndarray] | None = None
                 ) -> list[IKResult | None]:
        """:meth:`ik` for many hand poses in one kernel call (utamp.arm.kernels.solve_batch:
        the seeds, the skipped poses), the base at ``bases[i]`` for pose ``i`` (a rail);
        ``None`` for a pose skipped because the one it needs was not reached. The base is
        left at the last pose's. ``stall``: give a start up when its error has not
        fallen by a tenth in that many iterations (0: never); ``mirror_restarts``: the
        restarts of a pose whose mirror (a flipped seed) was not reached (None: all);
        ``arrays``: the hands' positions (M, 3) and rotations (M, 3, 3), if made."""
        M = len(hands)
        if M == 0:
            return []
        H = np.zeros((M, 4, 4))
        H[:, 3, 3] = 1.0
        if arrays is None:
            arrays = (np.array([h.position for h in hands]),
                      np.array([h.rotation for h in hands]))
        H[:, :3, 3], H[:, :3, :3] = arrays
        # the goal in the base's frame: the base turned by yaw, at bases[i]
        Rt = self.base.rotation.T
        inv = np.zeros((M, 4, 4))
        inv[:, :3, :3] = Rt
        inv[:, :3, 3] = -(np.asarray(bases, float) @ Rt.T)
        inv[:, 3, 3] = 1.0
        goals = np.ascontiguousarray(inv @ H @ self._tool_m)
        c = self.chain
        Q, pe, ae, done = K.solve_batch(
            c.origins, c.axes, c.tip, c.lower, c.upper, goals,
            np.ascontiguousarray(seed_of, np.int64), np.ascontiguousarray(flip, np.bool_),
            np.ascontiguousarray(need, np.int64), np.ascontiguousarray(hints, float),
            np.asarray(self.rest, float), self._restart_seeds(restarts), ITERATIONS, SOLVE_TOL,
            POSITION_TOL, ANGLE_TOL, stall, restarts if mirror_restarts is None
            else mirror_restarts)
        out: list[IKResult | None] = []
        bound = pe + ae * self._hand_offset        # as in ik: the hand's miss at most this
        within = (ae <= ANGLE_TOL * (1 - 1e-6)) & (bound <= POSITION_TOL * (1 - 1e-6))
        for i in range(M):
            if not done[i]:
                out.append(None)
            elif within[i]:
                out.append(IKResult(Q[i], True, float(bound[i]), float(ae[i]), ""))
            else:
                self.move_base(bases[i])
                out.append(self.result(hands[i], Q[i]))
        return out

    def _restart_seeds(self, restarts: int) -> np.ndarray:
        """The first ``restarts`` random configurations within the limits (seeded: the
        same every time)."""
        if len(self._restarts) < restarts:
            rng = np.random.default_rng(0)
            self._restarts = rng.uniform(self.lower, self.upper, (restarts, self.n_joints))
        return self._restarts[:restarts]

    def at_limits(self, q: np.ndarray) -> list[str]:
        """The joints of ``q`` at one of their limits, by name."""
        return [self.chain.names[i] for i in range(self.n_joints)
                if q[i] <= self.lower[i] + LIMIT_EPS or q[i] >= self.upper[i] - LIMIT_EPS]

    def result(self, hand: Pose, q: np.ndarray) -> IKResult:
        """``q`` judged against ``hand``, in utamp's hand frame, with the reason when it is
        not reached."""
        got = self.hand_pose(q)
        pe = float(np.linalg.norm(got.position - hand.position))
        ae = angle_between(got.rotation, hand.rotation)
        if pe <= POSITION_TOL and ae <= ANGLE_TOL:
            return IKResult(q, True, pe, ae, "")
        beyond = self.shoulder_distance(hand) - self.reach
        if beyond > 0:
            why = f"not reachable, {fmt_length(beyond)} beyond the arm's reach"
        else:
            why = f"not reachable, {fmt_length(pe)} and {np.rad2deg(ae):.0f} deg short"
            held = self.at_limits(q)
            if held:
                why += f" with {', '.join(held)} at its limit"
        return IKResult(q, False, pe, ae, why)


def fmt_length(metres: float) -> str:
    """1.2 cm, 4 mm or 1.35 m: the unit a reader takes in at a glance."""
    if metres >= 1.0:
        return f"{metres:.2f} m"
    if metres >= 0.01:
        return f"{metres * 100:.0f} cm"
    return f"{metres * 1000:.0f} mm"
