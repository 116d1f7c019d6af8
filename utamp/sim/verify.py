"""Execute a Solution's TAMP actions in a 2.5D kinematic world and verify every step.

Checks (``utamp.sim.world`` says what a collision is):

- motion: every motion starts where the hand is;
- collision, at every checked sample (``utamp.sim.motion``: no point moves more than 4 mm
  between two): palm, fingers and the held object against every other solid — objects,
  supports, tables, the walls of solid containers;
- grasp, at ``grasp``: the palm's front face lies on the object's palm-part face and each
  finger's inner face on its finger part's face (within the tolerance); the object then
  moves rigidly with the hand. Whatever rested on it loses its support and falls;
- placement, at ``release``: the object overlaps nothing, its bottom lies on the named
  support's top face (or inside the named space), its centre of mass is over the support,
  and something holds it up; otherwise it falls;
- process, at ``clean``/``cook``: the object is on or in the appliance;
- goal: the final scene, perceived again, has the goal's facts.

With ``disturb`` > 0 objects are pushed between actions (``utamp.sim.disturb``); each time
the scene is perceived again, the tabletop parts made anew and a plan made from there to
the same goal atoms, which is then executed in turn.
"""

from __future__ import annotations

import time
from collections import Counter
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

from ..domains.problem import paper_notation
from ..execution import Solution, plan_holds, plan_solution, solve_scene
from ..execution.tamp import home_pose
from ..geometry import Box, Pose, perceive
from ..geometry.parts import axis, centroid, normal
from ..scene.model import Scene
from .disturb import Disturbance, Replan, displace, scene_now
from .hand import hand_parts
from .motion import RESOLUTION, densify
from .walls import container_walls
from .world import TOLERANCE, World, box_corners

__all__ = ["Failure", "Frame", "Report", "execute", "TOLERANCE"]


@dataclass(frozen=True)
class Failure:
    action: int        # index into the actions of the plan that was executing
    step: str          # the plan step, paper notation
    check: str         # "motion" | "collision" | "grasp" | "placement" | "fall" |
    #                    "process" | "goal" | "replan"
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
                    "at": list(d.at), "replan": None if d.replan is None else {
                        "status": d.replan.status, "seconds": d.replan.seconds,
                        "length": d.replan.length, "source": d.replan.source}}
                    for d in self.disturbances],
                "plans": [sol.plan for sol in self.solutions]}

    def summary(self) -> str:
        lines = [str(d) for d in self.disturbances]
        lines.append(f"{self.samples} samples checked in {self.seconds:.3f}s"
                     + (f" (+{sum(r.seconds for r in self.replans):.3f}s replanning)"
                        if self.replans else "") + ": "
                     + ("ok" if self.ok else f"FAILED: {self.failure}"))
        return "\n".join(lines)


def solids_of(scene: Scene) -> list[tuple[Box, str]]:
    """What the hand can bump into, with kinds: objects, supports, tables, and the walls
    of solid containers."""
    out = [(i.box(), i.kind) for i in scene.items if i.kind != "space"]
    for s in scene.of_kind("space"):
        if "solid" in s.tags:
            out += [(b, "wall") for b in container_walls(s, scene.robot_base)]
    return out


