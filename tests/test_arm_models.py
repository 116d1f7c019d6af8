"""Every arm of utamp/scene/robots/, not the Panda alone: its file agrees with its URDF, and
a task laid out within its reach executes as planned under the same checks."""

from __future__ import annotations

import numpy as np
import pytest

pytest.importorskip("pybullet",
                    reason="UNTESTED: the arms (no pybullet: pip install -e '.[dev]')")

from utamp.arm.obstacles import Obstacles  # noqa: E402
from utamp.arm.robot import RobotArm, angle_between  # noqa: E402
from utamp.execution import solve_scene  # noqa: E402
from utamp.geometry.motion import TOLERANCE  # noqa: E402
from utamp.geometry.pose import Pose  # noqa: E402
from utamp.geometry.rotations import rotation_from_rpy  # noqa: E402
from utamp.run import execute  # noqa: E402
from utamp.scene import load_scene  # noqa: E402
from utamp.scene.robots import NO_ARM, arm_model, arm_names  # noqa: E402

from .conftest import assert_plan_valid, sized  # noqa: E402
from .scene_gen import random_stack_scene  # noqa: E402

ARMS = [n for n in arm_names() if n != NO_ARM]


def test_there_is_more_than_one_arm():
    assert {"panda", "xarm6"} <= set(ARMS)


@pytest.mark.parametrize("model", ARMS)
def test_the_ready_pose_holds_the_hand_where_the_file_says(model):
    m = arm_model(model)
    a = RobotArm(np.zeros(3), yaw=0.0, model=model)
    try:
        got = a.hand_pose(m.rest)
        ob = Obstacles(a, [])
        a.set_q(m.rest, 2 * m.finger_travel)
        assert ob.deepest(TOLERANCE) is None          # not folded into itself at rest
    finally:
        a.close()
    want = Pose(m.ready_hand, rotation_from_rpy(*m.ready_hand_rpy))
    assert np.linalg.norm(got.position - want.position) < 1e-5
    assert angle_between(got.rotation, want.rotation) < 1e-4   # xArm's URDF: 1.5708 for pi/2


@pytest.mark.parametrize("model", [n for n in ARMS if arm_model(n).finger_opening is not None])
def test_the_gripper_opens_as_the_file_says(model):
    """A linkage gripper's table of openings (prismatic fingers open by their travel):
    the gap between the finger links' inner faces, read off pybullet's bounding boxes with
    the hand pointing down and its finger axis along the world's y, at a few openings."""
    m = arm_model(model)
    a = RobotArm(np.zeros(3), yaw=0.0, model=model)
    try:
        pb = a.pb
        # at the ready pose the hand points down, its finger axis along the world's y
        left, right = (a.links[n] for n in m.finger_links if n.endswith("finger"))
        for opening in (0.02, 0.05, 2 * m.finger_travel):
            a._fingers_at = None
            a.set_q(m.rest, opening)
            boxes = [pb.getAABB(a.robot, j, physicsClientId=a.client) for j in (left, right)]
            lo = min(boxes, key=lambda b: b[0][1])          # the finger on -y
            hi = max(boxes, key=lambda b: b[0][1])
            gap = hi[0][1] - lo[1][1]
            assert gap == pytest.approx(opening, abs=0.004), (model, opening, gap)
    finally:
        a.close()


@pytest.mark.parametrize("seed", range(sized(6)))
def test_a_random_task_executes_with_the_xarm6_as_planned(tmp_path, seed):
    scene = load_scene(random_stack_scene(seed, robot='model = "xarm6"'))
    assert scene.task.kin == "arm"
    sol = solve_scene(scene, time_limit=60)
    assert sol.solved, (sol.status, sol.stats.get("reason"))
    assert_plan_valid(tmp_path, sol.task.domain, sol.task.problem, sol.plan)
    report = execute(scene, sol)
    assert report.ok, str(report.failure)
    assert not report.arm_replans, [str(r) for r in report.arm_replans]
    assert report.arm["model"] == "xarm6" and report.arm["samples"] > 0, report.arm


