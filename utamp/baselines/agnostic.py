"""The constraint-agnostic baseline: plan without motion constraints, refine, learn, replan.

The paper's claim is that encoding grasp, placement and kinematic constraints as symbols is
far faster than planning without them and repairing the plan afterwards. This module is the
"afterwards": the scheme of Srivastava et al. (2014, "Combined task and motion planning
through an extensible planner-independent interface layer", ICRA), built from utamp's own
parts so that only the method differs.

1. **Plan** on a domain of objects and supports alone (``_domain_text()``): pick an object
   off what it stands on or out of a space, put it on a support or into an empty space,
   clean and cook; the task's size rule (``can-support``) and hand-room cells (``room``)
   stay, since they are rules of the task, not motion constraints. The planner is utamp's
   (the same search, the same encoding as U-TAMP's scene pipeline).
2. **Refine** each action in order, in the simulator: a pick tries the task's grasps (those
   whose palm faces the robot first, then the sides; never one whose palm is opposite the
   object's base side, the kinematic rule U-TAMP's ``Kin`` encodes), a place tries the
   task's placements onto the support, or the space's centre. Each candidate is executed
   by the simulator's own checks (motion, collision at 4 mm, grasp, placement, support)
   from the state the refined prefix left; a failed candidate is undone. When an action
   has no candidate that passes, the previous pick is tried with its other grasps
   (backtracking over one choice: a grasp decides how a place can be made).
3. **Learn** from what failed, in terms that generalise (a place in the way of an object or
   of another place, not a pose): the places where the objects the failed checks ran into
   stood, at the start or where the plan had put them, must be free before that object is
   picked, or before anything is put on that support or into that space (the domain gets
   a guarded pick or place action for it, which requires those places ``clear`` or
   ``empty``); where nothing was in the way, never. Then plan again from the start.

It returns a :class:`~utamp.execution.solution.Solution` of U-TAMP steps (the refined
grasps and placements), whose TAMP actions the simulator verifies like any other, or a
status saying why there is none within the limits.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from importlib import resources

from ..domains import vocabulary as V
from ..errors import UnsupportedFeature
from ..execution.problem import UTampTask, utamp_task
from ..execution.solution import Solution, plan_solution
from ..execution.solve import SCENE_ENCODING
from ..execution.tamp import TampCursor
from ..execution.trajectory import spline_trajectory
from ..geometry import isopposite, legal_grasps
from ..geometry.perception import base_side_of
from ..scene.model import Scene
from ..search import solve
from ..search.plan import Step
from ..sim.checks import CHECKS, Checks


def _domain_text() -> str:
    """The abstract domain (``agnostic.pddl``): ``CONSTANTS`` and ``BLOCKER_ACTIONS`` are
    filled in per round."""
    return resources.files("utamp.baselines").joinpath("agnostic.pddl").read_text()

# an object or a support something was found in the way of: its own actions, which need
# the places found in the way free (their ``clear``/``empty``: no new fluent to keep right)
_GUARDED_PICK = """  (:action pick-guard{n} :parameters (?o ?s)
    :precondition (and (handempty) (guard{n} ?o ?s) (on ?o ?s) (clear ?o) {free})
    :effect (and (holding ?o) (clear ?s) (not (on ?o ?s)) (not (handempty))))
"""
_GUARDED_PICK_SPACE = """  (:action pick-space-guard{n} :parameters (?o ?s)
    :precondition (and (handempty) (guard{n} ?o ?s) (in ?o ?s) (clear ?o) {free})
    :effect (and (holding ?o) (empty ?s) (not (in ?o ?s)) (not (handempty))))
"""
_GUARDED_PLACE = """  (:action place-guard{n} :parameters (?o ?s)
    :precondition (and (holding ?o) (guard{n} ?o ?s) (clear ?s) {fits} {free})
    :effect (and (on ?o ?s) (handempty) (not (clear ?s)) (not (holding ?o))))
"""
_GUARDED_PLACE_SPACE = """  (:action place-space-guard{n} :parameters (?o ?s)
    :precondition (and (holding ?o) (guard{n} ?o ?s) (empty ?s) (not {room}) {free})
    :effect (and (in ?o ?s) (handempty) (not (empty ?s)) (not (holding ?o))))