class _Run:
    def __init__(self, scene: Scene, solution: Solution, resolution: float, record: bool,
                 progress: Callable[[int, int], None] | None):
        self.scene = scene
        self.spaces = [i.box() for i in scene.items if i.kind == "space"]
        self.world = World(solids_of(scene), self.spaces)
        self.goal = solution.task.goal_atoms
        self._regions(scene)
        words = {w.strip("()") for g in self.goal for w in g.split()}
        self.pinned = tuple(b for n, b in self.regions.items() if n in words)
        self.resolution, self.record, self.progress = resolution, record, progress
        self.samples = 0
        self.checks: Counter = Counter()
        self.frames: list[Frame] = []
        self.snapshot = self._snapshot()
        self.facts: set[str] = set()        # cleaned / cooked
        self.held: tuple[str, Pose] | None = None   # object and its pose in the hand frame
        # the last grasp and the size it opened the fingers to (they stay so after release)
        self.opening: tuple[tuple[str, str, str] | None, np.ndarray] = (None, np.full(3, 0.08))
        self.plan_no = 0
        self.steps: list[str] = []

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
        parts = hand_parts(grasp, size)
        offsets = [(p.offset, p.size, f"hand {p.name}") for p in parts]
        if self.held is not None:
            offsets.append((self.held[1], size, self.held[0]))
        reach = max(float(np.abs(o.position).sum() + np.linalg.norm(s) / 2)
                    for o, s, _ in offsets)
        d = densify(traj, reach, self.resolution)
        # part poses at every sample: (K, P, ...)
        off_r = np.stack([o.rotation for o, _, _ in offsets])
        off_p = np.stack([o.position for o, _, _ in offsets])
        R = d.rotations[:, None] @ off_r[None]
        P = d.positions[:, None, :] + (d.rotations[:, None] @ off_p[None, :, :, None])[..., 0]
        sizes = np.stack([s for _, s, _ in offsets])
        hit = w.first_hit(P, R, sizes)
        n = hit.sample + 1 if hit else len(d.times)
        self.samples += n
        self.checks["collision"] += n * len(offsets)
        if self.record:
            for k in range(n):
                held = None
                if self.held is not None:
                    held = (self.held[0], Pose(P[k, -1], R[k, -1]))
                self.frames.append(Frame(self.plan_no, i, d.pose(k), grasp, held,
                                         self.snapshot))
        if hit:
            who = offsets[hit.part][2]
            return self.fail(i, a, "collision", [who, hit.other], float(d.times[hit.sample]),
                             f"{'the held ' if self.held and who == self.held[0] else 'the '}"
                             f"{who} enters {hit.other} by {hit.depth * 1000:.1f} mm"), hand
        return None, d.pose(len(d.times) - 1)

    def grasp_(self, i: int, a, hand: Pose) -> Failure | None:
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

    def release(self, i: int, a, hand: Pose) -> Failure | None:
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
        local = sup_pose.inverse().apply(pose.position)
        if np.any(np.abs(local[:2]) > sup_size[:2] / 2 + 1e-9):
            return f"{name}'s centre of mass is not over {support}"
        return None

    def process(self, i: int, a, plan: list[str]) -> Failure | None:
        self.checks["process"] += 1
        words = plan[a.step].strip("()").split()
        verb, obj, where = words[0], words[1], words[2]
        w = self.world
        inside = any(s.name == where and s.contains(w.poses[obj].position)
                     for s in self.spaces)
        if not inside and where not in w.supports_under(obj):
            return self.fail(i, a, "process", [obj, where], None,
                             f"{obj} is neither in nor on {where}")
        if verb == "clean":
            self.facts.add(f"(cleaned {obj})")
        elif verb == "cook":
            self.facts.add(f"(cooked {obj})")
            self.facts.discard(f"(cleaned {obj})")
        return None

    # -- the whole run --------------------------------------------------------------------

    def current_scene(self) -> Scene:
        return scene_now(self.scene, dict(self.world.poses), self.pinned)

    def run(self, solution: Solution, disturb: int, rng: np.random.Generator,
            time_limit: float | None) -> tuple[Failure | None, list[Disturbance],
                                               list[Solution]]:
        w = self.world
        for n in w.names:
            if w.kind[w.index[n]] == "object":
                self.checks["support"] += 1
                if not w.supports_under(n):
                    return self.fail(0, None, "fall", [n], None, f"nothing holds {n} up at "
                                     "the start"), [], [solution]
        sol, done = solution, []
        hand = sol.actions[0].hand_start if sol.actions else home_pose(self.scene)
        total = len(sol.actions)
        executed = 0
        disturbances: list[Disturbance] = []
        last_pre: Pose | None = None
        while True:
            done.append(sol)
            self.steps = [paper_notation(s) for s in sol.plan]
            releases = [k for k, a in enumerate(sol.actions) if a.kind == "release"]
            chances = releases[:-1]          # between actions: never after the last place
            restart = False
            for i, (a, traj) in enumerate(zip(sol.actions, sol.trajectories, strict=True)):
                if a.kind in ("moveF", "moveH"):
                    f, hand = self.motion(i, a, traj, hand)
                    last_pre = a.pre if a.pre is not None else last_pre
                elif a.kind == "grasp":
                    f = self.grasp_(i, a, hand)
                elif a.kind == "release":
                    f = self.release(i, a, hand)
                else:
                    f = self.process(i, a, sol.plan)
                if f is not None:
                    return f, disturbances, done
                executed += 1
                if self.progress is not None:
                    self.progress(executed, total)
                left = disturb - len(disturbances)
                if a.kind == "release" and i in chances and left > 0:
                    k = len([c for c in chances if c >= i])
                    if rng.uniform() < left / k:
                        d, new = self._disturb(i, hand, last_pre, rng, time_limit,
                                               len(disturbances) + 1, sol.plan[a.step + 1:])
                        disturbances.append(d)
                        if new is None:
                            continue
                        if not new.solved:
                            return (self.fail(i, a, "replan", [d.obj], None,
                                              f"after disturbance {d.number} no plan "
                                              f"reaches the goal: {new.status}"),
                                    disturbances, done)
                        self.plan_no += 1
                        sol, restart = new, True
                        total = executed + len(new.actions)
                        break
            if not restart:
                break
        return self.goal_check(sol), disturbances, done

    def _disturb(self, i, hand, last_pre, rng, time_limit, number, remainder):
        hand_boxes = [(hand @ p.offset, p.size) for p in hand_parts(*self.opening)]
        got = displace(self.world, hand_boxes, rng)
        if got is None:
            return Disturbance(number, self.plan_no, i, "", (0.0, 0.0), 0.0), None
        obj, shift, yaw = got
        self.snapshot = self._snapshot()
        t0 = time.perf_counter()
        now = self.current_scene()
        new = solve_scene(now, goal_atoms=self.goal, hand=hand, retreat=last_pre,
                          time_limit=time_limit, known=tuple(sorted(self.facts)))
        source = "search"
        if not new.solved and new.status != "unsolvable" and remainder:
            # the search gave up: the rest of the plan being executed may still hold
            if plan_holds(new.task, remainder):
                new = plan_solution(now, new.task, remainder, hand=hand, retreat=last_pre)
                source = "previous plan"
        self._regions(now)
        rp = Replan(new.status, time.perf_counter() - t0, len(new.plan), source)
        at = self.world.poses[obj].position
        return Disturbance(number, self.plan_no, i, obj, shift, yaw, rp,
                           (float(at[0]), float(at[1]))), new

    def goal_check(self, sol: Solution) -> Failure | None:
        self.checks["goal"] += 1
        now = self.current_scene()
        facts = set(perceive(now).pddl()) | self.facts
        if self.held is not None:
            facts.add(f"(oc in hand {self.held[0]})")
        else:
            facts.add("(oc in hand air)")
        missing = [g for g in self.goal if g not in facts]
        if missing:
            last = sol.actions[-1] if sol.actions else None
            return self.fail(len(sol.actions) - 1, last, "goal", (), None,
                             f"not perceived at the end: {', '.join(missing)}")
        return None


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


