"""The closed loop above the simulator and the planner: execute, push, perceive, replan.

:class:`ClosedLoop` runs a Solution's TAMP actions through the simulator's checks
(:mod:`utamp.sim.checks`), which never plan; the replanning is decided here. With
pushes asked for, it moves objects between actions (:mod:`utamp.sim.disturb`), perceives
the scene again, remakes the tabletop parts and plans from there to the same goal atoms
(:func:`utamp.execution.solve_scene`), then executes that plan in turn. At the end the
scene is perceived once more and must hold the goal.
"""

from __future__ import annotations

import time
from collections.abc import Callable

import numpy as np

from ..domains import vocabulary as V
from ..execution import Solution, plan_holds, plan_solution, solve_scene
from ..execution.problem import on_table_facts
from ..execution.tamp import home_pose
from ..geometry import Pose, perceive
from ..scene.model import Scene
from ..sim.checks import CHECKS, Checks
from ..sim.disturb import Disturbance, Replan, displace, scene_now
from ..sim.hand import hand_parts
from ..sim.report import ArmReplan, Failure

# the arm's checks (utamp.arm.follow): a motion failing one is denied and planned around
ARM_CHECKS = ("reach", "joint-limit", "jump", "arm-collision", "gripper")
MAX_ARM_REPLANS = 8

__all__ = ["ClosedLoop"]


