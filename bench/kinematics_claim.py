"""The paper's claim about kinematics, measured with the Panda: do ``base`` and
``isopposite`` keep the grasps and placements a plan may choose within the arm's reach?

    python3 bench/kinematics_claim.py [--random 60] [--plans 30] [--seed 0]
        -> docs/kinematics.md, docs/kinematics.json

The domain's Kin test (utamp/domains/utamp.pddl): a grasp whose palm lies on the side
opposite the object's ``base`` side (the side nearest the robot) is not allowed; after a
place, the same test on the side that will face the robot (``base2base``). Here, for every
object of a scene and each of the 24 grasps whose palm and finger parts are free (nothing
touches them: perception's ``oc ... air``), the grasp and pre-grasp poses are tried with the
arm (IK with restarts, within the joint limits, 1 mm and 1 degree), and the grasp pose for
collisions of the arm's links with the scene. For placements: each object, each support it
could stand on upright (under/on, on a free top), each grasp: the place and pre-place poses,
the Kin test read on the side of the placed object nearest the robot. The share reachable is
reported for the poses the filter lets through and for those it removes, and a proposed
extra static test, ``near``: the pose's grasp target within ``NEAR`` of the shoulder.

Scenes: the paper's two tasks laid out for the Panda (on their rail, the base level with the
object), the five benchmark problems of Lagriffoul et al. and the paper's tasks as shipped
(laid out for the floating hand) with the Panda moved onto a rail 60 cm in front of their
objects on the same 15 cm carriage, and random tables: boxes of random sizes (3-10 cm,
upright, random yaw) 35-85 cm in front of a fixed Panda.

Plans: random two-block stacking tasks on those tables, solved with the domain as it is,
with the Kin tests removed, and with the stricter proposal (the palm on the base side or on
top: ``[task] kin = "base-or-top"``), executed with the arm: how many execute as planned,
how many after the closed loop denied what the arm could not do and planned again
(utamp.run.loop), and which check fails otherwise.
"""

from __future__ import annotations

import argparse
import json
import re
import sys
import time
from collections import Counter
from dataclasses import replace
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent
sys.path.insert(0, str(ROOT))

from utamp.arm.follow import Arm  # noqa: E402
from utamp.domains import vocabulary as V  # noqa: E402
from utamp.geometry import (  # noqa: E402
    hand_pose_grasping,
    legal_grasps,
    object_pose_placed,
    perceive,
    pre_grasp_pose,
    pre_place_pose,
)
from utamp.geometry.parts import opposite  # noqa: E402
from utamp.geometry.perception import base_side_of, up_side_of  # noqa: E402
from utamp.scene import load_scene, scene_path  # noqa: E402
from utamp.scene.model import Robot  # noqa: E402
from utamp.sim.checks import solids_of  # noqa: E402
from utamp.sim.world import TOLERANCE  # noqa: E402

UP = np.array([0.0, 0.0, 1.0])
NEAR = 0.75          # metres from the shoulder to the grasp target: the proposed bound
CARRIAGE = 0.15      # the Panda's base above the table, as in the -panda layouts
STANDOFF = 0.6       # the rail's distance in front of the nearest objects

KIN = re.compile(r"\(not \(isopposite \?o([12])-base \?o1-h-p\)\)")
PANDA_SCENES = ["green-blocks-panda", "dinner-for-two-panda"]
FLOATING = ["green-blocks", "dinner-for-two", "hanoi", "blocks-world", "sort-clutter",
            "non-monotonic", "kitchen"]


def on_a_rail(scene):
    """The scene with the Panda on a rail ``STANDOFF`` in front of its objects (towards
    the old robot base), on the carriage, along the y of its objects."""
    objs = np.array([i.pose.position for i in scene.of_kind("object")])
    side = np.sign(scene.robot_base[0] - objs[:, 0].mean()) or 1.0
    front = objs[:, 0].max() if side > 0 else objs[:, 0].min()
    base = np.array([front + side * STANDOFF, 0.0, CARRIAGE])
    rail = (float(objs[:, 1].min()), float(objs[:, 1].max()))
    return replace(scene, robot_base=base, robot=Robot("panda", rail))