def execute(scene: Scene, solution: Solution, *, disturb: int = 0, seed: int = 0,
            resolution: float = RESOLUTION, time_limit: float | None = 10.0,
            progress: Callable[[int, int], None] | None = None,
            record: bool = False) -> Report:
    """Execute ``solution`` in ``scene`` (usually ``solution.scene``; another scene checks
    the plan against a world that changed after planning) and check every step; see the
    module docstring. ``disturb`` pushes as many objects between actions (``seed``), each
    followed by perception and a new plan (a search of ``time_limit`` seconds; should it
    give up without proving the goal unreachable, the rest of the plan being executed is
    kept when it still holds in the perceived state). ``progress(done,
    total)`` is called after every action; ``record`` keeps every sample as a ``Frame``."""
    t0 = time.perf_counter()
    run = _Run(scene, solution, resolution, record, progress)
    rng = np.random.default_rng(seed)
    failure, disturbances, done = run.run(solution, disturb, rng, time_limit)
    replanning = sum(d.replan.seconds for d in disturbances if d.replan is not None)
    return Report(failure is None, failure, run.samples,
                  time.perf_counter() - t0 - replanning, dict(run.checks), disturbances,
                  goal_reached=failure is None,
                  final_scene=run.current_scene(), solutions=done, frames=run.frames)
