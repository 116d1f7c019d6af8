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
from utamp.execution.trajectory import keyframes
from utamp.geometry import Pose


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