"""


@dataclass
class Settings:
    """The baseline's budget, stated in every report."""

    rounds: int = 40                 # plan-refine-learn rounds
    candidates: int = 400            # simulator checks of candidate actions, in all
    search_limit: float = 10.0       # seconds per symbolic search


@dataclass
class Learned:
    """Places (supports, spaces) found in the way: of picking an object from where it
    stands (keyed by object and place), of putting something on a support or into a space
    (keyed by that place). An entry with no places: never possible."""

    pick: dict[tuple[str, str], set[str]] = field(default_factory=dict)
    place: dict[str, set[str]] = field(default_factory=dict)

    def count(self) -> int:
        return sum(len(v) or 1 for v in self.pick.values()) + \
            sum(len(v) or 1 for v in self.place.values())


_MODE_DROPS = {"support": ("pick-space", "place-space"), "container": ("pick", "place"),
               "hybrid": ()}


def _for_mode(domain: str, mode: str) -> str:
    """The agnostic domain with the actions of ``mode`` only, as utamp.pddl's modes."""
    def kind(name: str) -> str:
        for k in ("pick-space", "place-space", "pick", "place"):
            if name == k or name.startswith(k + "-"):
                return k
        return name
    parts = domain.split("  (:action ")
    keep = [parts[0]] + [p for p in parts[1:]
                         if kind(p.split()[0]) not in _MODE_DROPS.get(mode, ())]
    return "  (:action ".join(keep)


def abstract_problem(scene: Scene, task: UTampTask, learned: Learned) -> tuple[str, str]:
    """The agnostic domain and problem for ``scene`` with what was learned so far."""
    facts = task.percept.facts
    objects = sorted({b.name for b in scene.boxes})
    movable = sorted(i.name for i in scene.items if i.kind == "object")
    spaces = {i.name for i in scene.items if i.kind == "space"}
    tags = {i.name: i.tags for i in scene.items}
    init = ["(handempty)"]
    init += [f"(movable {o})" for o in movable]
    init += [f"(guarded {o} {x})" for o, x in learned.pick]
    init += [f"(plain-at {x})" for x in objects if x not in learned.place]
    on, under, inside = (V.relations(facts, p) for p in (V.ON, V.UNDER, V.IN))
    carrying = {s for s, o in on.items() if o in movable}
    init += [f"(clear {o})" for o in movable if o not in carrying]
    init += [f"(space {s})" for s in sorted(spaces)]
    init += [f"(on {o} {s})" for o, s in under.items() if s != V.AIR and o in movable]
    init += [f"(empty {s})" if o == V.AIR else f"(in {o} {s})"
             for s, o in inside.items() if s in spaces]
    init += [f"(clear {s})" for s, o in on.items() if o == V.AIR and s not in spaces]
    init += [str(f) for f in facts if len(f) == 3 and f == V.can_support(f[1], f[2])]
    for name, t in tags.items():
        init += [str(build(name)) for tag, build in ((V.ROOM_TAG, V.room),
                                                     (V.DISHWASHER_TAG, V.dishwasher),
                                                     (V.MICROWAVE_TAG, V.microwave))
                 if tag in t]
    goal = []
    for a in task.goal_atoms:
        fact = V.Fact.parse(a)
        rest, held = V.relations([fact], V.UNDER), V.relations([fact], V.IN)
        if len(fact) == 3 and fact == V.resting_on(fact[1], fact[2]):
            rest = {fact[1]: fact[2]}
        if V.is_on_table(a):
            raise UnsupportedFeature("the constraint-agnostic baseline plans no goal on a "
                                     "table ('A on <table>'); use --method utamp",
                                     "--method agnostic")
        if rest:
            goal += [f"(on {o} {s})" for o, s in rest.items()]
        elif held.get(V.HAND) == V.AIR:
            goal.append("(handempty)")
        elif held:
            goal += [f"(in {o} {s})" for s, o in held.items()]
        elif fact.pred in V.PROCESS_GOALS:
            goal.append(a)
    def free(places) -> str:
        return " ".join(f"(empty {x})" if x in spaces else f"(clear {x})"
                        for x in sorted(places))
    acts, guards = "", []
    for n, ((o, x), places) in enumerate(sorted(learned.pick.items())):
        if places:                               # none: never picked from there again
            guards.append(f"(guard{n} {o} {x})")
            acts += (_GUARDED_PICK_SPACE if x in spaces else _GUARDED_PICK).format(
                n=n, free=free(places))
    m = len(learned.pick)
    for n, (x, places) in enumerate(sorted(learned.place.items()), start=m):
        if places:
            guards += [f"(guard{n} {o} {x})" for o in movable]
            acts += (_GUARDED_PLACE_SPACE if x in spaces else _GUARDED_PLACE).format(
                n=n, free=free(places), fits=V.can_support("?s", "?o"), room=V.room("?s"))
    init += guards
    preds = " ".join(f"(guard{n} ?o ?s)" for n in range(m + len(learned.place)))
    named = sorted({p for v in (*learned.pick.values(), *learned.place.values()) for p in v})
    domain = _for_mode(_domain_text(), scene.task.mode).replace("BLOCKER_ACTIONS", acts) \
        .replace("GUARD_PREDICATES", preds).replace(
            "CONSTANTS", f"  (:constants {' '.join(named)})" if named else "")
    rest = [o for o in objects if o not in set(named)]
    problem = (f"(define (problem {scene.name}-agnostic) (:domain agnostic)\n"
               f"  (:objects {' '.join(rest)})\n  (:init {' '.join(sorted(set(init)))})\n"
               f"  (:goal (and {' '.join(goal)})))\n")
    return domain, problem


