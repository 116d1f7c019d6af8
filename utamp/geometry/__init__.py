"""utamp.geometry: poses, parts, grasps, placements, kinematics, perception, tabletop parts.

Pure functions on numpy arrays and small frozen dataclasses; metres and radians. It never
imports :mod:`utamp.search`.
"""

from .errors import GeometryError
from .grasps import grasp_from_pose, grasp_pose, grasp_rotation, legal_grasps
from .kinematics import (
                         hand_pose_grasping,
                         hand_pose_placing,
                         object_pose_placed,
                         pre_grasp_pose,
                         pre_place_pose,
)
from .parts import PARTS, SIDES, adjacent_space_center, centroid, normal, opposite
from .perception import Box, Percept, perceive
from .placements import legal_placements, placement_pose, placement_rotation
from .pose import Pose
from .rotations import rotation_from_rpy, rpy_from_rotation
from .tables import base2base, free_parts_of_grasp, isopposite
from .tabletop import tabletop_parts

__all__ = ["PARTS", "SIDES", "Box", "GeometryError", "Percept", "Pose",
           "adjacent_space_center", "base2base", "centroid", "free_parts_of_grasp",
           "grasp_from_pose", "grasp_pose", "grasp_rotation", "hand_pose_grasping",
           "hand_pose_placing", "isopposite", "legal_grasps", "legal_placements", "normal",
           "object_pose_placed", "opposite", "perceive", "placement_pose",
           "placement_rotation", "pre_grasp_pose", "pre_place_pose", "rotation_from_rpy",
           "rpy_from_rotation", "tabletop_parts"]
