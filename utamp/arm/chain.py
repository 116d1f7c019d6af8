"""A serial arm read from its URDF: the fixed transform before each revolute joint, the
joint axes and limits, and the fixed transform from the last joint to the tool frame.

Read once with the standard library's XML parser, so the kinematics (utamp.arm.kernels)
run in numba without a pybullet call per pose; pybullet keeps only the collision shapes.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..geometry.rotations import rotation_from_rpy


@dataclass(frozen=True)
class Chain:
    """Joint i turns about ``axes[i]`` (in its own frame), which sits at ``origins[i]`` in
    the frame of joint i-1 (the base for i = 0); ``tip`` is the tool frame in the last
    joint's frame. Angles within ``lower``..``upper``."""

    names: tuple[str, ...]
    origins: np.ndarray      # (n, 4, 4)
    axes: np.ndarray         # (n, 3) unit vectors
    tip: np.ndarray          # (4, 4)
    lower: np.ndarray        # (n,)
    upper: np.ndarray        # (n,)


def _transform(el: ET.Element | None) -> np.ndarray:
    T = np.eye(4)
    if el is None:
        return T
    xyz = [float(v) for v in el.get("xyz", "0 0 0").split()]
    rpy = [float(v) for v in el.get("rpy", "0 0 0").split()]
    T[:3, :3] = rotation_from_rpy(*rpy)
    T[:3, 3] = xyz
    return T


def read_chain(urdf: str | Path, base: str, tool: str) -> Chain:
    """The chain from link ``base`` to link ``tool``: every revolute joint on the way is a
    degree of freedom; fixed joints fold into the transforms. Prismatic or continuous
    joints on the way are refused (the Panda's and the iiwa's arms have none)."""
    root = ET.parse(urdf).getroot()
    by_child = {j.find("child").get("link"): j for j in root.findall("joint")}
    path: list[ET.Element] = []
    link = tool
    while link != base:
        if link not in by_child:
            raise ValueError(f"{urdf}: no joint chain from {base} to {tool}")
        j = by_child[link]
        path.append(j)
        link = j.find("parent").get("link")
    path.reverse()
    names, origins, axes, lower, upper = [], [], [], [], []
    pending = np.eye(4)              # fixed transforms since the last revolute joint
    for j in path:
        T = _transform(j.find("origin"))
        kind = j.get("type")
        if kind == "fixed":
            pending = pending @ T
            continue
        if kind != "revolute":
            raise ValueError(f"{urdf}: joint {j.get('name')} is {kind}; only revolute and "
                             "fixed joints are supported between base and tool")
        names.append(j.get("name"))
        origins.append(pending @ T)
        ax = np.array([float(v) for v in j.find("axis").get("xyz").split()])
        axes.append(ax / np.linalg.norm(ax))
        lim = j.find("limit")
        lower.append(float(lim.get("lower")))
        upper.append(float(lim.get("upper")))
        pending = np.eye(4)
    return Chain(tuple(names), np.array(origins), np.array(axes), pending,
                 np.array(lower), np.array(upper))
