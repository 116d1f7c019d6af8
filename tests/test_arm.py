"""The Panda at the robot base: IK reproduces reachable poses, and says so when it cannot."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

pytest.importorskip("pybullet",
                    reason="UNTESTED: the arm (pybullet is not installed: pip install -e '.[dev]')")

from utamp.arm.panda import ANGLE_TOL, POSITION_TOL, REST, Panda, angle_between  # noqa: E402
from utamp.geometry.pose import Pose  # noqa: E402
from utamp.geometry.rotations import rotation_from_rpy  # noqa: E402


@pytest.fixture(scope="module")
def arm():
    a = Panda(np.array([1.0, 0.0, 0.05]), facing=np.array([0.4, 0.0, 0.0]))
    yield a
    a.close()


@settings(max_examples=40, deadline=None, derandomize=True,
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


# -- the arm in the simulator -----------------------------------------------------------

from utamp.arm.follow import JUMP, Arm  # noqa: E402
from utamp.execution import solve_scene  # noqa: E402
from utamp.execution.tamp import READY_HAND  # noqa: E402
from utamp.run import execute  # noqa: E402
from utamp.scene import load_scene, scene_path  # noqa: E402

from .conftest import assert_fd_finds_no_plan, assert_plan_valid, sized  # noqa: E402
from .scene_gen import far_scene  # noqa: E402


def test_the_ready_pose_holds_the_hand_where_the_home_pose_says():
    at_origin = Panda(np.zeros(3))
    try:
        got = at_origin.hand_pose(REST)
    finally:
        at_origin.close()
    assert np.linalg.norm(got.position - READY_HAND.position) < 1e-5
    assert angle_between(got.rotation, READY_HAND.rotation) < 1e-6


def test_pybullet_agrees_with_the_chain_after_the_rail_moves_the_base():
    """pybullet places a base by its inertial frame (5 cm above the Panda's link frame):
    the collision shapes must stand where the kinematics says."""
    a = Panda(np.array([0.5, 0.0, 0.15]), yaw=np.pi)
    try:
        rng = np.random.default_rng(3)
        for y in (0.0, 0.4, -0.7):
            a.move_base(np.array([0.5, y, 0.15]))
            q = rng.uniform(a.lower, a.upper)
            ours, theirs = a.target_pose(q), a.pybullet_target_pose(q)
            assert np.linalg.norm(ours.position - theirs.position) < 1e-6
            assert angle_between(ours.rotation, theirs.rotation) < 1e-6
    finally:
        a.close()


def test_pybullet_agrees_with_the_chain_after_a_pooled_arm_is_turned():
    """An arm from the pool is turned and moved for the next scene (RobotArm.place): the
    collision shapes follow the kinematics there too, and IK answers in the new frame."""
    from utamp.arm.robot import RobotArm
    a = RobotArm.shared(np.array([0.5, 0.0, 0.0]), np.pi)
    a.release()
    rng = np.random.default_rng(4)
    for base, yaw in ((np.array([0.0, 0.2, 0.1]), 0.3), (np.array([0.4, -0.3, 0.0]), -2.0)):
        b = RobotArm.shared(base, yaw)
        assert b is a and np.allclose(a.base.position, base)
        assert np.allclose(a.base.rotation, rotation_from_rpy(0.0, 0.0, yaw))
        q = rng.uniform(a.lower, a.upper)
        ours, theirs = a.target_pose(q), a.pybullet_target_pose(q)
        assert np.linalg.norm(ours.position - theirs.position) < 1e-6
        assert angle_between(ours.rotation, theirs.rotation) < 1e-6
        hand = a.hand_pose(q)
        got = a.ik(hand)
        assert got.reached and np.linalg.norm(a.hand_pose(got.q).position
                                              - hand.position) <= POSITION_TOL
        b.release()


def test_an_object_two_metres_away_is_unreachable_at_the_first_pose():
    """Reported at the first motion's first pose, before the arm moves; with grasps from
    the front only, denying it leaves no plan."""
    scene = load_scene(far_scene())
    sol = solve_scene(scene)
    assert sol.solved
    r = execute(scene, sol)
    assert not r.ok
    first = r.arm_replans[0]
    assert (first.plan, first.action, first.check) == (0, 0, "reach")
    assert first.detail.startswith("pre-grasp not reachable, ")
    assert "beyond the arm's reach" in first.detail
    assert len(r.arm_replans) == 1 and first.status == "unsolvable"
    assert r.failure.check == "replan" and "(denied b1 " in r.failure.detail
    # the floating hand alone executes it: the arm is what fails
    assert execute(load_scene(far_scene("none")), sol).ok


def test_a_motion_through_a_joint_limit_is_caught():
    """Turning the hand twice round its approach axis where it stands: the last joint
    turns +-166 degrees and the others cannot take up two turns."""
    scene = load_scene(scene_path("green-blocks-panda"))
    arm = Arm(scene)
    try:
        from utamp.execution.tamp import home_pose
        from utamp.geometry.rotations import rotation_from_rpy
        home = home_pose(scene)
        via = tuple(Pose(home.position, home.rotation @ rotation_from_rpy(0, 0, a))
                    for a in np.linspace(0.0, 4 * np.pi, 9))
        assert arm.start(home) is None
        m = arm.plan_motion(via[:2], 0.1)            # a quarter turn: within the limits
        assert m.failure is None, m.failure
        m = arm.plan_motion(via, 0.1)
        assert m.failure is not None and m.failure.check == "joint-limit", m.failure
        assert "panda_joint7" in m.failure.detail
        assert 0 < m.failure.sample < len(m.trajectory.times)
    finally:
        arm.close()


@pytest.mark.parametrize("name", ["green-blocks-panda", "dinner-for-two-panda"])
def test_the_paper_tasks_execute_with_the_panda(name, tmp_path):
    """Both paper tasks, laid out for the Panda on its rail, execute with no failed
    check of the hand or the arm; every plan is valid (VAL and the lifted validator);
    the joint trajectories stay within the limits and reproduce the hand's path."""
    scene = load_scene(scene_path(name))
    sol = solve_scene(scene)
    assert sol.solved
    assert_plan_valid(tmp_path, sol.task.domain, sol.task.problem, sol.plan)
    r = execute(scene, sol)
    assert r.ok, str(r.failure)
    assert r.arm["skipped"] is None and r.arm["samples"] > 1000
    assert r.arm["collision_queries"] > 0 and r.checks["reach"] > 0
    moves = [k for k, a in enumerate(sol.actions) if a.kind in ("moveF", "moveH")]
    assert [a for _, a, _ in r.joint_paths] == moves
    a = Panda(scene.robot_base, yaw=scene.base_yaw)
    try:
        for _, k, path in r.joint_paths:
            assert np.all(path.q >= a.lower) and np.all(path.q <= a.upper)
            assert np.abs(np.diff(path.q, axis=0)).max() <= JUMP      # continuous
            a.move_base(path.base[-1])
            got, want = a.hand_pose(path.q[-1]), sol.actions[k].hand_end
            assert np.linalg.norm(got.position - want.position) <= POSITION_TOL
            assert angle_between(got.rotation, want.rotation) <= ANGLE_TOL
    finally:
        a.close()
    obj = r.to_json()
    assert len(obj["joint_trajectories"]) == len(moves)
    joints = sol.to_json()["joint_trajectories"]      # the solution carries them too
    assert [k for k, j in enumerate(joints) if j is not None] == moves
    assert len(obj["joint_trajectories"][0]["q"][0]) == 7


def test_without_pybullet_the_arm_checks_say_they_were_skipped(monkeypatch):
    import utamp.arm
    monkeypatch.setattr(utamp.arm, "available", lambda: "pip install 'utamp[arm]'")
    scene = load_scene(scene_path("green-blocks-panda"))
    sol = solve_scene(scene)
    r = execute(scene, sol)
    assert r.ok and r.arm["skipped"].startswith("pybullet is not installed")
    assert "arm checks skipped: pybullet is not installed" in r.summary()


WIDE = """
[scene]
name = "wide"
robot_base = [1.1, 0.0, 0.15]
[robot]
model = "panda"
[task]
mode = "support"
grasps = [["on", "left", "right"], ["left", "front", "back"]]
placements = [["under", "on"]]
goal = ["b0 on pad", "hand empty"]
[[table]]
name = "table"
size = [1.0, 1.2, 0.05]
position = [0.6, 0.0, -0.025]
[[object]]
name = "b0"
size = [0.05, 0.09, 0.09]
position = [0.55, 0.0, 0.045]
[[support]]
name = "pad"
size = [0.09, 0.09, 0.05]
position = [0.55, -0.35, -0.025]
"""


def test_what_the_arm_cannot_do_is_denied_and_planned_around(tmp_path):
    """Under the paper's Kin test the plan grips b0 from above across its 9 cm: wider than
    the gripper opens. The closed loop denies that palm for b0 where it stands and plans
    again: from the side, across 5 cm, which executes. Every plan is valid, the second
    with the denial. (The arm test knows the width before planning: the next test.)"""
    scene = load_scene(WIDE.replace("[task]\n", '[task]\nkin = "paper"\n'))
    sol = solve_scene(scene)
    assert sol.steps[0].args[4] == "on"               # the palm of the first pick
    r = execute(scene, sol)
    assert r.ok, str(r.failure)
    assert len(r.arm_replans) == 1
    rp = r.arm_replans[0]
    assert (rp.plan, rp.action, rp.check, rp.status) == (0, 0, "gripper", "solved")
    assert rp.denied.startswith("(denied b0 ") and rp.denied.endswith(" on)")
    second = r.solutions[1]
    assert second.steps[0].args[4] == "left"
    assert rp.denied in second.task.problem and "(not (denied " in second.task.domain
    for k, s in enumerate(r.solutions):
        (tmp_path / str(k)).mkdir()
        assert_plan_valid(tmp_path / str(k), s.task.domain, s.task.problem, s.plan)
    assert r.to_json()["arm_replans"][0]["fact"] == rp.denied


def test_under_the_arm_test_the_wide_grasp_is_never_planned(tmp_path):
    scene = load_scene(WIDE)
    assert scene.task.kin == "arm"
    sol = solve_scene(scene)
    assert sol.solved and sol.steps[0].args[4] == "left"
    assert_plan_valid(tmp_path, sol.task.domain, sol.task.problem, sol.plan)
    r = execute(scene, sol)
    assert r.ok and not r.arm_replans, str(r.failure)


def test_collision_queries_are_close_enough_for_the_thinnest_link():
    """The argument of utamp.arm.follow: a link a thick and a solid w thick overlap by more
    than the tolerance t at some query when a + w - 2t >= s (s: the largest travel between
    queries). With w = 1 mm, the narrowest checked link must be at least s + 1 mm across.
    Widths are taken along the faces' normals of each mesh's convex hull and 2,000 random
    directions (the true minimum can only be a little smaller than what this finds)."""
    import trimesh

    from utamp.arm.follow import ARM_RESOLUTION
    from utamp.sim.world import TOLERANCE
    a = Panda(np.zeros(3))
    pb = a.pb
    try:
        rng = np.random.default_rng(0)
        dirs = rng.normal(size=(2000, 3))
        dirs /= np.linalg.norm(dirs, axis=1)[:, None]
        widths = {}
        for name, j in a.links.items():
            if name in a.model.finger_links:
                continue
            for shape in pb.getCollisionShapeData(a.robot, j, physicsClientId=a.client):
                if shape[2] != pb.GEOM_MESH:
                    continue
                hull = trimesh.load(shape[4].decode(), force="mesh").convex_hull
                d = np.vstack([dirs, hull.face_normals])
                proj = hull.vertices @ d.T
                widths[name] = float((proj.max(axis=0) - proj.min(axis=0)).min())
    finally:
        a.close()
    assert len(widths) >= 8                        # link 1..7 and the hand
    thinnest = min(widths.values())
    assert thinnest >= 0.054, widths          # link 7: 5.5 cm
    assert thinnest + 0.001 - 2 * TOLERANCE >= ARM_RESOLUTION


def test_under_the_arm_test_an_object_beyond_reach_is_refused_before_any_search():
    scene = load_scene(far_scene(kin=""))            # the default with an arm: "arm"
    assert scene.task.kin == "arm"
    sol = solve_scene(scene)
    assert sol.status == "unsolvable" and "expanded" not in sol.stats
    why = sol.stats["reason"]
    assert why.startswith("the arm cannot pick b1 where it stands: ")
    assert "beyond the arm's reach" in why and "robot_base" in why


def test_under_the_arm_test_an_object_wider_than_the_gripper_is_refused():
    scene = load_scene(far_scene(kin="", size=0.1, x=0.55).replace(   # 10 cm wide, onto
        "size = [0.05, 0.05, 0.05]\nposition = [0.1, 0.1, 0.025]",     # a 12 cm block
        "size = [0.12, 0.12, 0.05]\nposition = [0.1, 0.15, 0.025]"))
    sol = solve_scene(scene)
    assert sol.status == "unsolvable" and "expanded" not in sol.stats
    assert sol.stats["reason"].startswith("the arm cannot pick b1 where it stands: is "
                                          "10.0 cm across its finger parts; the gripper "
                                          "opens to 8.0 cm")
    assert "allow more [task] grasps" in sol.stats["reason"]


def test_the_cli_says_why_an_object_is_out_of_reach(tmp_path, capsys):
    from utamp.cli import main
    path = tmp_path / "far.toml"
    path.write_text(far_scene(kin=""))
    assert main(["simulate", str(path), "--quiet"]) == 11
    err = capsys.readouterr().err.strip()
    assert err.startswith("utamp: unsolvable: the arm cannot pick b1 where it stands")
    assert len(err.splitlines()) == 1
    assert main(["simulate", str(path), "--quiet", "--no-arm"]) == 0


def test_the_cli_reports_the_arm_and_exits_unsolvable_when_nothing_is_left(tmp_path, capsys):
    from utamp.cli import main
    path = tmp_path / "far.toml"
    path.write_text(far_scene())
    assert main(["simulate", str(path), "--quiet", "--json", str(tmp_path / "r.json")]) == 11
    out = capsys.readouterr().out
    assert "arm replan: action 0 of plan 0 (Pk(b1," in out and "reach:" in out
    assert "FAILED: action 0 (Pk(b1," in out and "replan failed" in out
    assert main(["simulate", str(path), "--quiet", "--no-arm"]) == 0
    assert "arm checks skipped: not asked for (--no-arm)" in capsys.readouterr().out


def test_the_arm_folded_into_itself_is_a_collision_and_the_ready_pose_is_not():
    from utamp.arm.obstacles import Obstacles
    a = Panda(np.zeros(3))
    try:
        ob = Obstacles(a, [])
        a.set_q(REST, 0.08)
        assert ob.deepest(TOL) is None
        # the elbow folded back and the wrist turned under: link 6 in the base
        a.set_q(np.array([-2.01, 1.72, 0.1, -2.78, 0.73, 2.95, 0.67]), 0.08)
        hit = ob.deepest(TOL)
        assert hit is not None and {hit.link, hit.other} == {"panda_link0", "panda_link6"}
        assert hit.depth > 0.05
    finally:
        a.close()


TOL = 1e-3


def test_the_stricter_kin_test_keeps_the_palm_on_the_base_side_or_on_top(tmp_path):
    """[task] kin = "base-or-top". With every grasp allowed, each pick and place of the
    plan has its palm on the object's base side or on its top (their last two parameters
    say which) and the plan is valid. With a grasp from the side only, the paper's Kin
    plans with it and the stricter test proves there is no plan."""
    def scene(grasps: str, kin: str):
        text = WIDE.replace('grasps = [["on", "left", "right"], ["left", "front", "back"]]',
                            grasps).replace("size = [0.05, 0.09, 0.09]",
                                            "size = [0.05, 0.05, 0.09]")
        return load_scene(text.replace('mode = "support"',
                                       f'mode = "support"\nkin = "{kin}"'))
    strict = solve_scene(scene("", "base-or-top"))            # every legal grasp
    assert strict.solved and strict.steps
    for step in strict.steps:
        palm, base, top = step.args[4], step.args[-2], step.args[-1]
        assert palm in (base, top), step
    assert_plan_valid(tmp_path, strict.task.domain, strict.task.problem, strict.plan)
    side = 'grasps = [["left", "front", "back"]]'
    paper = solve_scene(scene(side, "paper"))
    assert paper.solved and {s.args[4] for s in paper.steps} == {"left"}
    assert solve_scene(scene(side, "base-or-top")).status == "unsolvable"


def test_a_denial_at_a_tabletop_part_keeps_that_part_for_the_replans(tmp_path):
    """Found by the random arm tasks (issue 26), planned with the paper's Kin test so that
    the arm refuses picks: a pick denied at a tabletop part, then a
    replan after the parts were made anew, wrote a denial naming a part the new task did
    not declare ('undeclared object table2', exit 31). The loop keeps the part; every task
    the loop builds parses and grounds, and the goal is reached."""
    from utamp.search import parse_domain, parse_problem

    from .scene_gen import random_stack_scene
    # no arm test, every grasp (planned up to symmetry, the paper's Kin keeps the grasps
    # from above, which this arm makes: no denial to test)
    scene = load_scene(random_stack_scene(2, 3, 5, kin="paper").replace(
        "[task]\n", "[task]\nsymmetry = false\n"))
    sol = solve_scene(scene)
    r = execute(scene, sol)
    assert r.arm_replans, "the case needs a denial to test anything"
    assert any(rp.denied.split()[2].startswith("table") for rp in r.arm_replans)
    assert r.ok and r.goal_reached, str(r.failure)
    for s in r.solutions:
        dom = parse_domain(s.task.domain)
        parse_problem(s.task.problem, dom)
        assert_plan_valid(tmp_path, s.task.domain, s.task.problem, s.plan)


@settings(max_examples=sized(20), deadline=None,
          suppress_health_check=[HealthCheck.too_slow])
@given(st.integers(0, 10**6))
def test_every_pose_a_plan_under_the_arm_test_chooses_is_reached_by_ik(seed):
    """Random tabletop tasks a user would write (tests/scene_gen.py, 3-4 cubes, the default
    arm and test): every grasp, place and pre-pose of the plan is reached by the arm's IK
    (64 restarts, as the follower) from where its base stands, and each pick and place
    the plan makes had its arm fact in the task, each place in the finger order the hand
    picked with."""
    from utamp.domains import vocabulary as V

    from .scene_gen import random_stack_scene
    scene = load_scene(random_stack_scene(seed, 3, 4))
    sol = solve_scene(scene, time_limit=60)
    assert sol.status in ("solved", "unsolvable"), sol.status
    if not sol.solved:                 # refused or proved: FD agrees there is no plan
        assert_fd_finds_no_plan(sol.task.domain, sol.task.problem)
        return
    init = sol.task.problem
    for s in sol.steps:
        r = V.read_step(s.name, s.args)
        if r.roles.picks or r.roles.places:
            make = V.arm_pick if r.roles.picks else V.arm_place
            assert str(make(r.obj, r.support, *r.placement, *r.grasp[:2])) in init, s
    for a in sol.actions:     # each place as the hand makes it: in the order it picked with
        if a.kind == "moveH":
            assert str(V.arm_place(a.obj, a.support, *a.placement, *a.grasp[:2])) in init, a
    arm = Panda(scene.robot_base, yaw=scene.base_yaw)
    try:
        for a in sol.actions:
            if a.kind in ("moveF", "moveH"):
                for pose in (a.pre, a.hand_end):
                    assert arm.ik(pose).reached, (a.step, a.kind, arm.ik(pose).reason)
    finally:
        arm.close()


@pytest.mark.parametrize("seed", [8, 10])
def test_a_place_is_the_arms_in_the_finger_order_the_hand_picked_with(seed):
    """The task's state does not tell a grasp from its mirror (the same parts touch the
    hand), so a plan may pick with fingers (left, right) and place naming (right, left);
    the hand keeps the order it picked with. These two tables once planned such a place
    whose arm fact held only for the order not held (and the arm failed it at execution)."""
    from utamp.domains import vocabulary as V

    from .scene_gen import random_stack_scene
    sol = solve_scene(load_scene(random_stack_scene(seed)), time_limit=60)
    assert sol.solved
    held = [a for a in sol.actions if a.kind == "moveH"]
    assert held and all(str(V.arm_place(a.obj, a.support, *a.placement, *a.grasp[:2]))
                        in sol.task.problem for a in held)


@settings(max_examples=sized(15), deadline=None,
          suppress_health_check=[HealthCheck.too_slow])
@given(st.integers(0, 10**6))
def test_the_batched_pass_says_yes_only_to_poses_the_arm_holds(seed):
    """Every pose the arm's batched pass (PoseChecker.check_many: one kernel call, seeds
    from pre-poses, mirrors and neighbours' answers) says the arm can take is reproduced
    by the chain's forward kinematics at the configuration it found, within 1 mm and 1
    degree and the joint limits, with no link in a static body; an ask whose pre-pose is
    out of reach is not asked; a pose asked twice gets one answer."""
    from utamp.arm.reach import Ask, PoseChecker, forget_answers
    from utamp.geometry import hand_pose_grasping, pre_grasp_pose
    from utamp.geometry.grasps import legal_grasps

    from .scene_gen import random_stack_scene
    forget_answers()
    scene = load_scene(random_stack_scene(seed, 3, 5))
    static = [i.box() for i in scene.items if i.kind in ("table", "support")]
    checker = PoseChecker.shared(scene, static)
    asks: list[Ask] = []
    for b in scene.boxes:
        if b.kind != "object":
            continue
        for g in legal_grasps():
            asks.append(Ask(pre_grasp_pose(b.pose, g, b.size), "pre-grasp"))
            asks.append(Ask(hand_pose_grasping(b.pose, g, b.size), "grasp",
                            ((len(asks) - 1, False),), len(asks) - 1))
    far = Pose(np.array([3.0, 0.0, 0.5]), np.eye(3))
    asks.append(Ask(far, "pre-grasp"))
    asks.append(Ask(Pose(np.array([3.0, 0.0, 0.45]), np.eye(3)), "grasp", (), len(asks) - 1))
    asks.append(Ask(asks[1].hand, "grasp"))                     # the same pose again
    got = checker.check_many(asks)
    assert got[-3] is not None and not got[-3].ok and "beyond the arm's reach" in got[-3].reason
    assert got[-2] is None                                      # its pre-pose is out of reach
    assert (got[-1] is None) == (got[1] is None) and (got[-1] is None or
                                                      got[-1].ok == got[1].ok)
    arm = checker.arm
    yes = [(a, g) for a, g in zip(asks, got, strict=True) if g is not None and g.ok]
    assert yes, "no pose of the table reached"
    for a, g in yes:
        arm.move_base(checker.base_for(a.hand))
        assert np.all(g.q >= arm.lower - 1e-9) and np.all(g.q <= arm.upper + 1e-9)
        h = arm.hand_pose(g.q)
        assert np.linalg.norm(h.position - a.hand.position) <= POSITION_TOL + 1e-9, a.label
        assert angle_between(h.rotation, a.hand.rotation) <= ANGLE_TOL + 1e-9, a.label
        arm.set_q(g.q, 2 * arm.finger_travel)
        assert checker.obstacles.deepest(1e-3) is None, a.label


def test_a_pick_that_puts_the_hand_into_a_box_beside_it_is_left_out():
    """A 4 cm cube with a 12 cm box 2 cm to its left: grasped from the top with the fingers
    left and right, the Panda's hand (some 20 cm across the fingers) comes down into the
    box; with the fingers front and back it does not. The pass leaves the first out of the
    task's facts (before, the motion failed at execution and the loop denied the palm)."""
    from utamp.domains import vocabulary as V
    from utamp.execution.problem import utamp_task

    from .scene_gen import table_scene
    text = table_scene("beside", ["c on d", "hand empty"], {
        "c": ([0.04, 0.04, 0.04], [0.5, 0.0, 0.02]),
        "tall": ([0.04, 0.04, 0.12], [0.5, 0.06, 0.06]),
        "d": ([0.06, 0.06, 0.06], [0.45, -0.25, 0.03])})
    task = utamp_task(load_scene(text))
    spot = V.resting(task.percept.facts, {"c"})["c"][0]       # the table part under c
    # the grasps the picks from the top are made with (one fact per finger pair, its
    # order the arm's: ArmFacts.orders)
    made = {task.arm.orders[f] for f in task.arm.facts
            if f[:6] == V.arm_pick("c", spot, "under", "on", "on", "")[:6]}
    assert task.arm.beside_blocked > 0
    assert made and {g[1] for g in made} <= {"front", "back"}, made   # fingers front, back


def test_a_place_that_puts_the_hand_into_a_box_beside_the_target_is_left_out():
    """d (6 cm) with a 14 cm box 2 cm beside it: putting c on d from the top with the
    fingers across towards the tall box brings the Panda's hand into it; the pass leaves
    those places out (d has other places that are clear), and the plan executes with no
    arm replan. With the tall box far away, the same places are the arm's."""
    from utamp.domains import vocabulary as V
    from utamp.execution.problem import utamp_task
    from utamp.geometry.parts import opposite
    from utamp.run import execute

    from .scene_gen import table_scene

    def scene(y: float):
        return load_scene(table_scene("beside-place", ["c on d", "hand empty"], {
            "c": ([0.04, 0.04, 0.04], [0.45, -0.25, 0.02]),
            "d": ([0.06, 0.06, 0.06], [0.5, 0.0, 0.03]),
            "tall": ([0.04, 0.04, 0.14], [0.5, y, 0.07])}))

    def top_places(task) -> set[frozenset[str]]:
        """The finger pairs of c's places on d with the palm on c's top (the task names
        one order of each pair: a place is the arm's in both)."""
        return {frozenset((f[6], opposite(f[6]))) for f in task.arm.facts
                if tuple(f[:6]) == tuple(V.arm_place("c", "d", "under", "on", "on", "")[:6])}

    near = scene(0.07)
    task = utamp_task(near)
    assert task.arm.place_beside_blocked > 0
    assert top_places(task) == {frozenset({"front", "back"})}, top_places(task)
    sol = solve_scene(near)
    assert sol.solved
    report = execute(near, sol)
    assert report.ok and not report.arm_replans, str(report.failure)
    far = utamp_task(scene(0.3))
    assert frozenset({"left", "right"}) in top_places(far), top_places(far)


@settings(max_examples=sized(6), deadline=None,
          suppress_health_check=[HealthCheck.too_slow])
@given(st.integers(0, 10**6))
def test_the_batched_pass_finds_what_pose_by_pose_ik_finds(seed):
    """The batched pass (one kernel call, seeded by pre-poses, mirrors and neighbours)
    against the same poses asked one by one from no seed: of the poses both ask (a pose
    whose pre-pose was not reached is not asked in the batch), the two say yes to the
    same ones, up to 5% (IK from other starts may reach a pose the other missed; on 16
    random tables they agreed on every pose)."""
    from utamp.arm.reach import Ask, PoseChecker, forget_answers
    from utamp.geometry import hand_pose_grasping, pre_grasp_pose
    from utamp.geometry.grasps import legal_grasps

    from .scene_gen import random_stack_scene
    forget_answers()
    scene = load_scene(random_stack_scene(seed, 3, 5))
    static = [i.box() for i in scene.items if i.kind in ("table", "support")]
    asks: list[Ask] = []
    for b in scene.boxes:
        if b.kind == "object":
            for g in legal_grasps():
                asks.append(Ask(pre_grasp_pose(b.pose, g, b.size), "pre-grasp"))
                asks.append(Ask(hand_pose_grasping(b.pose, g, b.size), "grasp",
                                ((len(asks) - 1, False),), len(asks) - 1))
    got = PoseChecker.shared(scene, static).check_many(asks)
    forget_answers()
    one = PoseChecker.shared(scene, static)
    asked = [i for i, a in enumerate(asks)
             if a.need < 0 or (got[a.need] is not None and got[a.need].ok)]
    batched = {i for i in asked if got[i] is not None and got[i].ok}
    single = set()
    for i in asked:
        one.answers.clear()
        one.near.clear()
        if one.check(asks[i].hand).ok:
            single.add(i)
    assert batched or single, "no pose of the table reached"
    assert len(batched ^ single) <= 0.05 * max(len(batched | single), 1), (
        sorted(batched - single), sorted(single - batched))


def test_an_arm_from_the_pool_carries_no_bodies_of_the_scene_before():
    """A checker given back (forget_answers, or the least recently used beyond
    KEPT_CHECKERS) returns its pybullet arm to the pool with its bodies removed: the next
    scene's checker, on the same arm, finds a pose clear that a support of the scene before
    blocked."""
    from utamp.arm import reach as R
    from utamp.geometry import Box, hand_pose_grasping

    R.forget_answers()
    scene = load_scene(far_scene(x=0.6))
    cube = next(b for b in scene.boxes if b.kind == "object")
    table = [i.box() for i in scene.items if i.kind == "table"]
    hand = hand_pose_grasping(cube.pose, ("on", "left", "right"), cube.size)
    # a wall standing where the arm's links pass on the way to the top grasp
    wall = Box("wall", np.array([0.3, 0.3, 0.3]),
               Pose(hand.position + np.array([-0.05, 0.0, 0.2]), np.eye(3)), kind="support")
    blocked = R.PoseChecker.shared(scene, table + [wall]).check(hand)
    assert not blocked.ok and "into wall" in blocked.reason
    pooled = R.PoseChecker.shared(scene, table + [wall]).arm
    R.forget_answers()
    free = R.PoseChecker.shared(scene, table)
    assert free.check(hand).ok
    assert free.arm is pooled                     # the same pybullet arm, reused
    # its world: the arm and the table, the wall gone
    assert pooled.pb.getNumBodies(physicsClientId=pooled.client) == 1 + len(table)
    for k in range(R.KEPT_CHECKERS + 1):          # the least recently used given back
        R.PoseChecker.shared(scene, table + [Box(f"b{k}", np.full(3, 0.05),
                             Pose(np.array([2.0 + k, 0.0, 0.0]), np.eye(3)),
                             kind="support")]).check(hand)
    assert free.arm is None and len(R._CHECKERS) == R.KEPT_CHECKERS
    assert R.PoseChecker.shared(scene, table).check(hand).ok
    R.forget_answers()


@settings(max_examples=sized(30), deadline=None)
@given(st.lists(st.tuples(st.floats(-2, 2), st.floats(-2, 2), st.floats(-2, 2),
                          st.floats(-np.pi, np.pi), st.floats(-np.pi, np.pi),
                          st.floats(-np.pi, np.pi)), min_size=1, max_size=20))
def test_poses_keyed_at_once_get_the_bytes_keyed_one_by_one(poses):
    from utamp.arm.reach import _arrays, _turn, _turns, pose_key, pose_keys
    hands = [Pose(np.array(p[:3]), rotation_from_rpy(*p[3:])) for p in poses]
    assert pose_keys(hands) == [pose_key(h) for h in hands]
    assert _turns(_arrays(hands)[1]) == [_turn(h) for h in hands]


def test_the_arm_facts_kept_for_the_same_table_are_those_computed_afresh():
    """The same table perceived alike gives the facts the checker kept (none asked of the
    arm), equal to those computed again from nothing; a box moved by 2 cm gives new ones."""
    import re

    from utamp.arm.reach import forget_answers
    from utamp.execution.problem import utamp_task

    from .scene_gen import random_default_scene
    text = random_default_scene(5, robot=None)
    forget_answers()
    first = utamp_task(load_scene(text)).arm
    again = utamp_task(load_scene(text)).arm
    assert first is not None and again is not None and first.facts
    assert again.reused and again.asked == 0 and not first.reused
    assert again.facts == first.facts and again.stuck == first.stuck
    assert again.unplaceable == first.unplaceable
    forget_answers()
    fresh = utamp_task(load_scene(text)).arm
    assert not fresh.reused and fresh.facts == first.facts
    m = re.search(r"\[\[object\]\].*?position = \[([-0-9.]+)", text, re.S)
    assert m is not None
    moved = text[:m.start(1)] + f"{float(m.group(1)) + 0.02:.4f}" + text[m.end(1):]
    other = utamp_task(load_scene(moved)).arm
    assert not other.reused and other.asked > 0