def random_table(rng, n: int, name: str = "random"):
    """A table with ``n`` upright boxes 35-85 cm in front of a Panda on its carriage; b0
    (3-6 cm wide) is to go onto b1 (8-10 cm wide)."""
    lines = [f'[scene]\nname = "{name}"\nrobot_base = [0.0, 0.0, {CARRIAGE}]\n',
             '[robot]\nmodel = "panda"\n',
             '[task]\nmode = "support"\n'            # every legal grasp allowed
             'placements = [["under", "on"]]\ngoal = ["b0 on b1", "hand empty"]\n',
             '[[table]]\nname = "table"\nsize = [1.2, 1.6, 0.05]\n'
             'position = [0.45, 0.0, -0.025]\n']
    placed: list[tuple[float, float, float]] = []
    k = 0
    while k < n:
        r, a = rng.uniform(0.35, 0.85), rng.uniform(-1.0, 1.0)
        x, y = r * np.cos(a), r * np.sin(a)
        size = np.round(rng.uniform(0.03, 0.10, 3), 3)
        if k == 0:                      # the block to stack: within the gripper's span
            size[:2] = np.round(rng.uniform(0.03, 0.06, 2), 3)
        elif k == 1:                    # its support: a top large enough to hold it
            size[:2] = np.round(rng.uniform(0.08, 0.10, 2), 3)
        rad = float(np.hypot(*size[:2]))
        if abs(y) > 0.75 or x - rad < -0.15 or any(
                np.hypot(x - px, y - py) < rad + pr + 0.1 for px, py, pr in placed):
            continue
        placed.append((x, y, rad))
        lines.append(f'[[object]]\nname = "b{k}"\nsize = [{size[0]:.3f}, {size[1]:.3f}, '
                     f'{size[2]:.3f}]\nposition = [{x:.3f}, {y:.3f}, {size[2] / 2}]\n'
                     f'rpy = [0.0, 0.0, {rng.uniform(-np.pi, np.pi):.3f}]\n')
        k += 1
    return load_scene("\n".join(lines))


FILTERS = ("Kin", "Kin + near", "base or top")


class Tally:
    """Poses counted by whether each filter lets them through and whether they are
    usable (reachable, and free of arm-link collisions at the pose)."""

    def __init__(self):
        self.c = Counter()

    def add(self, passes: dict[str, bool], reach: bool, free: bool):
        usable = reach and free
        self.c["all"] += 1
        self.c["reach"] += reach
        self.c["usable"] += usable
        for name in FILTERS:
            self.c[name, passes[name]] += 1
            self.c[name, passes[name], "usable"] += usable

    def row(self) -> dict:
        c = self.c

        def share(a, b):
            return c[a] / c[b] if c[b] else None
        out = {"poses": c["all"], "reachable": c["reach"], "usable": c["usable"]}
        for name in FILTERS:
            out[name] = {"through": c[name, True],
                         "usable_through": share((name, True, "usable"), (name, True)),
                         "usable_removed": share((name, False, "usable"), (name, False)),
                         "usable_kept": c[name, True, "usable"] / c["usable"]
                         if c["usable"] else None}
        return out


def _reach(arm: Arm, poses) -> tuple[bool, bool, bool]:
    """Both poses within reach; the first free of arm-link collisions; the first near."""
    ok = True
    q = None
    for p in poses:
        arm._at(arm.bases(p.position[None])[0])
        r = arm.panda.ik(p)
        ok = ok and r.reached
        if q is None:
            q = r.q
    free = False
    if ok and arm.obstacles is not None:
        arm._at(arm.bases(poses[0].position[None])[0])
        arm.panda.set_q(q, 0.08)
        free = arm.obstacles.deepest(TOLERANCE) is None
    near = arm.panda.shoulder_distance(poses[0]) <= NEAR
    return ok, free, near


