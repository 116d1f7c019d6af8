"""Perception (scene -> facts) and dynamic tabletop parts."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from utamp.geometry import (
    SIDES,
    Box,
    GeometryError,
    Pose,
    perceive,
    rotation_from_rpy,
    tabletop_parts,
)

from .conftest import sized
from .geometry_strategies import tabletop_scenes

PI = np.pi
BASE = np.array([1.5, 0.0, 0.0])  # the robot stands on the +x (front) side
TABLE = Box("table", np.array([1.0, 1.0, 0.1]), Pose(np.array([0, 0, -0.05]), np.eye(3)),
            "support")


def block(name, x, y, z=0.025, size=(0.05, 0.05, 0.05), rpy=(0, 0, 0)):
    return Box(name, np.array(size), Pose(np.array([x, y, z]), rotation_from_rpy(*rpy)))


def facts_of(p, name):
    return {f for f in p.facts if len(f) > 2 and (f[1] == name or f[2] == name)}


def test_stack_on_a_tabletop_part():
    b1, b2 = block("b1", 0, 0), block("b2", 0, 0, z=0.075)
    parts = tabletop_parts(TABLE, [b1, b2], free_room=False)
    assert [p.name for p in parts] == ["table1"]
    p = perceive([b1, b2, *parts], BASE)
    f = p.facts
    assert ("oc", "under", "b1", "table1") in f and ("oc", "on", "table1", "b1") in f
    assert ("oc", "on", "b1", "b2") in f and ("oc", "under", "b2", "b1") in f
    assert ("oc", "on", "b2", "air") in f and ("oc", "front", "b1", "air") in f
    assert ("force", "b1", "on") in f and ("force", "table1", "on") in f
    assert ("base", "b1", "front") in f


def test_yaw_changes_which_side_faces_the_robot():
    b = block("b", 0, 0, rpy=(0, 0, PI / 2))  # its +y (left) side now faces -x... front -> +y
    p = perceive([b], BASE)
    # R z(π/2) maps the body's -y (right) onto +x, towards the robot
    assert ("base", "b", "right") in p.facts
    assert ("force", "b", "on") in p.facts


def test_tilt_by_quarter_turn():
    b = block("b", 0, 0, rpy=(PI / 2, 0, 0))  # roll π/2 turns the body's +y (left) up
    p = perceive([b], BASE)
    assert ("force", "b", "left") in p.facts


def test_other_tilts_are_an_explicit_error():
    b = block("crooked", 0, 0, rpy=(0.4, 0, 0))
    with pytest.raises(GeometryError, match="crooked is tilted"):
        perceive([b], BASE)


def test_spaces_absorb_objects_and_know_their_neighbours():
    size = (0.1, 0.1, 0.1)
    s1 = Box("s1", np.array(size), Pose(np.array([0, 0, 0.05]), np.eye(3)), "space")
    s2 = Box("s2", np.array(size), Pose(np.array([0, 0.1, 0.05]), np.eye(3)), "space")
    s3 = Box("s3", np.array(size), Pose(np.array([0.1, 0, 0.05]), np.eye(3)), "space")
    b = block("b", 0, 0, z=0.05)
    p = perceive([s1, s2, s3, b], BASE)
    f = p.facts
    assert ("oc", "in", "s1", "b") in f and ("oc", "in", "s2", "air") in f
    assert ("oc", "left", "s1", "s2") in f and ("oc", "right", "s2", "s1") in f
    assert ("oc", "front", "s1", "s3") in f and ("oc", "back", "s1", "air") in f
    assert ("force", "s1", "in") in f
    assert p.absorbed == {"b": "s1"}
    assert not any(x[0] == "oc" and x[2] == "b" for x in f), "absorbed: no side facts"


def test_perceive_accepts_a_scene_object():
    from types import SimpleNamespace
    b = block("b", 0, 0)
    scene = SimpleNamespace(boxes=[b], robot_base=BASE)
    assert perceive(scene).facts == perceive([b], BASE).facts
    with pytest.raises(GeometryError, match="robot base"):
        perceive([b])


def test_bad_scenes():
    with pytest.raises(GeometryError, match="duplicate box names: a"):
        perceive([block("a", 0, 0), block("a", 1, 1)], BASE)
    with pytest.raises(GeometryError, match="positive"):
        block("z", 0, 0, size=(0.1, -0.1, 0.1))
    with pytest.raises(GeometryError, match="kind"):
        Box("k", np.ones(3), Pose.identity(), "ghost")


@settings(max_examples=sized(60), deadline=None)
@given(tabletop_scenes())
def test_perceived_relations_are_consistent(scene):
    objects, parts = scene
    boxes = [*objects, *parts]
    p = perceive(boxes, BASE)
    by = {b.name: b for b in boxes}
    for b in boxes:
        sides = [f for f in p.facts if f[0] == "oc" and f[2] == b.name and f[1] in SIDES]
        assert sorted(f[1] for f in sides) == sorted(SIDES), "one oc per side"
        assert len([f for f in p.facts if f[0] == "base" and f[1] == b.name]) == 1
        assert ("force", b.name, "on") in p.facts, "upright (yaw only): 'on' faces up"
    for f in p.facts:
        if f[0] == "oc" and f[1] == "on" and f[3] != "air":
            assert by[f[3]].pose.position[2] > by[f[2]].pose.position[2]
    for o in objects:  # every object stands on its own tabletop part
        under = [f[3] for f in p.facts if f[:3] == ("oc", "under", o.name)]
        assert under and under[0].startswith("table")


@settings(max_examples=sized(60), deadline=None)
@given(tabletop_scenes(), st.data())
def test_small_moves_in_free_room_keep_relations(scene, data):
    objects, parts = scene
    before = perceive([*objects, *parts], BASE).facts
    moved = []
    for o in objects:
        dx, dy = (data.draw(st.floats(-0.49, 0.49)) * o.size[i] for i in (0, 1))
        shift = o.pose.rotation @ np.array([dx, dy, 0.0])
        moved.append(Box(o.name, o.size, Pose(o.pose.position + shift, o.pose.rotation)))
    after = perceive([*moved, *parts], BASE).facts
    # object-object relations (oc) and support sides (force) stay; the side nearest the
    # robot (base) may flip for an object yawed near 45°, where two sides are equally near
    def keep(facts):
        return {f for f in facts if f[0] != "base"}
    assert keep(after) == keep(before)


def test_tabletop_parts_in_free_room():
    b1, b2 = block("glass2", -0.3, 0.2), block("glass1", 0.3, -0.2)
    parts = tabletop_parts(TABLE, [b1, b2], part_size=(0.1, 0.1, 0.05))
    names = [p.name for p in parts]
    assert names[:2] == ["table1", "table2"], "parts under objects first, by object name"
    assert np.allclose(parts[0].pose.position[:2], [0.3, -0.2]), "table1 is under glass1"
    assert len(names) == len(set(names)) > 10
    top = 0.0
    for p in parts:
        lo, hi = p.pose.position - p.size / 2, p.pose.position + p.size / 2
        assert hi[2] == pytest.approx(top)
        assert lo[0] >= -0.5 - 1e-9 and hi[0] <= 0.5 + 1e-9 and lo[1] >= -0.5 - 1e-9
    free = parts[2:]
    for p in free:
        for o in (b1, b2):
            d = np.abs(p.pose.position[:2] - o.pose.position[:2])
            assert np.any(d >= (p.size[:2] + o.size[:2]) / 2 - 1e-9), "no overlap"
    again = tabletop_parts(TABLE, [b2, b1], part_size=(0.1, 0.1, 0.05))
    assert [(p.name, tuple(p.pose.position)) for p in again] == \
        [(p.name, tuple(p.pose.position)) for p in parts], "stable names"


@settings(max_examples=sized(150), deadline=None)
@given(st.lists(st.tuples(st.tuples(*(st.integers(-6, 6),) * 3),
                          st.tuples(*(st.sampled_from([0.04, 0.06, 0.1]),) * 3),
                          st.sampled_from([0.0, np.pi / 2, np.pi / 5])),
                min_size=1, max_size=40))
def test_occupants_of_all_boxes_at_once_match_box_by_box(spec):
    """The side relations of many boxes computed together (their blocks, the broad phase)
    are, for each box and side, the box whose centroid lies in that side's adjacent space
    nearest the side's face (by name on a tie: within TIE_M), by Box.contains one box at
    a time. Boxes on a 2 cm grid touch, overlap and tie."""
    from utamp.geometry.perception import SIDE_NORMALS, SIDES, TIE_M, _occupants
    boxes = [Box(f"b{i:02d}", np.array(size), Pose(0.02 * np.array(cell, dtype=float),
                                                   rotation_from_rpy(0.0, 0.0, yaw)))
             for i, (cell, size, yaw) in enumerate(spec)]
    got = _occupants(boxes)
    for b, sides in zip(boxes, got, strict=True):
        for k, side in enumerate(SIDES):
            space = Box("space", b.size, Pose(b.pose.apply(SIDE_NORMALS[k] * b.size),
                                              b.pose.rotation), "space")
            face = b.pose.apply(SIDE_NORMALS[k] * b.size / 2)
            inside = [(float(np.linalg.norm(c.pose.position - face)), c.name) for c in boxes
                      if c.name != b.name and space.contains(c.pose.position)]
            low = min(inside)[0] if inside else None
            nearest = min((n for d, n in inside if d <= low + TIE_M), default="air")
            assert sides[k] == nearest, (b.name, side)


def test_a_tall_box_on_a_thin_one_rests_on_the_thin_one():
    """A 7.6 cm box on a 3.1 cm one on a 5 cm cube: the middle one's centroid lies farther
    from the tall box's under space's centre than the cube's, but nearest its under face:
    the tall box rests on the middle one (random_default_scene(1000, 8, 20, grow=True)'s
    tower, perceived once as resting on the cube and its goal failed)."""
    from utamp.geometry import perceive
    from utamp.scene import load_scene

    from .scene_gen import table_scene
    scene = load_scene(table_scene("tower", ["hand empty"], {
        "cube": ([0.05, 0.05, 0.05], [0.5, 0.0, 0.025]),
        "thin": ([0.048, 0.05, 0.031], [0.5, 0.0, 0.0655]),
        "tall": ([0.046, 0.046, 0.076], [0.5, 0.0, 0.119])}, robot='model = "none"'))
    facts = perceive(scene).facts
    assert ("oc", "under", "tall", "thin") in facts and ("oc", "on", "thin", "tall") in facts
    assert ("oc", "under", "thin", "cube") in facts