# ------------------------------------------------------------------------- refinement


def _utamp_step(name: str, **roles) -> Step:
    """A U-TAMP step from roles; the parameters no geometry reads are filled in."""
    params = V.parameters(name)
    value = {p: V.AIR for p in params}
    value.update({"?o1-force": V.ON, "?o1-base": V.ON, "?o2-base": V.ON}, **roles)
    return Step(name, tuple(value[p] for p in params))


def _pick_step(kind: str, obj: str, support: str, grasp) -> Step:
    if kind == "pick-space":
        return _utamp_step("pick-space", **{"?o1": obj, "?o2": support, "?o1-h-p": grasp[0],
                                            "?o1-h-f1": grasp[1], "?o1-h-f2": grasp[2]})
    return _utamp_step("pick", **{"?o1": obj, "?o2": support, "?o1-o2": V.UNDER,
                                  "?o2-o1": V.ON, "?o1-h-p": grasp[0], "?o1-h-f1": grasp[1],
                                  "?o1-h-f2": grasp[2]})


def _place_step(kind: str, obj: str, support: str, grasp, placement) -> Step:
    if kind == "place-space":
        return _utamp_step("place-space", **{"?o1": obj, "?o2": support,
                                             "?o1-h-p": grasp[0], "?o1-h-f1": grasp[1],
                                             "?o1-h-f2": grasp[2]})
    return _utamp_step("place", **{"?o1": obj, "?o2": support, "?o1-o2": placement[0],
                                   "?o2-o1": placement[1], "?o1-h-p": grasp[0],
                                   "?o1-h-f1": grasp[1], "?o1-h-f2": grasp[2]})


_OPPOSITE = dict(isopposite())


