"""The Panda at the robot base: IK reproduces reachable poses, and says so when it cannot."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

pytest.importorskip("pybullet")

from utamp.arm.panda import ANGLE_TOL, POSITION_TOL, Panda, angle_between  # noqa: E402
from utamp.geometry.pose import Pose  # noqa: E402
from utamp.geometry.rotations import rotation_from_rpy  # noqa: E402


@pytest.fixture(scope="module")
def arm():
    a = Panda(np.array([1.0, 0.0, 0.05]), facing=np.array([0.4, 0.0, 0.0]))
    yield a
    a.close()


@settings(max_examples=40, deadline=None,
          suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(st.lists(st.floats(0.05, 0.95), min_size=7, max_size=7))
def test_ik_reproduces_random_reachable_poses(arm, fractions):
    """A pose the arm reaches at a random configuration within its limits (kept above the
    floor) is found again within 1 mm and 1 degree, within the limits."""
    q = arm.lower + np.array(fractions) * (arm.upper - arm.lower)
    target = arm.hand_pose(q)
    if target.position[2] < 0.1:
        return                            # below the table: not a pose a plan asks for
    res = arm.ik(target)
    assert res.reached, res.reason
    assert np.all(res.q >= arm.lower) and np.all(res.q <= arm.upper)
    got = arm.hand_pose(res.q)
    assert np.linalg.norm(got.position - target.position) <= POSITION_TOL
    assert angle_between(got.rotation, target.rotation) <= ANGLE_TOL


def test_a_pose_two_metres_away_is_not_reachable_and_says_how_far(arm):
    res = arm.ik(Pose(np.array([-1.0, 0.0, 0.1]), rotation_from_rpy(np.pi, 0.0, 0.0)))
    assert not res.reached
    assert "beyond the arm's reach" in res.reason
    assert res.position_error > 1.0


def test_a_top_grasp_in_front_of_the_base_is_reached(arm):
    res = arm.ik(Pose(np.array([0.5, 0.0, 0.15]), rotation_from_rpy(np.pi, 0.0, 0.0)))
    assert res.reached and res.position_error <= POSITION_TOL
