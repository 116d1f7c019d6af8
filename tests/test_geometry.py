"""Geometry: rotations, poses, the grasp and placement tables, kinematics, static tables."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from utamp.geometry import (
    SIDES,
    GeometryError,
    Pose,
    base2base,
    centroid,
    free_parts_of_grasp,
    grasp_from_pose,
    grasp_pose,
    grasp_rotation,
    hand_pose_grasping,
    hand_pose_placing,
    isopposite,
    legal_grasps,
    legal_placements,
    normal,
    object_pose_placed,
    opposite,
    placement_pose,
    pre_grasp_pose,
    pre_place_pose,
    rotation_from_rpy,
    rpy_from_rotation,
)

from .geometry_strategies import angles, grasps, poses, side_placements, sizes

PI = np.pi


# ---- rotations and poses ---------------------------------------------------------------------


def test_rotation_is_rx_ry_rz():
    from scipy.spatial.transform import Rotation
    for rpy in [(0.3, -0.7, 1.9), (PI, 0, 0), (0.1, PI / 2, -0.4)]:
        assert np.allclose(rotation_from_rpy(*rpy),
                           Rotation.from_euler("XYZ", rpy).as_matrix())


@given(angles, angles, angles)
def test_rpy_round_trip(r, p, y):
    R = rotation_from_rpy(r, p, y)
    back = rpy_from_rotation(R)
    assert np.allclose(rotation_from_rpy(*back), R, atol=1e-9)
    assert -PI / 2 - 1e-12 <= back[1] <= PI / 2 + 1e-12


@given(angles, st.sampled_from([PI / 2, -PI / 2]), angles)
def test_rpy_at_gimbal_lock(r, p, y):
    R = rotation_from_rpy(r, p, y)
    back = rpy_from_rotation(R)
    assert back[2] == 0.0
    assert np.allclose(rotation_from_rpy(*back), R, atol=1e-9)


@given(poses(), poses(), poses())
def test_pose_composition_and_inverse(a, b, c):
    assert ((a @ b) @ c).isclose(a @ (b @ c), atol=1e-9)
    assert (a @ a.inverse()).isclose(Pose.identity(), atol=1e-9)
    pts = np.array([[0.1, 0.2, 0.3], [-1.0, 0.5, 2.0]])
    assert np.allclose(a.inverse().apply(a.apply(pts)), pts)


@pytest.mark.parametrize("bad,what", [
    (lambda: rotation_from_rpy(float("nan"), 0, 0), "finite"),
    (lambda: Pose([0, 0, 0], np.diag([1.0, 1.0, -1.0])), "not a rotation"),
    (lambda: Pose([0, 0, 0], np.ones((3, 3))), "orthonormal"),
    (lambda: Pose([0, float("inf"), 0], np.eye(3)), "NaN or infinite"),
    (lambda: grasp_pose("top", "left", "right", [1, 1, 1]), "unknown part 'top'"),
    (lambda: grasp_pose("on", "left", "left", [1, 1, 1]), "not a legal grasp"),
    (lambda: grasp_pose("on", "left", "right", [1, 0, 1]), "positive"),
    (lambda: placement_pose("in", "on", [1, 1, 1], [1, 1, 1]), "'in' only pairs"),
    (lambda: placement_pose("on", "under", [1, 1, float("nan")], [1, 1, 1]), "NaN"),
])
def test_bad_input_names_the_value(bad, what):
    with pytest.raises(GeometryError, match=what):
        bad()


# ---- grasps ----------------------------------------------------------------------------------


def test_24_grasps_generated():
    gs = legal_grasps()
    assert len(gs) == 24 == len(set(gs))
    rots = {tuple(np.rint(grasp_rotation(*g)).astype(int).ravel()) for g in gs}
    assert len(rots) == 24, "24 distinct hand orientations: the rotations of a cube"


@pytest.mark.parametrize("grasp,rpy", [
    (("on", "left", "right"), (PI, 0, 0)),            # row A, as printed
    (("on", "back", "front"), (PI, 0, -PI / 2)),      # row B, as printed
    (("right", "back", "front"), (-PI / 2, 0, -PI / 2)),  # row C, corrected
    (("right", "under", "on"), (-PI / 2, 0, PI)),     # row D, corrected
])
def test_paper_grasp_table(grasp, rpy):
    assert np.allclose(grasp_rotation(*grasp), rotation_from_rpy(*rpy), atol=1e-12)


def test_paper_rows_c_and_d_as_printed_do_not_hold():
    assert not np.allclose(grasp_rotation("right", "back", "front"),
                           rotation_from_rpy(-PI / 2, 0, 0))
    assert not np.allclose(grasp_rotation("right", "under", "on"),
                           rotation_from_rpy(-PI, 0, -PI / 2))


@given(grasps, sizes)
def test_grasp_semantics(grasp, size):
    palm, f1, f2 = grasp
    g = grasp_pose(palm, f1, f2, size)
    R = g.rotation
    assert np.allclose(R @ [0, 0, 1], -normal(palm)), "approach axis against the palm normal"
    assert np.allclose(R @ [0, -1, 0], normal(f1)), "finger 1 (-y_hand) towards its part"
    assert np.allclose(R @ [0, 1, 0], normal(f2))
    assert np.allclose(g.position, centroid(palm, size))
    assert grasp_from_pose(g) == grasp


@given(grasps, sizes, poses())
def test_hand_never_inside_the_object(grasp, size, obj):
    """The palm sits on its face and approaches from outside: the hand's origin and the
    points behind it along -approach are never inside the box."""
    hand = hand_pose_grasping(obj, grasp, size)
    local = obj.inverse() @ hand
    approach = local.rotation @ [0, 0, 1]
    for t in (0.0, 0.01, 0.1):
        p = local.position - t * approach
        inside = np.all(np.abs(p) < size / 2 - 1e-9)
        assert not inside


@given(grasps, sizes, poses())
def test_pre_grasp_is_farther(grasp, size, obj):
    g = hand_pose_grasping(obj, grasp, size)
    pg = pre_grasp_pose(obj, grasp, size)
    d_g = np.linalg.norm(g.position - obj.position)
    d_pg = np.linalg.norm(pg.position - obj.position)
    assert d_pg == pytest.approx(3 * d_g)
    assert np.allclose(pg.rotation, g.rotation)


# ---- placements ------------------------------------------------------------------------------


def test_37_placements_generated():
    ps = legal_placements()
    assert len(ps) == 37 == len(set(ps)) and ps[-1] == ("in", "in")


@pytest.mark.parametrize("pl,pos,rpy", [
    (("under", "on"), lambda s1, s2: (0, 0, (s2[2] + s1[2]) / 2), (0, 0, 0)),
    (("left", "under"), lambda s1, s2: (0, 0, -(s2[2] + s1[1]) / 2), (PI / 2, 0, 0)),
    (("on", "left"), lambda s1, s2: (0, (s2[1] + s1[2]) / 2, 0), (PI / 2, 0, 0)),
    (("in", "in"), lambda s1, s2: (0, 0, 0), (0, 0, 0)),
])
def test_paper_placement_table(pl, pos, rpy):
    s1, s2 = np.array([0.1, 0.2, 0.3]), np.array([0.5, 0.7, 0.11])
    p = placement_pose(*pl, s1, s2)
    assert np.allclose(p.position, pos(s1, s2))
    assert np.allclose(p.rotation, rotation_from_rpy(*rpy), atol=1e-12)


def _box_corners(pose: Pose, size) -> np.ndarray:
    c = np.array([[x, y, z] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)]) * size / 2
    return pose.apply(c)


@given(side_placements, sizes, sizes)
def test_placement_faces_opposed_touching_no_overlap(pl, s1, s2):
    a, b = pl
    p = placement_pose(a, b, s1, s2)
    # the contact faces are opposed ...
    assert np.allclose(p.rotation @ normal(a), -normal(b))
    # ... and touching: o1's face a lies in o2's face b's plane
    face_a = p.apply(centroid(a, s1))
    ax = int(np.flatnonzero(normal(b))[0])
    assert face_a[ax] == pytest.approx(centroid(b, s2)[ax])
    # ... and the boxes do not overlap: o1 lies entirely beyond o2's face b
    corners = _box_corners(p, s1)
    beyond = corners @ normal(b)
    assert beyond.min() >= s2[ax] / 2 - 1e-9


# ---- kinematics ------------------------------------------------------------------------------


@given(grasps, side_placements, sizes, sizes, poses())
def test_direct_chain_equals_placement_chain(grasp, pl, s1, s2, support):
    """The hand pose for releasing o1 on o2 equals grasping o1 where the placement puts it."""
    obj = object_pose_placed(support, pl, s1, s2)
    direct = hand_pose_grasping(obj, grasp, s1)
    via = hand_pose_placing(support, pl, grasp, s1, s2)
    assert direct.isclose(via, atol=1e-9)
    expected = support @ placement_pose(*pl, s1, s2) @ grasp_pose(*grasp, s1)
    assert via.isclose(expected, atol=1e-9)


@given(grasps, side_placements, sizes, sizes, poses())
def test_pre_place_is_farther_from_the_support(grasp, pl, s1, s2, support):
    place = object_pose_placed(support, pl, s1, s2)
    pp_hand = pre_place_pose(support, pl, grasp, s1, s2)
    pp_obj = pp_hand @ grasp_pose(*grasp, s1).inverse()
    assert np.linalg.norm(pp_obj.position - support.position) == pytest.approx(
        3 * np.linalg.norm(place.position - support.position))
    assert np.allclose(pp_obj.rotation, place.rotation)


# ---- static tables ---------------------------------------------------------------------------


def test_isopposite():
    pairs = isopposite()
    assert len(pairs) == 6
    for a, b in pairs:
        assert np.allclose(normal(a), -normal(b))


def test_base2base_222_facts_and_property():
    facts = base2base()
    assert len(facts) == 222 == len(set(facts))
    for b2, part2, part1, b1 in facts:
        R = placement_pose(part1, part2, [1, 1, 1], [1, 1, 1]).rotation
        assert np.allclose(R @ normal(b1), normal(b2)), (b2, part2, part1, b1)
    # for every placement, the base map is a bijection of the six sides
    by_pl: dict = {}
    for _b2, part2, part1, b1 in facts:
        by_pl.setdefault((part1, part2), set()).add(b1)
    assert all(v == set(SIDES) for v in by_pl.values())


def test_free_parts_of_grasp():
    table = free_parts_of_grasp()
    assert len(table) == 24
    for g, free in table.items():
        assert len(free) == 3 and not set(free) & set(g)
        assert opposite(g[0]) in free


@settings(max_examples=50)
@given(grasps)
def test_grasp_free_parts_include_the_face_opposite_the_palm(g):
    assert opposite(g[0]) in free_parts_of_grasp()[g]


@settings(deadline=None)                   # (scipy's import on the first example)
@given(poses(), st.sampled_from([None, 0, 1, 2]))
def test_quaternion_is_scipys_up_to_sign(p, half_turn_axis):
    """Shepperd's quaternion (each of its four branches: a half turn about an axis makes
    that diagonal entry the largest) is scipy's, up to the sign, and a unit one."""
    from scipy.spatial.transform import Rotation

    from utamp.geometry.rotations import quaternion_wxyz
    R = p.rotation
    if half_turn_axis is not None:                # a half turn, then the drawn rotation
        H = -np.eye(3)
        H[half_turn_axis, half_turn_axis] = 1.0
        R = H @ rotation_from_rpy(*(0.1 * np.array(p.rpy())))
    q = quaternion_wxyz(R)
    x, y, z, w = Rotation.from_matrix(R).as_quat()
    ref = np.array([w, x, y, z])
    assert abs(np.linalg.norm(q) - 1.0) < 1e-12
    assert min(np.abs(q - ref).max(), np.abs(q + ref).max()) < 1e-9
