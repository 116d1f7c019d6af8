"""Which hand poses the scene's arm can take, asked before planning (the task's arm facts,
utamp.execution.reach): inverse kinematics within the joint limits to 1 mm and 1 degree
(``RobotArm.ik``, as the follower does), and no link of the arm in a static body (tables,
supports) at that configuration. Movable objects are not obstacles here: whether a link
touches one that stands beside the target depends on the state, and stays the closed
loop's (a denial).

Answers depend only on geometry, so they are kept in the process, keyed by the arm, its
base, the static bodies and the pose (``PoseChecker.shared``; the last ``KEPT_CHECKERS``
such sets): replans and repeated tasks ask again for free.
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
# a start given up when its error has not fallen by a tenth in this many iterations: on
# the 10-cube tables of bench/arm_pass.py the same poses reached as with none, in 0.55x
# the kernel's time (the unreachable poses ran every iteration of every restart)
STALL = 10
# the restarts of a pose whose mirrored grasp at the same place (half a turn of the last
# joint) was asked and not reached: on 400,000 poses of random tables (session 15) 8 of
# the 374,825 reached with every restart were missed, in 0.4x the kernel's time
MIRROR_RESTARTS = 2


def pose_key(hand: Pose) -> bytes:
    """The pose to 10 micrometres and 1e-6 of a rotation entry (one rounding, as bytes:
    the pass asks some 20,000 times on a 10-object table)."""
    v = np.concatenate((hand.position, hand.rotation.ravel()))
    v *= _KEY_SCALE
    return np.rint(v, out=v).tobytes()


_KEY_SCALE = np.array([1e5] * 3 + [1e6] * 9)


def pose_keys(hands: list[Pose]) -> list[bytes]:
    """:func:`pose_key` of every pose, in one rounding (the same bytes)."""
    P, R = _arrays(hands)
    V = np.concatenate((P, R.reshape(-1, 9)), axis=1)
    V *= _KEY_SCALE
    np.rint(V, out=V)
    return [row.tobytes() for row in V]


def _arrays(hands: list[Pose]) -> tuple[np.ndarray, np.ndarray]:
    """The poses' positions (N, 3) and rotations (N, 3, 3)."""
    P = np.empty((len(hands), 3))
    R = np.empty((len(hands), 3, 3))
    for i, h in enumerate(hands):
        P[i] = h.position
        R[i] = h.rotation
    return P, R


def _turn(hand: Pose) -> bytes:
    """The hand's rotation to 1e-4 (the key of the last configuration found for it)."""
    return np.round(hand.rotation.ravel() * 1e4).tobytes()


def _turns(R: np.ndarray) -> list[bytes]:
    """:func:`_turn` of every rotation of ``R`` (N, 3, 3), in one rounding."""
    return [row.tobytes() for row in np.round(R.reshape(-1, 9) * 1e4)]


def box_key(b: Box) -> tuple:
    """A box by its name, pose and size to 1e-6: what an answer about it depends on."""
    return (b.name, tuple(np.round(b.pose.position, 6)),
            tuple(np.round(b.pose.rotation, 6).ravel()), tuple(np.round(b.size, 6)))


@dataclass
class Ask:
    """A pose to check (:meth:`PoseChecker.check_many`): ``label`` names it in the reason;
    ``seeds``: asks of the same batch (index, turned half round about the tool axis) whose
    answers start its IK; ``need``: an ask that must be reached for this one to be asked
    (its pre-pose), -1 for none."""

    hand: Pose
    label: str
    seeds: tuple[tuple[int, bool], ...] = ()
    need: int = -1