def _passes(palm: str, base: str, top: str, near: bool) -> dict[str, bool]:
    """The paper's Kin (the palm not opposite the base side), Kin with the proposed reach
    bound, and the stricter proposal: the palm on the base side or on top."""
    kin = palm != opposite(base)
    return {"Kin": kin, "Kin + near": kin and near, "base or top": palm in (base, top)}


def measure_scene(scene, grasps: Tally, places: Tally) -> None:
    arm = Arm(scene, solids_of(scene))
    try:
        facts = perceive(scene).facts
        boxes = {b.name: b for b in scene.boxes}
        objects = [b for b in scene.boxes if b.kind == "object"]
        arm.sync({b.name: b.pose for b in objects}, {})
        for o in objects:
            bside = base_side_of(o, scene.robot_base, scene.robot.rail)
            free = [p for p in V.SIDES if V.oc(p, o.name, V.AIR) in facts]
            for g in legal_grasps():
                if not all(p in free for p in g):
                    continue
                hand = hand_pose_grasping(o.pose, g, o.size)
                pre = pre_grasp_pose(o.pose, g, o.size)
                ok, clear, near = _reach(arm, (hand, pre))
                grasps.add(_passes(g[0], bside, up_side_of(o, UP, 1.0), near), ok, clear)
            # upright placements on other objects' and supports' free tops
            for s in boxes.values():
                if s.name == o.name or s.kind == "space" or \
                        V.oc(V.ON, s.name, V.AIR) not in facts:
                    continue
                target = object_pose_placed(s.pose, (V.UNDER, V.ON), o.size, s.size)
                placed = replace(o, pose=target)
                after = base_side_of(placed, scene.robot_base, scene.robot.rail)
                top = up_side_of(placed, UP, 1.0)
                for g in legal_grasps():
                    if V.UNDER in g:            # the bottom rests on the support
                        continue
                    hand = hand_pose_grasping(target, g, o.size)
                    pre = pre_place_pose(s.pose, (V.UNDER, V.ON), g, o.size, s.size)
                    ok, clear, near = _reach(arm, (hand, pre))
                    places.add(_passes(g[0], after, top, near), ok, clear)
    finally:
        arm.close()


def no_kin(domain: str) -> str:
    """The domain without its Kin tests (the palm not opposite the base side) in every
    action the task's mode keeps; checked gone."""
    out, n = KIN.subn("", domain)
    assert n and "-base ?o1-h-p" not in out, "the domain's Kin tests changed"
    return out


def plans(rng, n: int) -> dict:
    """Random stacking tasks, solved with the domain as it is, without Kin and with the
    stricter proposal, each plan executed with the arm."""
    from utamp.execution import plan_solution
    from utamp.execution.problem import utamp_task
    from utamp.run import execute
    from utamp.search import solve
    out = {name: Counter() for name in ("with Kin", "without Kin", "base or top")}
    for k in range(n):
        scene = random_table(rng, int(rng.integers(3, 6)), f"stack{k}")
        print(f"plans: {scene.name}", file=sys.stderr, flush=True)
        task = utamp_task(scene)
        strict = utamp_task(replace(scene, task=replace(scene.task, kin="base-or-top")))
        for label, (dom, prob) in (("with Kin", (task.domain, task.problem)),
                                   ("without Kin", (no_kin(task.domain), task.problem)),
                                   ("base or top", (strict.domain, strict.problem))):
            c = out[label]
            c["tasks"] += 1
            res = solve(dom, prob, time_limit=20, encoding="strips")
            if not res.solved:
                c[f"not solved: {res.status}"] += 1
                continue
            sol = plan_solution(scene, task, res.steps)
            r = execute(scene, sol)
            n = len(r.arm_replans)
            c["executes as planned" if r.ok and not n else
              f"executes after {n} arm replan{'s' if n > 1 else ''}" if r.ok else
              f"fails: {r.failure.check}"] += 1
            c["arm replans"] += n
    return {k: dict(v) for k, v in out.items()}


