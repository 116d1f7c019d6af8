"""The motions' trajectories: the written-out Hermite curve and slerp give what scipy's
CubicHermiteSpline and Slerp give (the reference below), on random waypoints, rotations
near a half turn and repeated waypoints included."""

from __future__ import annotations

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.interpolate import CubicHermiteSpline
from scipy.spatial.transform import Rotation, Slerp

from utamp.execution import spline_trajectory
from utamp.execution.trajectory import keyframes, spline_trajectories
from utamp.geometry import Pose
from utamp.geometry.rotations import quaternion_wxyz, quaternions_wxyz


def reference(waypoints: list[Pose], samples: int):
    """The trajectory as scipy builds it (the implementation before it was written out),
    through the same key frames."""
    pts, key_t = keyframes(waypoints)
    P = np.stack([w.position for w in pts])
    t = np.linspace(0.0, 1.0, samples)
    pos = CubicHermiteSpline(key_t, P, np.zeros_like(P))(t)
    rots = Slerp(key_t, Rotation.from_matrix(np.stack([w.rotation for w in pts])))
    return t, pos, rots(t).as_matrix()


unit = st.floats(-1.0, 1.0, allow_nan=False)
pose = st.builds(lambda p, r: Pose(np.array(p), Rotation.from_rotvec(r).as_matrix()),
                 st.tuples(unit, unit, unit),
                 st.tuples(*(st.floats(-3.1, 3.1, allow_nan=False),) * 3))


@settings(max_examples=200, deadline=None)
@given(st.lists(pose, min_size=1, max_size=6), st.integers(3, 60),
       st.lists(st.integers(0, 5), max_size=3))
def test_trajectory_matches_scipy(waypoints, samples, repeats):
    for k in repeats:                       # a waypoint repeated: merged, as before
        if k < len(waypoints):
            waypoints.insert(k, waypoints[k])
    got = spline_trajectory(waypoints, samples)
    t, pos, rot = reference(waypoints, samples)
    assert np.allclose(got.times, t, atol=1e-12)
    assert np.allclose(got.positions, pos, atol=1e-9)
    assert np.allclose(got.rotations, rot, atol=1e-7)
    assert np.allclose(got.positions[0], waypoints[0].position, atol=1e-9)
    assert np.allclose(got.positions[-1], waypoints[-1].position, atol=1e-9)


def test_half_turn_and_identity():
    """A half turn about z (two arcs of equal length: both libraries take one) and a
    standstill give proper rotations at every sample."""
    a = Pose(np.zeros(3), np.eye(3))
    b = Pose(np.array([0.1, 0.0, 0.0]), Rotation.from_rotvec([0, 0, np.pi]).as_matrix())
    for wps in ([a, b], [a, a]):
        got = spline_trajectory(wps, 11)
        for R in got.rotations:
            assert np.allclose(R @ R.T, np.eye(3), atol=1e-9)
            assert np.isclose(np.linalg.det(R), 1.0)
        assert np.allclose(got.rotations[-1], wps[-1].rotation, atol=1e-9)


@settings(max_examples=100, deadline=None)
@given(st.lists(st.lists(pose, min_size=1, max_size=5), min_size=1, max_size=6),
       st.integers(3, 20), st.lists(st.tuples(st.integers(0, 5), st.integers(0, 4)),
                                    max_size=4))
def test_motions_at_once_as_one_by_one(motions, samples, repeats):
    """A plan's motions computed together (spline_trajectories) are, sample for sample and
    to the bit, what each gives alone, through its key frames (keyframes): repeated
    waypoints and one-waypoint motions included."""
    for m, k in repeats:
        if m < len(motions) and k < len(motions[m]):
            motions[m].insert(k, motions[m][k])
    together = spline_trajectories(motions, samples)
    assert len(together) == len(motions)
    for wps, got in zip(motions, together, strict=True):
        pts, key_t = keyframes(wps)
        t = np.linspace(0.0, 1.0, samples)
        i = np.clip(np.searchsorted(key_t, t, side="right") - 1, 0, len(pts) - 2)
        s = (t - key_t[i]) / (key_t[i + 1] - key_t[i])
        P = np.stack([w.position for w in pts])
        want = P[i] + ((3.0 - 2.0 * s) * s * s)[:, None] * (P[i + 1] - P[i])
        assert np.array_equal(got.times, t)
        assert np.array_equal(got.positions, want)
        q = np.stack([quaternion_wxyz(w.rotation) for w in pts])
        assert np.array_equal(quaternions_wxyz(np.stack([w.rotation for w in pts])), q)
        alone = spline_trajectory(wps, samples)
        assert np.array_equal(got.rotations, alone.rotations)
