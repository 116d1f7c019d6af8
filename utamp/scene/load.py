"""Load and validate a TOML scene file (format: docs/scenes.md).

Every error names the file, the key path and what is wrong, and is a PlanningError with
exit code 31: nothing is planned from a bad scene.
"""

from __future__ import annotations

import re
import tomllib
from pathlib import Path

import numpy as np

from ..domains.vocabulary import AGENDAS, KIN_TESTS, PROCESS_GOALS
from ..errors import PlanningError
from ..geometry import GeometryError, Pose, legal_grasps, legal_placements, rotation_from_rpy
from ..geometry.collision import boxes_overlap
from ..geometry.parts import PARTS
from .model import ARM_MODELS, Goal, Item, Robot, Scene, Task
from .robots import NO_ARM

KINDS = {"table": "table", "object": "object", "support": "support", "space": "space"}
MODES = ("support", "container", "hybrid")
RESERVED = {"air", "hand"} | set(PARTS)


class SceneError(PlanningError):
    """A bad scene file: ``file: key.path: what is wrong`` (exit 31)."""

    def __init__(self, path: str, key: str, message: str):
        super().__init__(f"{key}: {message}" if key else message, path)


LIMIT_M = 1000.0   # no coordinate or size of a tabletop scene is a kilometre


def _vec(path, key, value, n=3, limit: float = LIMIT_M) -> np.ndarray:
    if not isinstance(value, list) or len(value) != n or not all(
            isinstance(v, int | float) and not isinstance(v, bool) for v in value):
        raise SceneError(path, key, f"expected a list of {n} numbers, got {_short(value)}")
    try:
        v = np.array(value, dtype=float)
    except OverflowError:
        raise SceneError(path, key, "a number too large for a float") from None
    if not np.all(np.isfinite(v)):
        raise SceneError(path, key, f"must be finite, got {value!r}")
    if np.any(np.abs(v) > limit):
        raise SceneError(path, key, f"each number must be within ±{limit:g}, got {value!r}")
    return v


_NAME = re.compile(r"[a-z][a-z0-9_-]*")


def _pddl_name(path, key, value) -> str:
    """A name that can stand in PDDL as it is: a letter, then letters, digits, - or _."""
    if not isinstance(value, str) or not _NAME.fullmatch(value.lower()) or len(value) > 100:
        raise SceneError(path, key, "a name of a letter, then letters, digits, '-' or '_' "
                                    f"(at most 100), got {_short(value)}")
    return value.lower()


def _short(value) -> str:
    text = repr(value)
    return text if len(text) <= 60 else text[:57] + "..."


def _table(path, key, value) -> dict:
    if not isinstance(value, dict):
        raise SceneError(path, key, f"expected a table, got {_short(value)}")
    return value


def _pairs(path, key, value, width: int) -> tuple[tuple[str, ...], ...]:
    """A list of lists of ``width`` strings (grasps, placements)."""
    if not isinstance(value, list):
        raise SceneError(path, key, f"expected a list of lists, got {_short(value)}")
    out = []
    for i, row in enumerate(value):
        if not isinstance(row, list) or len(row) != width or \
                not all(isinstance(x, str) for x in row):
            raise SceneError(path, f"{key}[{i}]", f"expected {width} part names, "
                                                  f"got {_short(row)}")
        out.append(tuple(x.lower() for x in row))
    return tuple(out)


def _check_keys(path, key, table: dict, allowed: set[str], required: set[str]) -> None:
    for k in table:
        if k not in allowed:
            raise SceneError(path, f"{key}.{k}" if key else k,
                             f"unknown key; expected one of {', '.join(sorted(allowed))}")
    for k in sorted(required - set(table)):
        raise SceneError(path, f"{key}.{k}" if key else k, "missing")


def _item(path: str, kind: str, idx: int, t: dict) -> Item:
    key = f"{kind}[{idx}]"
    if not isinstance(t, dict):
        raise SceneError(path, key, "expected a table")
    _check_keys(path, key, t, {"name", "size", "position", "rpy", "tags"},
                {"name", "size", "position"})
    name = _pddl_name(path, f"{key}.name", t["name"])
    if name in RESERVED:
        raise SceneError(path, f"{key}.name", f"{name!r} is reserved")
    size = _vec(path, f"{key}.size", t["size"])
    if np.any(size <= 0):
        raise SceneError(path, f"{key}.size", f"sizes must be positive, got {t['size']}")
    pos = _vec(path, f"{key}.position", t["position"])
    rpy = _vec(path, f"{key}.rpy", t.get("rpy", [0, 0, 0]))
    tags = t.get("tags", [])
    if not isinstance(tags, list) or not all(isinstance(x, str) for x in tags):
        raise SceneError(path, f"{key}.tags", "expected a list of strings")
    return Item(name, size, Pose(pos, rotation_from_rpy(*rpy)), KINDS[kind],
                tuple(x.lower() for x in tags))


