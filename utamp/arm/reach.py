"""Which hand poses the scene's arm can take, asked before planning (the task's arm facts,
utamp.execution.reach): inverse kinematics within the joint limits to 1 mm and 1 degree
(``RobotArm.ik``, as the follower does), and no link of the arm in a static body (tables,
supports) at that configuration. Movable objects are not obstacles here: whether a link
touches one that stands beside the target depends on the state, and stays the closed
loop's (a denial).

Answers depend only on geometry, so they are kept for the life of the process, keyed by
the arm, its base, the static bodies and the pose (``PoseChecker.shared``): replans and
repeated tasks ask again for free.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ..geometry import Box, Pose
from ..geometry.motion import TOLERANCE
from ..scene.model import Scene
from .robot import RobotArm, fmt_length


@dataclass
class PoseAnswer:
    ok: bool
    reason: str = ""              # why not, in the scene's words
    q: np.ndarray | None = None   # the configuration found, when ok


# random restarts of IK per pose (the follower takes 64): a pose missed here is a choice
# the planner loses, never one it is wrongly given; docs/arm.md measures what 16 lose
RESTARTS = 16


def _key(hand: Pose) -> bytes:
    """The pose to 10 micrometres and 1e-6 of a rotation entry (one rounding, as bytes:
    the pass asks some 20,000 times on a 10-object table)."""
    v = np.concatenate((hand.position, hand.rotation.ravel()))
    v *= _KEY_SCALE
    return np.rint(v, out=v).tobytes()


_KEY_SCALE = np.array([1e5] * 3 + [1e6] * 9)


@dataclass
class PoseChecker:
    """The scene's arm, its base where the scene puts it (on the rail: level with the
    hand), and the static bodies beside it in pybullet."""

    scene: Scene
    static: list[Box]
    answers: dict = field(default_factory=dict)
    memo: dict = field(default_factory=dict)      # the task's judgements (execution.reach)
    asked: int = 0
    computed: int = 0

    def __post_init__(self) -> None:
        self.arm: RobotArm | None = None
        self.obstacles = None
        # per hand rotation, the last configuration found: a seed for the next pose of
        # that rotation, which is mostly a few centimetres away (the same grasp elsewhere)
        self.near: dict[bytes, np.ndarray] = {}

    @classmethod
    def shared(cls, scene: Scene, static: list[Box]) -> PoseChecker:
        """One checker per arm, base, rail and set of static bodies in the process."""
        sig = (scene.robot.model, tuple(np.round(scene.robot_base, 6)),
               round(float(scene.base_yaw), 9), scene.robot.rail,
               tuple((b.name, tuple(np.round(b.pose.position, 6)),
                      tuple(np.round(b.pose.rotation, 6).ravel()),
                      tuple(np.round(b.size, 6))) for b in static))
        got = _CHECKERS.get(sig)
        if got is None:
            got = _CHECKERS[sig] = cls(scene, static)
        return got

    def _open(self) -> None:
        if self.arm is None:
            from .obstacles import Obstacles
            s = self.scene
            self.arm = RobotArm(s.robot_base, yaw=s.base_yaw, model=s.robot.model)
            self.obstacles = Obstacles(self.arm, [(b, b.kind) for b in self.static])

    def base_for(self, hand: Pose) -> np.ndarray:
        base = self.scene.robot_base.copy()
        if self.scene.robot.rail is not None:
            base[1] = float(np.clip(hand.position[1], *self.scene.robot.rail))
        return base

    def check(self, hand: Pose, label: str = "the pose", seed: np.ndarray | None = None
              ) -> PoseAnswer:
        """Can the arm hold the hand at ``hand``? ``label`` names the pose in the reason;
        ``seed``: a configuration near the answer (a pose next to it), tried first."""
        self.asked += 1
        k = _key(hand)
        got = self.answers.get(k)
        if got is None:
            self.computed += 1
            got = self.answers[k] = self._compute(hand, seed)
        return got if got.ok else PoseAnswer(False, f"{label} {got.reason}")

    def _compute(self, hand: Pose, seed: np.ndarray | None) -> PoseAnswer:
        self._open()
        arm = self.arm
        assert arm is not None and self.obstacles is not None
        arm.move_base(self.base_for(hand))
        # the wrist bound is the tighter of the two: |tool - shoulder| - reach is never more
        beyond = arm.wrist_beyond(hand)
        if beyond > 0:                    # no IK needed: farther than every link reaches
            return PoseAnswer(False, f"not reachable, {fmt_length(beyond)} beyond the "
                                     "arm's reach")
        turn = np.round(hand.rotation.ravel() * 1e4).tobytes()
        if seed is None:
            seed = self.near.get(turn)
        res = arm.ik(hand, seed, restarts=RESTARTS)
        if not res.reached:
            return PoseAnswer(False, res.reason)
        self.near[turn] = res.q
        arm.set_q(res.q, 2 * arm.finger_travel)
        hit = self.obstacles.deepest(TOLERANCE)
        if hit is not None:
            return PoseAnswer(False, f"puts the arm's {hit.link} {fmt_length(hit.depth)} "
                                     f"into {hit.other}")
        return PoseAnswer(True, q=res.q)

    def opens(self) -> float:
        """How wide the gripper opens, metres."""
        from ..scene.robots import arm_model
        return 2 * arm_model(self.scene.robot.model).finger_travel


_CHECKERS: dict[tuple, PoseChecker] = {}


def forget_answers() -> None:
    """Empty the process' checkers (benchmarks that time the arm's answers afresh)."""
    for c in _CHECKERS.values():
        if c.arm is not None:
            c.arm.close()
    _CHECKERS.clear()