def _one_block(model: str, x: float, size: float) -> str:
    return f"""
[scene]
name = "one"
robot_base = [0.0, 0.0, 0.0]
[robot]
model = "{model}"
[task]
mode = "support"
goal = ["b1 on b2", "hand empty"]
[[table]]
name = "table"
size = [2.4, 0.6, 0.05]
position = [1.0, 0.0, -0.025]
[[object]]
name = "b1"
size = [{size}, {size}, {size}]
position = [{x}, -0.1, {size / 2}]
[[object]]
name = "b2"
size = [0.1, 0.1, 0.05]
position = [0.45, 0.1, 0.025]
"""


def test_the_xarm6_reaches_less_far_than_the_panda():
    """A block 75 cm ahead of the base, on the table the base stands on: the Panda takes
    it, the xArm 6 does not (and both do at 70 cm); each arm's own answer, up front."""
    for model in ("panda", "xarm6"):
        near = solve_scene(load_scene(_one_block(model, 0.7, 0.05)))
        assert near.solved, (model, near.stats.get("reason"))
    panda = solve_scene(load_scene(_one_block("panda", 0.75, 0.05)))
    xarm = solve_scene(load_scene(_one_block("xarm6", 0.75, 0.05)))
    assert panda.solved, panda.stats.get("reason")
    assert xarm.status == "unsolvable" and "expanded" not in xarm.stats
    assert xarm.stats["reason"].startswith("the arm cannot pick b1 where it stands: ")


def test_the_xarm6_gripper_width_is_its_own():
    """8.2 cm fits the xArm's gripper (8.3 cm) and not the Panda's (8 cm)."""
    panda = solve_scene(load_scene(_one_block("panda", 0.45, 0.082)))
    xarm = solve_scene(load_scene(_one_block("xarm6", 0.45, 0.082)))
    assert "the gripper opens to 8.0 cm" in panda.stats["reason"]
    assert "gripper" not in xarm.stats.get("reason", ""), xarm.stats.get("reason")


def _bar(dx: float, dy: float) -> str:
    """A bar grasped only from above, the fingers left and right (across its y)."""
    return f"""
[scene]
name = "bar"
robot_base = [0.0, 0.0, 0.0]
[task]
mode = "support"
grasps = [["on", "left", "right"]]
placements = [["under", "on"]]
goal = ["b1 on b2", "hand empty"]
[[table]]
name = "table"
size = [1.0, 0.8, 0.05]
position = [0.45, 0.0, -0.025]
[[object]]
name = "b1"
size = [{dx}, {dy}, 0.05]
position = [0.45, -0.15, 0.025]
[[object]]
name = "b2"
size = [0.12, 0.12, 0.05]
position = [0.45, 0.15, 0.025]
"""


def test_the_gripper_width_is_read_across_the_finger_parts():
    """A bar 10 cm long and 4 cm wide, the fingers across its width: it fits; turned
    (4 cm long, 10 cm across the fingers) it does not. (The pass once read every width
    off the box's x.)"""
    fits = solve_scene(load_scene(_bar(0.10, 0.04)))
    assert fits.solved, fits.stats.get("reason")
    wide = solve_scene(load_scene(_bar(0.04, 0.10)))
    assert wide.status == "unsolvable" and "expanded" not in wide.stats
    assert "is 10.0 cm across its finger parts" in wide.stats["reason"]


def test_a_link_in_the_table_is_said_with_what_to_change(tmp_path, capsys):
    """The hand-only stack layout with the Panda: held from the front, a 5 cm block puts
    the wrist into the table; said before any search, with what would help."""
    from utamp.cli import main
    from utamp.scene import scene_path
    text = scene_path("stack").read_text().replace('model = "none"', 'model = "panda"')
    path = tmp_path / "stack.toml"
    path.write_text(text.replace("robot_base = [0.8, 0.0, 0.0]",
                                 "robot_base = [0.5, 0.0, 0.15]"))
    assert main(["solve", str(path), "--quiet"]) == 11
    err = capsys.readouterr().err.strip()
    assert err.startswith("utamp: unsolvable: the arm cannot pick b1 where it stands: ")
    assert " into table (raise robot_base, allow [task] grasps from above" in err
    assert len(err.splitlines()) == 1