@dataclass
class PoseChecker:
    """The scene's arm, its base where the scene puts it (on the rail: level with the
    hand), and the static bodies beside it in pybullet."""

    scene: Scene
    static: list[Box]
    answers: dict = field(default_factory=dict)
    memo: dict = field(default_factory=dict)      # the task's judgements (execution.reach)
    ids: dict = field(default_factory=dict)       # their keys' geometries, numbered
    results: dict = field(default_factory=dict)   # whole fact sets per input (ditto)
    asked: int = 0
    computed: int = 0

    def __post_init__(self) -> None:
        self.arm: RobotArm | None = None
        self.obstacles = None
        self._beside = None                          # the movable boxes (beside)
        self._beside_sig: tuple | None = None
        self._beside_memo: dict = {}                 # pose key -> every box entered there
        self._beside_on = False                      # its boxes in the arm's world
        # per hand rotation, the last configuration found: a seed for the next pose of
        # that rotation, which is mostly a few centimetres away (the same grasp elsewhere)
        self.near: dict[bytes, np.ndarray] = {}

    @classmethod
    def shared(cls, scene: Scene, static: list[Box]) -> PoseChecker:
        """One checker per arm, base, rail and set of static bodies in the process (the
        last ``KEPT_CHECKERS`` of them)."""
        sig = (scene.robot.model, tuple(np.round(scene.robot_base, 6)),
               round(float(scene.base_yaw), 9), scene.robot.rail,
               tuple(box_key(b) for b in static))
        got = _CHECKERS.pop(sig, None)
        if got is None:
            got = cls(scene, static)
            while len(_CHECKERS) >= KEPT_CHECKERS:         # the least recently used
                _CHECKERS.pop(next(iter(_CHECKERS))).close()
        _CHECKERS[sig] = got
        return got

    def _open(self) -> None:
        if self.arm is None:
            from .obstacles import Obstacles
            s = self.scene
            self.arm = RobotArm.shared(s.robot_base, s.base_yaw, model=s.robot.model)
            self.obstacles = Obstacles(self.arm, [(b, b.kind) for b in self.static])

    def close(self) -> None:
        """Its bodies out of the arm's world and the arm back to the pool (its answers
        stay; a later ask takes an arm again)."""
        if self.arm is None:
            return
        for obs in (self.obstacles, self._beside):
            if obs is not None:
                obs.remove()
        self.obstacles = self._beside = None
        self._beside_sig = None
        self._beside_memo = {}
        self._beside_on = False
        self.arm.release()
        self.arm = None

    def base_for(self, hand: Pose) -> np.ndarray:
        base = self.scene.robot_base.copy()
        rail = self.scene.robot.rail
        if rail is not None:                  # (np.clip of a scalar: 5 us a pose)
            base[1] = min(max(float(hand.position[1]), rail[0]), rail[1])
        return base

    def check(self, hand: Pose, label: str = "the pose", seed: np.ndarray | None = None
              ) -> PoseAnswer:
        """Can the arm hold the hand at ``hand``? ``label`` names the pose in the reason;
        ``seed``: a configuration near the answer (a pose next to it), tried first."""
        self.asked += 1
        k = pose_key(hand)
        got = self.answers.get(k)
        if got is None:
            self.computed += 1
            got = self.answers[k] = self._compute(hand, seed)
        return got if got.ok else PoseAnswer(False, f"{label} {got.reason}")

    def check_many(self, asks: list[Ask], keys: list[bytes] | None = None
                   ) -> list[PoseAnswer | None]:
        """:meth:`check` for every ask at once: one kernel call for the poses not yet
        answered, each seeded by the answers of the asks it names (its pre-pose, its
        mirror turned half round) and by the last pose of its rotation. A pose is not
        asked (``None``, and not kept) when every ask of it needs a pose that was not
        reached or is in a body. ``keys``: the asks' :func:`pose_keys`, if known."""
        self.asked += len(asks)
        if keys is None:
            keys = pose_keys([a.hand for a in asks])
        got: list[PoseAnswer | None] = [self.answers.get(k) for k in keys]
        slot: dict[bytes, int] = {}            # a pose new to the checker: its row
        rows: list[int] = []                   # the first ask of each row
        needs: list[set[int] | None] = []      # per row: the rows one of which it needs
        for i, k in enumerate(keys):
            if got[i] is not None:
                continue
            r = slot.get(k)
            if r is None:
                r = slot[k] = len(rows)
                rows.append(i)
                needs.append(set())
            if needs[r] is None:
                continue                        # some ask of it needs nothing
            j = asks[i].need
            known = got[j] if j >= 0 else None
            if j < 0 or (known is not None and known.ok):
                needs[r] = None
            elif known is None:
                needs[r].add(slot[keys[j]])    # asked before i: slotted already
            # (a need known to fail adds nothing)
        if rows:
            self._open()
            self._batch(asks, keys, rows, slot, got, needs)
        out: list[PoseAnswer | None] = []
        for a, g in zip(asks, got, strict=True):
            if g is None or g.ok:
                out.append(g)
            else:
                out.append(PoseAnswer(False, f"{a.label} {g.reason}"))
        return out

    def _batch(self, asks, keys, rows, slot, got, needs) -> None:
        """Answer the asks of ``rows`` (poses new to the checker), into ``got``;
        ``needs[r]``: rows one of which must be reached and clear for row ``r`` to be
        asked (None: none; empty: none can be, so it is not asked)."""
        arm = self.arm
        assert arm is not None and self.obstacles is not None
        M, n = len(rows), arm.n_joints
        seed_of = np.full((M, 3), -1, np.int64)
        flip = np.zeros((M, 3), np.bool_)
        # the kernel's need: one earlier row (-1: none; the row itself: skipped); a row
        # needing one of several, or a later one, is asked regardless
        need = np.full(M, -1, np.int64)
        skip = np.zeros(M, np.bool_)
        hints = np.full((M, n), np.nan)
        turn_row: dict[bytes, int] = {}
        hands = [asks[i].hand for i in rows]
        P, R = _arrays(hands)
        turns = _turns(R)
        bases = np.tile(self.scene.robot_base, (M, 1))
        if self.scene.robot.rail is not None:          # as base_for, every pose at once
            bases[:, 1] = np.clip(P[:, 1], *self.scene.robot.rail)
        for r, i in enumerate(rows):
            a = asks[i]
            for c, (j, f) in enumerate(a.seeds[:2]):
                known = got[j]
                if known is not None:              # answered before: its q as the hint
                    if known.ok and np.isnan(hints[r, 0]):
                        q = known.q.copy()
                        if f:
                            q[-1] += np.pi if q[-1] + np.pi <= arm.upper[-1] else -np.pi
                        hints[r] = q
                elif keys[j] in slot:
                    seed_of[r, c], flip[r, c] = slot[keys[j]], f
            nd = needs[r]
            if nd is not None:
                if not nd:
                    skip[r] = True
                elif len(nd) == 1 and (j := next(iter(nd))) < r:
                    need[r] = j
            turn = turns[r]
            prev = turn_row.get(turn)
            if prev is not None:
                seed_of[r, 2] = prev
            elif np.isnan(hints[r, 0]) and (near := self.near.get(turn)) is not None:
                hints[r] = near
            turn_row[turn] = r
        # farther than every link reaches: no IK (the wrist bound, as in _compute)
        beyond = arm.wrist_beyond_many(hands, bases)
        far = beyond > 0
        out = far | skip
        need[out] = np.flatnonzero(out)      # needing itself: never asked of the kernel
        res = arm.ik_batch(hands, bases, seed_of, flip, need, hints, restarts=RESTARTS,
                           stall=STALL, mirror_restarts=MIRROR_RESTARTS, arrays=(P, R))
        held = np.zeros(M, np.bool_)          # rows answered yes
        for r, i in enumerate(rows):
            nd = needs[r]
            if skip[r] or (nd and not any(held[j] for j in nd if j < r)
                           and all(j < r for j in nd)):
                continue                     # every pose it needs is out or in a body
            if far[r]:
                ans = PoseAnswer(False, f"not reachable, {fmt_length(beyond[r])} beyond the "
                                        "arm's reach")
            elif res[r] is None:
                continue
            else:
                ans = self._judged(hands[r], bases[r], res[r], keys[i])
            held[r] = ans.ok
            self.computed += 1
            self.answers[keys[i]] = ans
            if ans.ok:
                self.near[turns[r]] = ans.q
        for i, k in enumerate(keys):
            if got[i] is None:
                got[i] = self.answers.get(k)

    def _judged(self, hand: Pose, base: np.ndarray, res, key: bytes | None = None
                ) -> PoseAnswer:
        """An IK answer checked for the arm's links in the static bodies; while the boxes
        of :meth:`beside` are in the arm's world, the same query's contacts with them are
        kept for :meth:`beside_entered` (``key``: the pose's :func:`pose_key`)."""
        if not res.reached:
            return PoseAnswer(False, res.reason)
        arm = self.arm
        assert arm is not None and self.obstacles is not None
        if self.scene.robot.rail is not None:
            arm.move_base(base)
        arm.set_q(res.q, 2 * arm.finger_travel)
        contacts = self.obstacles.contacts()
        hit = self.obstacles.deepest(TOLERANCE, contacts)
        if hit is not None:
            return PoseAnswer(False, f"puts the arm's {hit.link} {fmt_length(hit.depth)} "
                                     f"into {hit.other}")
        if self._beside_on and key is not None:
            self._beside_memo[key] = self._entered(contacts)
        return PoseAnswer(True, q=res.q)

    def _entered(self, contacts: tuple | None = None) -> dict[str, tuple[float, str]]:
        """Each box of :meth:`beside` a link enters (``contacts``: the arm's, if queried
        already): its depth and the reason."""
        assert self._beside is not None
        return {n: (h.depth, f"puts the arm's {h.link} {fmt_length(h.depth)} into {n}")
                for n, h in self._beside.entered(TOLERANCE, contacts).items()}

    def _compute(self, hand: Pose, seed: np.ndarray | None) -> PoseAnswer:
        self._open()
        arm = self.arm
        assert arm is not None
        base = self.base_for(hand)
        arm.move_base(base)
        # the wrist bound is the tighter of the two: |tool - shoulder| - reach is never more
        beyond = arm.wrist_beyond(hand)
        if beyond > 0:                    # no IK needed: farther than every link reaches
            return PoseAnswer(False, f"not reachable, {fmt_length(beyond)} beyond the "
                                     "arm's reach")
        turn = _turn(hand)
        if seed is None:
            seed = self.near.get(turn)
        res = arm.ik(hand, seed, restarts=RESTARTS)
        if res.reached:
            self.near[turn] = res.q
        return self._judged(hand, base, res)

    def beside(self, boxes: list[Box]) -> None:
        """The movable boxes where they stand at the start, as bodies beside the arm for
        :meth:`beside_entered` (in its world until :meth:`beside_off`): made again only
        when the scene's boxes differ from the last ones."""
        from .obstacles import Obstacles
        self._open()
        sig = tuple(box_key(b) for b in boxes)
        if sig != self._beside_sig:
            if self._beside is not None:
                self._beside.remove()
            assert self.arm is not None
            self._beside = Obstacles(self.arm, [(b, b.kind) for b in boxes], self_pairs=False)
            self._beside_sig = sig
            self._beside_memo = {}
        for name in self._beside.bodies:
            self._beside.enable(name, True)
        self._beside_on = True

    def hits_beside(self, hand: Pose, q: np.ndarray, skip: set[str]) -> str:
        """Why the arm at ``q`` (holding the hand at ``hand``) is not clear of the boxes
        of :meth:`beside` but those of ``skip`` (the one it holds), or "": the deepest box
        :meth:`beside_entered` finds."""
        entered = self.beside_entered(hand, q, skip)
        return max(entered.values())[1] if entered else ""

    def beside_entered(self, hand: Pose, q: np.ndarray, skip: set[str] | frozenset[str],
                       key: bytes | None = None) -> dict[str, tuple[float, str]]:
        """Each box of :meth:`beside` but those of ``skip`` that the arm at ``q`` (holding
        the hand at ``hand``; ``key``: its :func:`pose_key`, if known) enters: its depth
        and the reason. One query serves every object the hand could hold there (each
        then leaves out its own box: a contact is a pair's, whatever else is there);
        answers are kept until the boxes change."""
        got = self.beside_all(hand, q, pose_key(hand) if key is None else key)
        return {n: v for n, v in got.items() if n not in skip}

    def beside_all(self, hand: Pose, q: np.ndarray, key: bytes) -> dict[str, tuple[float, str]]:
        """:meth:`beside_entered` with none skipped (``key`` the pose's), queried once a
        pose while the boxes stand (a caller that skips by itself reads it as it is)."""
        got = self._beside_memo.get(key)
        if got is None:
            arm = self.arm
            assert arm is not None and self._beside is not None
            if self.scene.robot.rail is not None:
                arm.move_base(self.base_for(hand))
            arm.set_q(q, 2 * arm.finger_travel)
            got = self._beside_memo[key] = self._entered()
        return got

    def beside_off(self) -> None:
        """The boxes of :meth:`beside` out of the arm's world again."""
        if self._beside is not None:
            for name in self._beside.bodies:
                self._beside.enable(name, False)
        self._beside_on = False

    def answer(self, hand: Pose) -> PoseAnswer | None:
        """What the checker knows of ``hand`` (None: never asked)."""
        return self.answers.get(pose_key(hand))

    def opens(self) -> float:
        """How wide the gripper opens, metres."""
        from ..scene.robots import arm_model
        return 2 * arm_model(self.scene.robot.model).finger_travel


_CHECKERS: dict[tuple, PoseChecker] = {}
# checkers kept in a process, the least recently used given up beyond (a sweep over many
# scenes): each holds a pybullet world; their arms go back to RobotArm's pool
KEPT_CHECKERS = 8


def forget_answers() -> None:
    """Empty the process' checkers (benchmarks that time the arm's answers afresh); their
    arms go back to the pool, as a new scene in a process would find them."""
    for c in _CHECKERS.values():
        c.close()
    _CHECKERS.clear()