class _Refiner:
    """Runs candidate actions through the simulator's checks from the refined prefix."""

    def __init__(self, scene: Scene, percept, settings: Settings):
        self.scene = scene
        # the floating hand's checks: refining with the arm is not done here (docs/arm.md)
        self.state = Checks(scene, 0.004, False, arm=False)
        self.steps: list[Step] = []
        self.hand = None
        self.cursor = TampCursor(scene)       # where the refined prefix left the plan
        self.actions = 0                      # TAMP actions in the refined prefix
        self.tried = 0
        self.settings = settings
        self.boxes = {b.name: b for b in scene.boxes}
        self.grasps = list(scene.task.grasps or legal_grasps())
        self.placed: dict[str, str] = {}      # object -> where this refinement put it
        self.start_place = {o: s for o, s in V.relations(percept.facts, V.UNDER).items()
                            if s != V.AIR}
        self.start_place.update(percept.absorbed)

    def snapshot(self):
        st, w = self.state, self.state.world
        return (dict(w.poses), w.active.copy(), st.held, st.opening, set(st.facts),
                st.snapshot, list(self.steps), self.hand, self.cursor, self.actions)

    def restore(self, snap) -> None:
        st, w = self.state, self.state.world
        (poses, active, st.held, st.opening, facts, st.snapshot, steps, self.hand,
         self.cursor, self.actions) = snap
        st.facts, self.steps = set(facts), list(steps)
        for n, p in poses.items():
            if w.poses[n] is not p:
                w.move(n, p)
        w.active[:] = active

    def attempt(self, step: Step):
        """Execute ``step`` after the prefix; None when it passed (kept), else the
        failure (undone)."""
        self.tried += 1
        snap = self.snapshot()
        self.steps.append(step)
        self.state.start_plan(0, self.steps)
        cursor = self.cursor.copy()
        actions = cursor.advance(len(self.steps) - 1, step)
        hand = self.hand if self.hand is not None else actions[0].hand_start
        for a in actions:
            traj = spline_trajectory(list(a.via), 50) if a.kind in ("moveF", "moveH") \
                else None
            f, hand = CHECKS[V.PRIMITIVE_CHECKS[a.kind]](self.state, self.actions, a, traj,
                                                         hand)
            if f is not None:
                self.restore(snap)
                return f
        self.hand, self.cursor = hand, cursor
        self.actions += len(actions)
        return None

    def pick_candidates(self, obj: str):
        """The task's grasps, palm towards the robot first, none against Kin."""
        box = self.boxes[obj]
        pose = self.state.world.poses[obj]
        here = type(box)(box.name, box.size, pose, box.kind)
        base = base_side_of(here, self.scene.robot_base, self.scene.robot.rail)
        ok = [g for g in self.grasps if g[0] != _OPPOSITE[base]]
        return sorted(ok, key=lambda g: (g[0] != base, g))


def solve_agnostic(scene: Scene, *, time_limit: float | None = 60.0,
                   settings: Settings | None = None, progress: bool = False) -> Solution:
    """Plan ``scene``'s task without motion constraints and refine it (module docstring).
    ``Solution.stats`` says how: rounds, candidate checks, facts learned, the settings."""
    settings = settings or Settings()
    t0 = time.perf_counter()
    deadline = None if time_limit is None else t0 + time_limit
    task = utamp_task(scene)
    learned = Learned()
    stats = {"method": "agnostic", "rounds": 0, "candidates": 0, "learned": 0,
             "settings": {"rounds": settings.rounds, "candidates": settings.candidates,
                          "search_limit": settings.search_limit}, "search_s": 0.0,
             "refine_s": 0.0}
    status, reason = "timeout", "the round limit was reached"
    steps: list[Step] | None = None
    for _ in range(settings.rounds):
        stats["rounds"] += 1
        left = None if deadline is None else deadline - time.perf_counter()
        if left is not None and left <= 0:
            reason = "the time limit was reached"
            break
        d, p = abstract_problem(scene, task, learned)
        ts = time.perf_counter()
        res = solve(d, p, time_limit=min(settings.search_limit, left or settings.search_limit),
                    encoding=SCENE_ENCODING)
        stats["search_s"] += time.perf_counter() - ts
        if not res.solved:
            status = "unsolvable" if res.status == "unsolvable" else res.status
            reason = (f"the abstract task is {res.status} with {learned.count()} learned "
                      "facts")
            break
        tr = time.perf_counter()
        steps, failure = _refine(scene, task.percept, res.steps, learned, settings, stats)
        stats["refine_s"] += time.perf_counter() - tr
        if steps is not None:
            status, reason = "solved", ""
            break
        if failure == "budget":
            reason = "the candidate budget was spent"
            break
        if progress:
            print(f"[agnostic] round {stats['rounds']}: {failure}; "
                  f"{learned.count()} facts learned", flush=True)
    stats["learned"] = learned.count()
    stats["total_s"] = time.perf_counter() - t0
    if status != "solved":
        stats["reason"] = reason
        out = plan_solution(scene, task, None, status=status)
    else:
        out = plan_solution(scene, task, steps)
    out.stats.update(stats, plan_length=len(out.steps))
    return out


