"""Scene files as a careless or hostile user writes them: wrong TOML types, huge numbers,
names PDDL cannot hold, goals relating an object to itself. Every one is refused with one
line naming the file and the key (exit 31), or loads and plans; never a traceback."""

from __future__ import annotations

import tomllib
from pathlib import Path

import pytest
from hypothesis import HealthCheck, example, given, settings
from hypothesis import strategies as st

from utamp.cli import main
from utamp.scene import SceneError, load_scene, scene_path

from .conftest import sized

STACK = Path(scene_path("stack")).read_text()


def _toml(value) -> str:
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, str):
        return '"' + value.replace("\\\\", "\\\\\\\\").replace('"', '\\\\"') + '"'
    if isinstance(value, list):
        return "[" + ", ".join(_toml(v) for v in value) + "]"
    if isinstance(value, dict):
        return "{" + ", ".join(f"{k} = {_toml(v)}" for k, v in value.items()) + "}"
    return repr(value)


# (line start to replace, key path as the error names it)
_KEYS = [("name = \"stack\"", "scene.name"), ("robot_base =", "scene.robot_base"),
         ("mode =", "task.mode"), ("grasps =", "task.grasps"),
         ("placements =", "task.placements"), ("goal =", "task.goal"),
         ("size = [0.05, 0.05, 0.05]", "object[0].size"),
         ("position = [0.0, -0.2, 0.025]", "object[0].position")]
_VALUES = st.one_of(
    st.integers(min_value=-10**400, max_value=10**400), st.floats(allow_nan=True),
    st.booleans(), st.text(max_size=12), st.lists(st.integers(-5, 5), max_size=4),
    st.lists(st.lists(st.sampled_from(["on", "left", "right", "front", "x"]), max_size=4),
             max_size=3),
    st.lists(st.floats(-1e300, 1e300), min_size=3, max_size=3),
    st.lists(st.sampled_from(["b1 on b1", "b1 on b2", "hand empty", "b1 in b2", "x y z"]),
             max_size=3),
    st.dictionaries(st.sampled_from(["a", "b"]), st.integers(), max_size=2))


@settings(max_examples=sized(150), deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.sampled_from(_KEYS), _VALUES)
@example(("size = [0.05, 0.05, 0.05]", "object[0].size"), [1.0, 1.0, 0.03125])  # into b2
def test_a_mutated_scene_loads_or_names_its_key(key, value):
    start, path = key
    lines = STACK.splitlines()
    i = next(k for k, x in enumerate(lines) if x.startswith(start))
    name = lines[i].split("=")[0].strip()
    lines[i] = f"{name} = {_toml(value)}"
    text = "\n".join(lines) + "\n"
    try:
        tomllib.loads(text)
    except tomllib.TOMLDecodeError:
        return  # not TOML: the loader's own syntax message covers it
    try:
        scene = load_scene(text)
    except SceneError as exc:
        msg = exc.format()
        assert msg.startswith("<scene>: ") and "\n" not in msg
        # the key the bad value was given to is named, or, for a value that is fine alone
        # but breaks the layout (an object moved into the table, or grown into b2: "object
        # b2: overlaps object b1"), the object by its name
        assert path in msg or (path.startswith("object[0]") and "object b1" in msg), msg
        return
    assert scene.name and scene.task.goal


@pytest.mark.parametrize("edit, key", [
    (('name = "stack"', 'name = "a b)(c"'), "scene.name"),
    (('name = "stack"', 'name = "9lives"'), "scene.name"),
    (('name = "b1"', 'name = "b1 (x)"'), "object[0].name"),
    (('goal = ["b1 on b2", "hand empty"]', 'goal = ["b1 on b1"]'), "task.goal[0]"),
    (('robot_base = [0.8, 0.0, 0.0]', 'robot_base = [1e400, 0, 0]'), "scene.robot_base"),
    (('robot_base = [0.8, 0.0, 0.0]', 'robot_base = [80000, 0, 0]'), "scene.robot_base"),
    (('grasps = [["front", "left", "right"]]', 'grasps = 3'), "task.grasps"),
    (('grasps = [["front", "left", "right"]]', 'grasps = [3]'), "task.grasps[0]"),
    (('mode = "support"', 'mode = 1'), "task.mode"),
    (('[scene]', 'scene = 3\n[x]'), "scene"),
    (('model = "none"', 'model = "ur5"'), "robot.model"),
    (('model = "none"', 'model = "none"\nrail = [1, 0]'), "robot.rail"),
    (('model = "none"', 'model = "none"\nrail = [0, "x"]'), "robot.rail"),
    (('model = "none"', 'model = "none"\nreach = 2'), "robot"),
    (('mode = "support"', 'mode = "support"\nkin = "strict"'), "task.kin"),
    (('mode = "support"', 'mode = "support"\nsymmetry = "yes"'), "task.symmetry"),
    (('mode = "support"', 'mode = "support"\nagenda = "fast"'), "task.agenda"),
])
def test_bad_scene_values_are_named(tmp_path, capsys, edit, key):
    path = tmp_path / "bad.toml"
    path.write_text(STACK.replace(*edit, 1))
    assert main(["solve", str(path), "--quiet"]) == 31
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and f"{path}: " in err and key in err, err