def _overlap(a: Item, b: Item) -> bool:
    """Do two items' interiors intersect (by more than a micrometre)?"""
    return boxes_overlap(a.pose, a.size, b.pose, b.size, margin=1e-6)


def _goal(path: str, idx: int, text, names: set[str], kinds: dict[str, str]) -> Goal:
    key = f"task.goal[{idx}]"
    if not isinstance(text, str):
        raise SceneError(path, key, f"expected a string such as 'b1 on b2', got {text!r}")
    w = text.lower().split()
    if w == ["hand", "empty"]:
        return Goal("hand-empty")
    if len(w) == 2 and w[0] in PROCESS_GOALS:
        goal = Goal(w[0], w[1])
    elif len(w) == 3 and w[1] in ("on", "in"):
        goal = Goal(w[1], w[0], w[2])
    elif len(w) == 3 and w[1:] == ["at", "start"]:
        goal = Goal("start", w[0])
    else:
        raise SceneError(path, key, f"cannot read {text!r}: expected 'A on B', 'A in S', "
                                    "'A at start', 'cooked A', 'cleaned A' or 'hand empty'")
    if goal.target and goal.target == goal.subject:
        raise SceneError(path, key, f"{text!r} relates {goal.subject!r} to itself")
    for n in (goal.subject, goal.target):
        if n and n not in names:
            raise SceneError(path, key, f"unknown object {n!r} in {text!r}")
    if kinds.get(goal.subject) != "object":
        raise SceneError(path, key, f"{goal.subject!r} is a {kinds[goal.subject]}, not a "
                                    f"movable object")
    if goal.relation == "in" and kinds[goal.target] != "space":
        raise SceneError(path, key, f"{goal.target!r} is not a space")
    return goal


