"""The kinematic chain (paper, section III-A3 and III-F): hand poses in the world frame.

    rp_h = rp_1 + rR_1 · 1p_h,  rR_h = rR_1 · 1R_h      (grasping o1 at its sensed pose)
    rp_1 = rp_2 + rR_2 · 2p_1,  rR_1 = rR_2 · 2R_1      (o1 placed on o2 at o2's pose)

Pre-grasp: the hand 3x as far from the object's centre as when grasping (1p_h^pg = 3·1p_h),
same orientation. Pre-place: the object 3x as far from the support's centre as when placed
(2p_1^pp = 3·2p_1; the paper multiplies its table of adjacent spaces by three, which for
an object of the support's size is the same offset), same orientation, the hand held as in
the grasp.
"""

from __future__ import annotations

from .grasps import grasp_pose
from .placements import placement_pose
from .pose import Pose

APPROACH_FACTOR = 3.0


def hand_pose_grasping(object_pose: Pose, grasp: tuple[str, str, str], size) -> Pose:
    """rξh for grasping an object (size ``size``) that is at ``object_pose``."""
    return object_pose @ grasp_pose(*grasp, size)


def object_pose_placed(support_pose: Pose, placement: tuple[str, str], size, support_size
                       ) -> Pose:
    """rξ1 of an object placed with ``placement`` on a support at ``support_pose``."""
    return support_pose @ placement_pose(*placement, size, support_size)


def hand_pose_placing(support_pose: Pose, placement: tuple[str, str],
                      grasp: tuple[str, str, str], size, support_size) -> Pose:
    """rξh when releasing an object held with ``grasp`` in its placement on the support."""
    return hand_pose_grasping(object_pose_placed(support_pose, placement, size, support_size),
                              grasp, size)


def pre_grasp_offset(grasp: tuple[str, str, str], size) -> Pose:
    """1ξh^pg: the pre-grasp hand pose in the object frame (3x the grasp's offset)."""
    g = grasp_pose(*grasp, size)
    return Pose._of_checked(APPROACH_FACTOR * g.position, g.rotation)


def pre_grasp_pose(object_pose: Pose, grasp: tuple[str, str, str], size) -> Pose:
    return object_pose @ pre_grasp_offset(grasp, size)


def pre_place_object_pose(support_pose: Pose, placement: tuple[str, str], size,
                          support_size) -> Pose:
    """rξ1^pp: where the object is at the pre-place pose (3x as far from the support's
    centre as when placed); the hand holds it there as in the grasp."""
    p = placement_pose(*placement, size, support_size)
    return support_pose @ Pose._of_checked(APPROACH_FACTOR * p.position, p.rotation)


def pre_place_pose(support_pose: Pose, placement: tuple[str, str],
                   grasp: tuple[str, str, str], size, support_size) -> Pose:
    return hand_pose_grasping(pre_place_object_pose(support_pose, placement, size,
                                                    support_size), grasp, size)