class ClosedLoop:
    """One execution of a solution, with its pushes and replans."""

    def __init__(self, scene: Scene, solution: Solution, checks: Checks,
                 progress: Callable[[int, int], None] | None):
        self.scene = scene
        self.state = checks
        self.goal = solution.task.goal_atoms
        words = {w.strip("()") for g in self.goal for w in g.split()}
        self.pinned = tuple(b for n, b in checks.regions.items() if n in words)
        self.progress = progress
        self.denied: list[V.Fact] = []           # what the arm was found unable to do
        self.arm_replans: list[ArmReplan] = []

    def current_scene(self) -> Scene:
        return scene_now(self.scene, dict(self.state.world.poses), self.pinned)

    def run(self, solution: Solution, disturb: int, rng: np.random.Generator,
            time_limit: float | None) -> tuple[Failure | None, list[Disturbance],
                                               list[Solution]]:
        st = self.state
        w = st.world
        for n in w.names:
            if w.kind[w.index[n]] == "object":
                st.checks["support"] += 1
                if not w.supports_under(n):
                    return st.fail(0, None, "fall", [n], None, f"nothing holds {n} up at "
                                   "the start"), [], [solution]
        sol, done = solution, []
        hand = sol.actions[0].hand_start if sol.actions else home_pose(self.scene)
        if st.arm is not None:
            st.checks["reach"] += 1
            f = st.arm.start(hand)
            if f is not None:
                st.start_plan(0, sol.steps)
                return st.fail(0, None, f.check, [], None, f.detail), [], [solution]
        total = len(sol.actions)
        executed = 0
        disturbances: list[Disturbance] = []
        last_pre: Pose | None = None
        while True:
            done.append(sol)
            st.start_plan(len(done) - 1, sol.steps)
            releases = [k for k, a in enumerate(sol.actions) if a.kind == "release"]
            grasps = [k for k, a in enumerate(sol.actions) if a.kind == "grasp"]
            # between actions: after a grasp (the hand full) or a release (empty), never
            # after the last place
            chances = sorted(releases[:-1] + grasps)
            restart = False
            for i, (a, traj) in enumerate(zip(sol.actions, sol.trajectories, strict=True)):
                f, hand = CHECKS[V.PRIMITIVE_CHECKS[a.kind]](st, i, a, traj, hand)
                if f is not None and f.check in ARM_CHECKS and a.kind in ("moveF", "moveH") \
                        and len(self.arm_replans) < MAX_ARM_REPLANS:
                    # the arm found it cannot make this motion before it moved: learn that,
                    # and plan again from here without it
                    new, f = self._arm_replan(i, a, f, hand, last_pre, time_limit)
                    if new is not None:
                        sol, restart = new, True
                        total = executed + len(new.actions)
                        break
                if a.pre is not None and f is None:
                    last_pre = a.pre
                if f is not None:
                    return f, disturbances, done
                executed += 1
                if self.progress is not None:
                    self.progress(executed, total)
                left = disturb - len(disturbances)
                if i in chances and left > 0:
                    k = len([c for c in chances if c >= i])
                    if rng.uniform() < left / k:
                        d, new = self._disturb(i, hand, last_pre, rng, time_limit,
                                               len(disturbances) + 1, sol.steps[a.step + 1:])
                        disturbances.append(d)
                        if new is None:
                            continue
                        if not new.solved:
                            return (st.fail(i, a, "replan", [d.obj], None,
                                            f"after disturbance {d.number} no plan "
                                            f"reaches the goal: {new.status}"),
                                    disturbances, done)
                        sol, restart = new, True
                        total = executed + len(new.actions)
                        break
            if not restart:
                break
        return self.goal_check(sol), disturbances, done

    def _arm_replan(self, i, a, f, hand, last_pre, time_limit):
        """After an arm failure in motion ``a``: the pick or place it serves is denied
        for that object, where, and palm (``vocabulary.denied``), and a plan made from
        the state before the motion. The new solution and None, or None and the failure
        to report (the old one when the same thing was denied before)."""
        st = self.state
        step = st.plan[a.step]
        r = V.read_step(step.name, step.args)
        fact = V.denied(r.obj, r.support, r.grasp[0])
        if fact in self.denied:
            return None, f
        self.denied.append(fact)
        if r.support in st.regions and all(b.name != r.support for b in self.pinned):
            # a denial names a tabletop part: keep that part, by name and place, in every
            # later perception (parts are otherwise made anew, and the denial would name
            # a part the next task does not declare)
            self.pinned = (*self.pinned, st.regions[r.support])
        held = (st.held[0], st.opening[0]) if st.held is not None else None
        t0 = time.perf_counter()
        now = self.current_scene()
        new = solve_scene(now, goal_atoms=self.goal, hand=hand, retreat=last_pre,
                          time_limit=time_limit, known=tuple(sorted(st.facts)), held=held,
                          denied=tuple(self.denied))
        st._regions(now)
        self.arm_replans.append(ArmReplan(st.plan_no, i, st.steps[a.step], f.check,
                                          f.detail, str(fact), new.status,
                                          time.perf_counter() - t0, len(new.steps)))
        if new.solved:
            return new, None
        return None, st.fail(i, a, "replan", [r.obj], None,
                             f"{f.check}: {f.detail}; with {fact} no plan reaches the "
                             f"goal: {new.status}")

    def _disturb(self, i, hand, last_pre, rng, time_limit, number, remainder):
        st = self.state
        hand_boxes = [(hand @ p.offset, p.size) for p in hand_parts(*st.opening)]
        held = None
        if st.held is not None:          # the object in the hand is not pushed, nor hit
            obj = st.held[0]
            hand_boxes.append((hand @ st.held[1], st.world.size[st.world.index[obj]]))
            held = (obj, st.opening[0])
        got = displace(st.world, hand_boxes, rng)
        if got is None:
            return Disturbance(number, st.plan_no, i, "", (0.0, 0.0), 0.0,
                               holding=held[0] if held else ""), None
        obj, shift, yaw = got
        st.snapshot = st._snapshot()
        t0 = time.perf_counter()
        now = self.current_scene()
        new = solve_scene(now, goal_atoms=self.goal, hand=hand, retreat=last_pre,
                          time_limit=time_limit, known=tuple(sorted(st.facts)), held=held)
        source = "search"
        if not new.solved and new.status != "unsolvable" and remainder:
            # the search gave up: the rest of the plan being executed may still hold
            if plan_holds(new.task, remainder):
                new = plan_solution(now, new.task, remainder, hand=hand, retreat=last_pre,
                                    held=held)
                source = "previous plan"
        st._regions(now)
        rp = Replan(new.status, time.perf_counter() - t0, len(new.steps), source)
        at = st.world.poses[obj].position
        return Disturbance(number, st.plan_no, i, obj, shift, yaw, rp,
                           (float(at[0]), float(at[1])), held[0] if held else ""), new

    def goal_check(self, sol: Solution) -> Failure | None:
        st = self.state
        st.checks["goal"] += 1
        now = self.current_scene()
        seen = perceive(now)
        facts = set(seen.pddl()) | st.facts | set(map(str, on_table_facts(now, seen)))
        facts.add(str(V.holding(st.held[0]) if st.held is not None else V.hand_empty()))
        missing = [g for g in self.goal if g not in facts]
        if missing:
            last = sol.actions[-1] if sol.actions else None
            return st.fail(len(sol.actions) - 1, last, "goal", (), None,
                           f"not perceived at the end: {', '.join(missing)}")
        return None