def load_scene(source: str | Path, label: str = "<scene>") -> Scene:
    """Parse and validate a scene file (or TOML text, named ``label`` in messages)."""
    if isinstance(source, Path) or "\n" not in str(source):
        path = str(source)
        try:
            raw = Path(source).read_bytes()
        except OSError as exc:
            raise SceneError(path, "", f"cannot read scene file: {exc.strerror}") from None
        try:
            text = raw.decode("utf-8")
        except UnicodeDecodeError:
            raise SceneError(path, "", "not a TOML text file (not UTF-8)") from None
    else:
        path, text = label, str(source)
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise SceneError(path, "", f"TOML syntax: {_opened_where(str(exc), text)}") from None
    _check_keys(path, "", data, {"scene", "task", "robot", *KINDS}, {"scene", "task"})
    sc = _table(path, "scene", data["scene"])
    _check_keys(path, "scene", sc, {"name", "description", "robot_base", "up",
                                    "tabletop_prefix", "free_tabletop_parts",
                                    "tabletop_margin"},
                {"name", "robot_base"})
    items: list[Item] = []
    for kind in KINDS:
        entries = data.get(kind, [])
        if not isinstance(entries, list):
            raise SceneError(path, kind, f"expected [[{kind}]] entries")
        items += [_item(path, kind, i, t) for i, t in enumerate(entries)]
    seen: dict[str, int] = {}
    for it in items:
        if it.name in seen:
            raise SceneError(path, it.kind, f"duplicate name {it.name!r}")
        seen[it.name] = 1
    solid = [i for i in items if i.kind != "space"]
    lo, hi = _aabbs(solid)
    for i, a in enumerate(solid):
        # broad phase: only boxes whose world-aligned bounds meet can overlap
        near = np.flatnonzero(np.all(lo[i + 1:] <= hi[i] + 1e-9, axis=1)
                              & np.all(hi[i + 1:] >= lo[i] - 1e-9, axis=1)) + i + 1
        for j in near.tolist():
            b = solid[j]
            if {a.kind, b.kind} == {"table", "support"}:
                continue  # a support may be set into a table, like a tabletop part
            if _overlap(a, b):
                raise SceneError(path, f"{b.kind} {b.name}", f"overlaps {a.kind} {a.name}")
    tables = [i for i in items if i.kind == "table"]
    for o in (i for i in items if i.kind == "object"):
        low = o.pose.position[2] - float(np.abs(o.pose.rotation[2]) @ o.size) / 2
        # the floor (z = 0) holds it only where no table stands under it
        under_table = any(bool(np.all(np.abs(o.pose.position[:2] - t.pose.position[:2])
                                      < (o.size[:2] + t.size[:2]) / 2))
                          and t.pose.position[2] < o.pose.position[2] for t in tables)
        supported = (low <= 1e-6 and not under_table) or any(
            abs(low - (t.pose.position[2] + t.size[2] / 2)) < 1e-4 for t in tables) or any(
            _overlap_xy(o, s) for s in items if s.kind in ("support", "object", "space")
            and s is not o)
        on_some_table = any(_inside_xy(o, t) for t in tables)
        if tables and not on_some_table and not any(
                s.kind == "space" and s.box().contains(o.pose.position) for s in items):
            raise SceneError(path, f"object {o.name}", "is off the table")
        if not supported:
            raise SceneError(path, f"object {o.name}", "floats: nothing is under it")
    robot = _robot(path, data.get("robot", {}))
    task = _task(path, data["task"], {i.name for i in items},
                 {i.name: i.kind for i in items},
                 "paper" if robot.model == NO_ARM else "arm")
    name = _pddl_name(path, "scene.name", sc["name"])
    prefix = _pddl_name(path, "scene.tabletop_prefix", sc.get("tabletop_prefix", "table"))
    free = sc.get("free_tabletop_parts", False)
    if not isinstance(free, bool):
        raise SceneError(path, "scene.free_tabletop_parts", f"expected true or false, got "
                                                            f"{_short(free)}")
    margin = sc.get("tabletop_margin", 0.0)
    if isinstance(margin, bool) or not isinstance(margin, (int, float)) or \
            not 0.0 <= margin <= 1.0:
        raise SceneError(path, "scene.tabletop_margin", f"expected metres from 0 to 1, got "
                                                        f"{_short(margin)}")
    description = sc.get("description", "")
    if not isinstance(description, str):
        raise SceneError(path, "scene.description", f"expected a string, got "
                                                    f"{_short(description)}")
    try:
        return Scene(name=name, path=path, robot=robot,
                     robot_base=_vec(path, "scene.robot_base", sc["robot_base"]),
                     items=tuple(items), task=task, description=description,
                     up=_vec(path, "scene.up", sc.get("up", [0, 0, 1])),
                     tabletop_prefix=prefix, free_tabletop_parts=free,
                     tabletop_margin=float(margin))
    except GeometryError as exc:
        raise SceneError(path, "scene", str(exc)) from None


def _robot(path: str, t) -> Robot:
    """The ``[robot]`` table: which arm, and whether its base rides a rail."""
    t = _table(path, "robot", t)
    _check_keys(path, "robot", t, {"model", "rail"}, set())
    model = t.get("model", "panda")
    if model not in ARM_MODELS:
        raise SceneError(path, "robot.model", f"expected one of {', '.join(ARM_MODELS)}, "
                                              f"got {_short(model)}")
    rail = None
    if "rail" in t:
        r = t["rail"]
        if not isinstance(r, list) or len(r) != 2 or any(
                isinstance(v, bool) or not isinstance(v, (int, float)) for v in r):
            raise SceneError(path, "robot.rail", f"expected [low, high] in metres along y, "
                                                 f"got {_short(r)}")
        lo, hi = float(r[0]), float(r[1])
        if not (np.isfinite(lo) and np.isfinite(hi)) or lo > hi or \
                max(abs(lo), abs(hi)) > LIMIT_M:
            raise SceneError(path, "robot.rail", f"expected low <= high, each within "
                                                 f"±{LIMIT_M:g} m, got {_short(r)}")
        rail = (lo, hi)
    return Robot(model, rail)


def _aabbs(items: list[Item]) -> tuple[np.ndarray, np.ndarray]:
    """Each item's world-aligned bounding box, as (low corners, high corners)."""
    if not items:
        return np.zeros((0, 3)), np.zeros((0, 3))
    c = np.array([i.pose.position for i in items])
    half = np.array([np.abs(i.pose.rotation) @ i.size / 2 for i in items])
    return c - half, c + half


