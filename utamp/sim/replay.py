"""An execution as one self-contained HTML page: the scene in 3D, moving in time.

``write_html(scene, report, path)`` (``utamp simulate SCENE --html FILE``) writes the
table, supports, container spaces, objects, the hand and the arm's links, sample by
sample, with play, pause and a timeline to scrub; the plan's steps in the paper's notation
beside it, the current one marked; pushes and replans marked on the timeline; a failure
shown where and when it happened, with the report's line. three.js (r147, MIT; vendored
in ``viewer/``) and the page's own script are inlined, so the file opens with no network.

The report must have been recorded (``execute(..., record=True)``): its frames are the
samples. Long executions are thinned to at most ``MAX_FRAMES`` frames, keeping the first
and last of every action.
"""

from __future__ import annotations

import json
import re
from importlib import resources

import numpy as np

from ..domains.vocabulary import ROOM_TAG
from ..geometry import Pose
from ..scene.model import Scene
from .checks import solids_of
from .hand import hand_parts
from .render import ARM, HAND, _arm_points, _colour
from .report import Report

MAX_FRAMES = 2500

__all__ = ["MAX_FRAMES", "replay_data", "write_html"]


def _m(p: Pose) -> list[float]:
    """A pose as 12 numbers: position, then the rotation row by row (0.1 mm, 1e-4)."""
    return [round(float(v), 4) for v in (*p.position, *p.rotation.ravel())]


def _thin(frames: list, limit: int) -> list[int]:
    """Indices of the frames to keep: every action's first and last, and evenly between."""
    n = len(frames)
    if n <= limit:
        return list(range(n))
    keep = {0, n - 1}
    for i in range(1, n):
        if (frames[i].plan, frames[i].action) != (frames[i - 1].plan, frames[i - 1].action):
            keep |= {i - 1, i}
    keep |= set(np.linspace(0, n - 1, max(2, limit - len(keep))).round().astype(int).tolist())
    return sorted(keep)


def replay_data(scene: Scene, report: Report, max_frames: int = MAX_FRAMES) -> dict:
    """What the page shows, as plain JSON-able data."""
    tags = {i.name: i.tags for i in scene.items}
    size = {i.name: i.size for i in scene.items}
    statics = []
    for b, kind in solids_of(scene):
        if kind == "object":
            continue
        statics.append({"name": b.name, "kind": kind, "size": b.size.round(4).tolist(),
                        "m": _m(b.pose),
                        "colour": _colour(kind, tags.get(b.name.split("/")[0], ()))})
    for s in scene.of_kind("space"):
        if ROOM_TAG not in s.tags:
            statics.append({"name": s.name, "kind": "space", "size": s.size.round(4).tolist(),
                            "m": _m(s.box().pose), "colour": "#555555"})
    objects = {i.name: {"size": i.size.round(4).tolist(), "colour": _colour("object", i.tags)}
               for i in scene.items if i.kind == "object"}
    # the steps of every executed plan, one list; a frame points into it
    steps, offset = [], []
    for k, sol in enumerate(report.solutions):
        offset.append(len(steps))
        steps += [{"plan": k, "text": t} for t in sol.paper_plan()]
    hands: dict[tuple, int] = {}
    hand_table: list = []
    frames = []
    last_objects: dict[str, list[float]] = {}
    keep = _thin(report.frames, max_frames)
    for i in keep:
        f = report.frames[i]
        held = f.held[0] if f.held else None
        grasp = f.grasp if held else None            # empty: the fingers open to 8 cm
        key = (grasp, tuple(np.round(size[held], 4)) if held else None)
        if key not in hands:
            hands[key] = len(hand_table)
            hand_table.append([[p.size.round(4).tolist(), _m(p.offset)]
                               for p in hand_parts(grasp, size[held] if held else None)])
        sol = report.solutions[f.plan] if f.plan < len(report.solutions) else None
        step = (offset[f.plan] + sol.actions[f.action].step
                if sol is not None and f.action < len(sol.actions) else None)
        now = {n: _m(p) for n, p in f.objects.items()}
        if held:
            now[held] = _m(f.held[1])
        changed = {n: m for n, m in now.items() if last_objects.get(n) != m}
        last_objects.update(changed)
        arm = _arm_points(scene, f.arm_q, f.arm_base)
        frames.append({"p": f.plan, "a": f.action, "s": step, "h": _m(f.hand),
                       "g": hands[key], "o": changed,
                       "arm": None if arm is None else arm.round(4).tolist()})
    events = []
    for d in report.disturbances:
        at = _frame_of(frames, d.plan, d.after_action + 1)
        events.append({"frame": at, "kind": "push", "text": str(d)})
    for r in report.arm_replans:
        events.append({"frame": _frame_of(frames, r.plan + 1, 0), "kind": "replan",
                       "text": str(r)})
    failure = None
    if report.failure is not None:
        fl = report.failure
        where = None
        if fl.objects and fl.objects[0] in last_objects:
            where = last_objects[fl.objects[0]][:3]
        elif frames:
            where = frames[-1]["h"][:3]
        failure = {"frame": max(len(frames) - 1, 0), "text": str(fl), "where": where}
        events.append({"frame": failure["frame"], "kind": "failure", "text": str(fl)})
    return {"scene": scene.name, "description": scene.description,
            "robot_base": scene.robot_base.round(4).tolist(),
            "rail": list(scene.robot.rail) if scene.robot.rail is not None else None,
            "arm_model": scene.robot.model, "statics": statics, "objects": objects,
            "hands": hand_table, "frames": frames, "steps": steps, "events": events,
            "failure": failure, "ok": report.ok,
            "colours": {"hand": HAND, "arm": ARM}}


def _frame_of(frames: list, plan: int, action: int) -> int:
    """The first kept frame of that plan at or after that action (else the last)."""
    for k, f in enumerate(frames):
        if f["p"] > plan or (f["p"] == plan and f["a"] >= action):
            return k
    return max(len(frames) - 1, 0)


def write_html(scene: Scene, report: Report, path: str) -> None:
    """The replay page for ``report`` (recorded) of ``scene``, written to ``path``."""
    if not report.frames:
        raise ValueError("the execution was not recorded: execute(..., record=True)")
    viewer = resources.files("utamp.sim").joinpath("viewer")
    three = viewer.joinpath("three.min.js").read_text(encoding="utf-8")
    page = viewer.joinpath("replay.html").read_text(encoding="utf-8")
    js = viewer.joinpath("replay.js").read_text(encoding="utf-8")
    data = json.dumps(replay_data(scene, report), separators=(",", ":"))
    # nothing in the data may close the script element it sits in
    data = data.replace("</", "<\\/")
    fill = {"%TITLE%": scene.name, "/*THREE*/": three.replace("</script", "<\\/script"),
            "/*DATA*/": data, "/*REPLAY*/": js}
    # one pass: nothing put in is searched again (a description may hold anything)
    out = re.sub("|".join(re.escape(k) for k in fill), lambda m: fill[m.group()], page)
    with open(path, "w", encoding="utf-8") as fh:
        fh.write(out)