def pct(x) -> str:
    return "–" if x is None else f"{100 * x:.0f}%"


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--random", type=int, default=60, help="random tables (5 boxes each)")
    ap.add_argument("--plans", type=int, default=30, help="random stacking tasks")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--out", type=Path, default=ROOT / "docs")
    args = ap.parse_args()
    t0 = time.perf_counter()
    rows = []
    groups = [("paper tasks, Panda layouts", [load_scene(scene_path(n))
                                              for n in PANDA_SCENES]),
              ("shipped scenes, Panda on a rail in front", [on_a_rail(load_scene(scene_path(n)))
                                                           for n in FLOATING])]
    rng = np.random.default_rng(args.seed)
    groups.append((f"random tables ({args.random})",
                   [random_table(rng, 5, f"t{k}") for k in range(args.random)]))
    for label, scenes in groups:
        g, p = Tally(), Tally()
        for sc in scenes:
            print(f"{label}: {sc.name}", file=sys.stderr, flush=True)
            measure_scene(sc, g, p)
        rows.append({"group": label, "scenes": [s.name for s in scenes],
                     "grasps": g.row(), "placements": p.row()})
    plan_rows = plans(rng, args.plans)
    data = {"near_m": NEAR, "seed": args.seed, "rows": rows, "plans": plan_rows,
            "seconds": time.perf_counter() - t0,
            "command": "python3 bench/kinematics_claim.py " + " ".join(sys.argv[1:])}
    (args.out / "kinematics.json").write_text(json.dumps(data, indent=1) + "\n")
    (args.out / "kinematics.md").write_text(report(data))
    print(f"wrote {args.out / 'kinematics.md'} ({data['seconds']:.0f} s)", file=sys.stderr)
    return 0


def report(d: dict) -> str:
    head = ("| scenes | poses | usable | filter | lets through | usable among them | "
            "usable among those removed | usable kept |\n|---|---|---|---|---|---|---|---|\n")

    def table(kind: str) -> str:
        out = head
        for r in d["rows"]:
            x = r[kind]
            usable = x["usable"] / x["poses"] if x["poses"] else None
            for k, f in enumerate(FILTERS):
                lead = f"| {r['group']} | {x['poses']} | {pct(usable)} |" if k == 0 \
                    else "| | | |"
                out += (f"{lead} {f} | {x[f]['through']} | {pct(x[f]['usable_through'])} | "
                        f"{pct(x[f]['usable_removed'])} | {pct(x[f]['usable_kept'])} |\n")
        return out
    plans_t = "| domain | tasks | outcome |\n|---|---|---|\n" + "".join(
        f"| {k} | {v.get('tasks', 0)} | "
        + ", ".join(f"{n}: {c}" for n, c in sorted(v.items()) if n != "tasks") + " |\n"
        for k, v in d["plans"].items())
    return TEMPLATE.format(grasps=table("grasps"), places=table("placements"),
                           plans=plans_t, near=d["near_m"], command=d["command"],
                           seconds=d["seconds"])


TEMPLATE = """# The paper's kinematic claim, measured with the Panda

Generated by `{command}` ({seconds:.0f} s); the figures are in `docs/kinematics.json`.
How the poses are drawn and judged: the docstring of `bench/kinematics_claim.py`.
"Usable": both poses (grasp and pre-grasp, or place and pre-place) within the arm's reach
inside its joint limits, to 1 mm and 1°, and at the grasp or place pose no link of the arm
in the table, a support or an object. "near": the proposed extra test, the grasp target
within {near} m of the shoulder.

## Grasps

{grasps}
## Placements (upright, on a free top)

{places}
## Plans on random tables (stack b0 on b1), executed with the Panda

{plans}
"base or top" is `[task] kin = "base-or-top"` (docs/scenes.md); "with Kin" the paper's test,
the default; "without Kin" the domain with its Kin tests removed. "arm replans" counts the
times the closed loop denied what the arm could not do and planned again (docs/arm.md).
"""


if __name__ == "__main__":
    raise SystemExit(main())
