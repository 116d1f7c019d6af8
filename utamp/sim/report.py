"""What an execution reports: the failure (if any), the recorded frames, the verdict."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ..execution.solution import Solution
from ..geometry import Pose
from ..scene.model import Scene
from .disturb import Disturbance, Replan

__all__ = ["ArmReplan", "Failure", "Frame", "Report"]


@dataclass(frozen=True)
class ArmReplan:
    """The arm could not make a motion: what was denied and how the new plan went."""

    plan: int           # the plan that was executing
    action: int
    step: str           # paper notation
    check: str          # the arm check that failed
    detail: str
    denied: str         # the fact added, (denied o where palm)
    status: str         # of the new plan
    seconds: float
    length: int

    def __str__(self) -> str:
        return (f"arm replan: action {self.action} of plan {self.plan} ({self.step}): "
                f"{self.check}: {self.detail}; planned again with {self.denied}: "
                f"{self.status} in {self.seconds:.3f}s, {self.length} steps")


@dataclass(frozen=True)
class Failure:
    action: int        # index into the actions of the plan that was executing
    step: str          # the plan step, paper notation
    check: str         # "motion" | "collision" | "grasp" | "placement" | "fall" |
    #                    "process" | "goal" | "replan"; the arm's (utamp.arm.follow):
    #                    "reach" | "joint-limit" | "jump" | "arm-collision" | "gripper"
    objects: tuple[str, ...]
    t: float | None    # trajectory time in [0, 1] of the failing sample, for motions
    detail: str
    plan: int = 0      # index into Report.solutions: 0 the first plan, then each replan

    def __str__(self) -> str:
        at = f" at t={self.t:.3f}" if self.t is not None else ""
        of = f" of plan {self.plan}" if self.plan else ""
        return (f"action {self.action}{of} ({self.step}){at}: {self.check} failed: "
                f"{self.detail} [{', '.join(self.objects)}]")


@dataclass(frozen=True)
class Frame:
    """One checked sample, kept when ``record`` is set (for the animation)."""

    plan: int
    action: int
    hand: Pose
    grasp: tuple[str, str, str] | None
    held: tuple[str, Pose] | None       # the held object and its world pose
    objects: dict[str, Pose]            # every object not in the hand (shared snapshot)
    arm_q: np.ndarray | None = None     # the arm's joints and base, when it moves the hand
    arm_base: np.ndarray | None = None


@dataclass
class Report:
    ok: bool
    failure: Failure | None = None
    samples: int = 0
    seconds: float = 0.0                 # checking only: replanning time is in replans
    checks: dict = field(default_factory=dict)
    disturbances: list[Disturbance] = field(default_factory=list)
    goal_reached: bool = False
    final_scene: Scene | None = None
    solutions: list[Solution] = field(default_factory=list)
    frames: list[Frame] = field(default_factory=list)
    # the arm (utamp.arm): model, skipped (why, or None), ik_s, samples, collision_queries
    arm: dict = field(default_factory=dict)
    joint_paths: list = field(default_factory=list)   # (plan, action, JointPath)
    arm_replans: list[ArmReplan] = field(default_factory=list)

    @property
    def replans(self) -> list[Replan]:
        return [d.replan for d in self.disturbances if d.replan is not None]

    def to_json(self) -> dict:
        """The verdict, counts, failure and disturbances as plain data (no poses)."""
        f = self.failure
        return {"ok": self.ok, "goal_reached": self.goal_reached, "samples": self.samples,
                "seconds": self.seconds, "checks": dict(self.checks),
                "failure": None if f is None else {
                    "plan": f.plan, "action": f.action, "step": f.step, "check": f.check,
                    "objects": list(f.objects), "t": f.t, "detail": f.detail},
                "disturbances": [{
                    "number": d.number, "plan": d.plan, "after_action": d.after_action,
                    "object": d.obj, "shift": list(d.shift), "yaw_deg": d.yaw,
                    "at": list(d.at), "holding": d.holding or None,
                    "replan": None if d.replan is None else {
                        "status": d.replan.status, "seconds": d.replan.seconds,
                        "length": d.replan.length, "source": d.replan.source}}
                    for d in self.disturbances],
                "plans": [sol.plan for sol in self.solutions],
                "arm": dict(self.arm),
                "arm_replans": [{"plan": r.plan, "action": r.action, "step": r.step,
                                 "check": r.check, "detail": r.detail, "fact": r.denied,
                                 "status": r.status, "seconds": r.seconds,
                                 "length": r.length} for r in self.arm_replans],
                "joint_trajectories": [{"plan": p, "action": a, **path.to_json()}
                                       for p, a, path in self.joint_paths]}

    def arm_line(self) -> str:
        a = self.arm
        if not a:
            return ""
        if a.get("skipped"):
            return f"arm checks skipped: {a['skipped']}"
        return (f"arm: {a['model']}{' on a rail' if a.get('rail') else ''}, "
                f"{a['samples']} samples followed, {a['collision_queries']} collision "
                f"queries, IK and arm checks {a['ik_s'] + a['collision_s']:.3f}s "
                f"(IK {a['ik_s']:.3f}s)")

    def summary(self) -> str:
        lines = [str(d) for d in self.disturbances] + [str(r) for r in self.arm_replans]
        if self.arm_line():
            lines.append(self.arm_line())
        replanning = sum(r.seconds for r in self.replans) + sum(
            r.seconds for r in self.arm_replans)
        lines.append(f"{self.samples} samples checked in {self.seconds:.3f}s"
                     + (f" (+{replanning:.3f}s replanning)"
                        if self.replans or self.arm_replans else "") + ": "
                     + ("ok" if self.ok else f"FAILED: {self.failure}"))
        return "\n".join(lines)
