"""The Panda in a headless pybullet world, and inverse kinematics for utamp's hand frame.

Our hand frame (docs/geometry.md): origin at the centre of the palm's contact face,
approach (palm to object) +z, finger 1 on -y, finger 2 on +y. The Panda's
``panda_grasptarget`` frame has the same axes (approach +z out of the hand, fingers
closing along y), its origin between the fingertip pads. ``HAND_TO_TARGET`` puts that
point ``PAD_DEPTH`` past the contact face along the approach: the pads hold the object
2 cm deep, where our hand frame's palm face meets it.

The base stands at the scene's ``robot_base`` and faces the tabletop: its yaw turns its +x
towards ``facing`` (the centre of the scene's objects).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..geometry.pose import Pose
from ..geometry.rotations import rotation_from_rpy

PAD_DEPTH = 0.02
HAND_TO_TARGET = Pose(np.array([0.0, 0.0, PAD_DEPTH]), np.eye(3))
POSITION_TOL = 1e-3                 # a pose counts as reached within 1 mm ...
ANGLE_TOL = np.deg2rad(1.0)         # ... and 1 degree
REST = np.array([0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785])   # Franka's "ready" pose
ARM_JOINTS = 7
SHOULDER_HEIGHT = 0.333        # joint 2 above the base (Franka's datasheet)
REACH = 0.855 + 0.107          # shoulder to flange at full stretch, plus flange to pads
TARGET_LINK = "panda_grasptarget"


@dataclass(frozen=True)
class IKResult:
    """A configuration for a hand pose (always within the joint limits), and whether it
    reproduces the pose."""

    q: np.ndarray                   # 7 joint angles
    reached: bool
    position_error: float           # metres
    angle_error: float              # radians
    reason: str                     # "" when reached, else why not


def _quat_xyzw(R: np.ndarray) -> list[float]:
    from scipy.spatial.transform import Rotation
    return Rotation.from_matrix(R).as_quat().tolist()


def _matrix(q_xyzw) -> np.ndarray:
    from scipy.spatial.transform import Rotation
    return Rotation.from_quat(q_xyzw).as_matrix()


def angle_between(Ra: np.ndarray, Rb: np.ndarray) -> float:
    c = (np.trace(Ra.T @ Rb) - 1.0) / 2.0
    return float(np.arccos(np.clip(c, -1.0, 1.0)))


class Panda:
    """One Panda in its own pybullet client (``DIRECT``: no window)."""

    def __init__(self, base: np.ndarray, facing: np.ndarray | None = None) -> None:
        import pybullet as pb
        import pybullet_data
        self.pb = pb
        self.client = pb.connect(pb.DIRECT)
        pb.setAdditionalSearchPath(pybullet_data.getDataPath(), physicsClientId=self.client)
        base = np.asarray(base, float)
        yaw = 0.0
        if facing is not None:
            d = np.asarray(facing, float)[:2] - base[:2]
            if np.hypot(*d) > 1e-9:
                yaw = float(np.arctan2(d[1], d[0]))
        self.base = Pose(base, rotation_from_rpy(0.0, 0.0, yaw))
        self.robot = pb.loadURDF("franka_panda/panda.urdf", base.tolist(),
                                 _quat_xyzw(self.base.rotation), useFixedBase=True,
                                 physicsClientId=self.client)
        self.joints: list[int] = []
        self.movable: list[int] = []        # every joint pybullet's IK solves for
        lower, upper = [], []
        self.target = -1
        for j in range(pb.getNumJoints(self.robot, physicsClientId=self.client)):
            info = pb.getJointInfo(self.robot, j, physicsClientId=self.client)
            if info[12].decode() == TARGET_LINK:
                self.target = j
            if info[2] != pb.JOINT_FIXED:
                self.movable.append(j)
            if info[2] == pb.JOINT_REVOLUTE and len(self.joints) < ARM_JOINTS:
                self.joints.append(j)
                lower.append(info[8])
                upper.append(info[9])
        self.lower, self.upper = np.array(lower), np.array(upper)

    def close(self) -> None:
        self.pb.disconnect(self.client)

    def set_q(self, q: np.ndarray) -> None:
        for j, v in zip(self.joints, q, strict=True):
            self.pb.resetJointState(self.robot, j, float(v), physicsClientId=self.client)

    def target_pose(self, q: np.ndarray) -> Pose:
        """Forward kinematics: where the grasp target is at configuration ``q``."""
        self.set_q(q)
        st = self.pb.getLinkState(self.robot, self.target, computeForwardKinematics=True,
                                  physicsClientId=self.client)
        return Pose(np.array(st[4]), _matrix(st[5]))

    def hand_pose(self, q: np.ndarray) -> Pose:
        """Forward kinematics in utamp's hand frame."""
        return self.target_pose(q) @ HAND_TO_TARGET.inverse()

    def _error(self, q: np.ndarray, goal: Pose) -> np.ndarray:
        """Position and rotation-vector error (world frame) of the target at ``q``."""
        from scipy.spatial.transform import Rotation
        got = self.target_pose(q)
        return np.concatenate([goal.position - got.position,
                               Rotation.from_matrix(goal.rotation @ got.rotation.T)
                               .as_rotvec()])

    def _refine(self, q: np.ndarray, goal: Pose, steps: int = 25) -> np.ndarray:
        """Damped least-squares steps on a finite-difference Jacobian, inside the joint
        limits, each kept only if it lowers the error: pybullet's own solver stops a few
        millimetres short near the limits."""
        e = self._error(q, goal)
        for _ in range(steps):
            if np.linalg.norm(e[:3]) < 1e-5 and np.linalg.norm(e[3:]) < 1e-5:
                break
            J = np.empty((6, ARM_JOINTS))
            h = 1e-6
            for i in range(ARM_JOINTS):
                dq = np.zeros(ARM_JOINTS)
                dq[i] = h
                J[:, i] = (e - self._error(q + dq, goal)) / h
            step = J.T @ np.linalg.solve(J @ J.T + 1e-6 * np.eye(6), e)
            norm = np.linalg.norm(step)
            if norm > 0.2:
                step *= 0.2 / norm
            q2 = np.clip(q + step, self.lower, self.upper)
            e2 = self._error(q2, goal)
            if np.linalg.norm(e2) >= np.linalg.norm(e):
                break
            q, e = q2, e2
        return q

    def ik(self, hand: Pose, seed: np.ndarray | None = None, restarts: int = 12) -> IKResult:
        """A configuration putting utamp's hand at ``hand`` (world frame), within the joint
        limits, checked by forward kinematics to 1 mm and 1 degree. pybullet's damped
        least squares, started from ``seed`` (continuity along a trajectory), then from
        the rest pose and random configurations if that fails."""
        goal = hand @ HAND_TO_TARGET
        rng = np.random.default_rng(0)
        seeds = [REST if seed is None else np.asarray(seed, float), REST]
        seeds += [rng.uniform(self.lower, self.upper) for _ in range(restarts)]
        best: IKResult | None = None
        n_mov = len(self.movable)
        tail = [0.0] * (n_mov - ARM_JOINTS)
        lo = list(self.lower) + tail
        hi = list(self.upper) + [0.04] * (n_mov - ARM_JOINTS)
        ranges = [b - a for a, b in zip(lo, hi, strict=True)]
        for s in seeds:
            q = np.asarray(s, float)
            res = None
            for _ in range(12):      # pybullet's solve, restarted from its own answer
                self.set_q(q)
                sol = self.pb.calculateInverseKinematics(
                    self.robot, self.target, goal.position.tolist(),
                    _quat_xyzw(goal.rotation), lowerLimits=lo, upperLimits=hi,
                    jointRanges=ranges, restPoses=list(q) + tail,
                    maxNumIterations=200, residualThreshold=1e-7,
                    physicsClientId=self.client)
                q = self._refine(np.clip(sol[:ARM_JOINTS], self.lower, self.upper), goal)
                got = self.hand_pose(q)
                pe = float(np.linalg.norm(got.position - hand.position))
                ae = angle_between(got.rotation, hand.rotation)
                ok = pe <= POSITION_TOL and ae <= ANGLE_TOL
                res = IKResult(q, ok, pe, ae, "" if ok else
                               f"{pe * 100:.1f} cm, {np.rad2deg(ae):.1f} deg from the pose")
                if ok:
                    return res
            if best is None or (res.position_error, res.angle_error) < (
                    best.position_error, best.angle_error):
                best = res
        assert best is not None
        shoulder = self.base @ Pose(np.array([0.0, 0.0, SHOULDER_HEIGHT]), np.eye(3))
        reach = float(np.linalg.norm(goal.position - shoulder.position))
        if reach > REACH:
            return IKResult(best.q, False, best.position_error, best.angle_error,
                            f"not reachable, {reach - REACH:.2f} m beyond the arm's reach")
        return best