def _inside_xy(o: Item, t: Item) -> bool:
    c = o.pose.position - t.pose.position
    return bool(np.all(np.abs(c[:2]) <= t.size[:2] / 2 + 1e-9))


def _opened_where(message: str, text: str) -> str:
    """tomllib finds an unclosed array or inline table where the next line begins: name
    the line it was opened on too, the one to fix."""
    m = re.match(r"Unclosed (array|inline table) \(at line (\d+), column \d+\)", message)
    if not m:
        return message
    opener, closer = ("[", "]") if m.group(1) == "array" else ("{", "}")
    lines = text.splitlines()
    for k in range(min(int(m.group(2)), len(lines)) - 1, -1, -1):
        code = lines[k].split("#", 1)[0]
        if code.count(opener) > code.count(closer):
            return f"{m.group(1)} opened at line {k + 1} is not closed (found at line " \
                   f"{m.group(2)})"
    return message


def _overlap_xy(o: Item, s: Item) -> bool:
    """Is ``s`` directly under ``o`` (touching from below, footprints overlapping)?"""
    top = s.pose.position[2] + float(np.abs(s.pose.rotation[2]) @ s.size) / 2
    low = o.pose.position[2] - float(np.abs(o.pose.rotation[2]) @ o.size) / 2
    if abs(top - low) > 1e-4 and not (s.kind == "space" and s.box().contains(
            o.pose.position)):
        return False
    d = np.abs(o.pose.position[:2] - s.pose.position[:2])
    return bool(np.all(d < (o.size[:2] + s.size[:2]) / 2))


def _task(path: str, t, names: set[str], kinds: dict[str, str], kin_default: str) -> Task:
    """The ``[task]`` table; ``kin`` defaults to ``kin_default`` ("arm" with an arm: what
    the arm can do, computed; "paper" for the floating hand)."""
    if not isinstance(t, dict):
        raise SceneError(path, "task", "expected a table")
    _check_keys(path, "task", t, {"mode", "grasps", "placements", "goal", "kin",
                                           "symmetry", "agenda", "lookahead"},
                {"mode", "goal"})
    kin = t.get("kin", kin_default)
    if kin not in KIN_TESTS:
        raise SceneError(path, "task.kin", f"expected one of {', '.join(KIN_TESTS)}, got "
                                           f"{_short(kin)}")
    symmetry = t.get("symmetry", True)
    if not isinstance(symmetry, bool):
        raise SceneError(path, "task.symmetry", f"expected true or false, got {_short(symmetry)}")
    agenda = t.get("agenda", "towers")
    if agenda not in AGENDAS:
        raise SceneError(path, "task.agenda", f"expected one of {', '.join(AGENDAS)}, got "
                                              f"{_short(agenda)}")
    lookahead = t.get("lookahead", True)
    if not isinstance(lookahead, bool):
        raise SceneError(path, "task.lookahead", f"expected true or false, got "
                                                 f"{_short(lookahead)}")
    mode = t["mode"]
    if not isinstance(mode, str) or mode not in MODES:
        raise SceneError(path, "task.mode", f"expected one of {', '.join(MODES)}, got {mode!r}")
    grasps = _pairs(path, "task.grasps", t["grasps"], 3) if "grasps" in t else legal_grasps()
    for i, g in enumerate(grasps):
        if g not in legal_grasps():
            raise SceneError(path, f"task.grasps[{i}]", f"{list(g)} is not a legal grasp "
                             "(palm, finger1, finger2: fingers on opposite sides)")
    placements = (_pairs(path, "task.placements", t["placements"], 2) if "placements" in t
                  else legal_placements())
    for i, p in enumerate(placements):
        if p not in legal_placements():
            raise SceneError(path, f"task.placements[{i}]", f"{list(p)} is not a placement "
                             "(two sides, or [in, in])")
    goals = t["goal"]
    if not isinstance(goals, list) or not goals:
        raise SceneError(path, "task.goal", "expected a non-empty list of goal strings")
    parsed = tuple(_goal(path, i, g, names, kinds) for i, g in enumerate(goals))
    for i, g in enumerate(parsed):
        if g.relation == "on" and kinds.get(g.target) == "table" and mode == "container":
            raise SceneError(path, f"task.goal[{i}]", f"'{g.text()}': putting on a table "
                             "needs Pick and Place: mode \"support\" or \"hybrid\"")
    return Task(mode, grasps, placements, parsed, kin, symmetry, agenda, lookahead)