def _refine(scene: Scene, percept, plan: list[Step], learned: Learned, settings: Settings,
            stats: dict) -> tuple[list[Step] | None, str]:
    """Refine the abstract ``plan`` into U-TAMP steps, or learn why not."""
    r = _Refiner(scene, percept, settings)
    held: tuple[str, tuple] | None = None
    pick_choices: list | None = None     # (snapshot, remaining grasps, kind, obj, support)
    k = 0
    while k < len(plan):
        s = plan[k]
        name, args = s.name, s.args
        if r.tried >= settings.candidates - stats["candidates"]:
            stats["candidates"] += r.tried
            return None, "budget"
        if name.startswith("pick"):
            kind, obj, sup = _read_pick(name, args)
            cands = r.pick_candidates(obj)
            snap = r.snapshot()
            hits, done = set(), False
            for i, g in enumerate(cands):
                f = r.attempt(_pick_step(kind, obj, sup, g))
                if f is None:
                    held, done = (obj, g), True
                    pick_choices = [snap, list(cands[i + 1:]), kind, obj, sup]
                    break
                hits |= _others(f, obj)
            if not done:
                stats["candidates"] += r.tried
                _learn(learned, r, hits, learned.pick, (obj, sup))
                return None, f"no grasp of {obj} passes" + (f" ({', '.join(sorted(hits))} in "
                                                           "the way)" if hits else "")
        elif name.startswith("place"):
            name, obj, sup = _read_place(name, args)
            placements = [None] if name == "place-space" else list(
                scene.task.placements or [(V.UNDER, V.ON)])
            hits, done = set(), False
            for pl in placements:
                f = r.attempt(_place_step(name, obj, sup, held[1], pl))
                if f is None:
                    done = True
                    break
                hits |= _others(f, obj)
            if not done and pick_choices is not None and _repick(r, pick_choices):
                held = (pick_choices[3], _grasp_of(r.steps[-1]))
                continue                        # the place again, with the other grasp
            if not done:
                stats["candidates"] += r.tried
                _learn(learned, r, hits, learned.place, sup)
                return None, f"no way to put {obj} on {sup} passes" + (
                    f" ({', '.join(sorted(hits))} in the way)" if hits else "")
            held, pick_choices = None, None
            r.placed[obj] = sup
        else:                                   # clean, cook: the process check
            f = r.attempt(Step(name, (args[0], args[1], V.ON)))
            if f is not None:
                stats["candidates"] += r.tried
                return None, f"{name} of {args[0]} fails: {f.detail}"
        k += 1
    stats["candidates"] += r.tried
    return list(r.steps), ""


def _learn(learned: Learned, r: _Refiner, hits: set[str], facts: dict, target) -> None:
    """What a failure teaches: the places where the objects in the way stood (at the start,
    or where this plan had put them) are in the way of ``target`` (an object to pick, a
    place to put something); with nothing in the way, ``target`` is never possible."""
    places = facts.setdefault(target, set())
    own = {target} if isinstance(target, str) else set(target)
    for h in hits:
        where = r.placed.get(h) or r.start_place.get(h)
        if where is not None and where not in own:
            places.add(where)


def _read_place(name: str, args: tuple[str, ...]) -> tuple[str, str, str]:
    """(kind, object, support) of an abstract place, the guarded ones included."""
    return ("place-space" if name.startswith("place-space") else "place"), args[0], args[1]


def _read_pick(name: str, args: tuple[str, ...]) -> tuple[str, str, str]:
    """(kind, object, support) of an abstract pick, the guarded ones included."""
    return ("pick-space" if name.startswith("pick-space") else "pick"), args[0], args[1]


def _grasp_of(step: Step) -> tuple[str, str, str]:
    return V.read_step(step.name, step.args).grasp


def _repick(r: _Refiner, choices: list) -> bool:
    """Undo the last pick and take the object with the next grasp that passes; False when
    none is left."""
    snap, rest, kind, obj, sup = choices
    while rest:
        g = rest.pop(0)
        r.restore(snap)
        if r.attempt(_pick_step(kind, obj, sup, g)) is None:
            return True
    r.restore(snap)
    return False


def _others(failure, obj: str) -> set[str]:
    """The objects a failed check ran into, other than the hand and ``obj``."""
    return {o for o in failure.objects if not o.startswith("hand") and o != obj}

