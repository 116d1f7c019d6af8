"""The arms a scene can name in ``[robot] model``: one TOML file each in
``utamp/scene/robots/`` (its URDF in pybullet_data, base and tool links, fingers, rest
pose). The arm layer (:mod:`utamp.arm`) builds the arm from it; the scene loader checks
the name against the files. A new arm whose gripper is a pair of prismatic fingers is one
such file (docs/arm.md)."""

from __future__ import annotations

import functools
import tomllib
from dataclasses import dataclass
from importlib import resources

import numpy as np

NO_ARM = "none"          # the floating hand alone


@dataclass(frozen=True)
class ArmModel:
    name: str
    description: str
    urdf: str                          # a path inside pybullet_data
    base_link: str
    tool_link: str                     # the chain's tip: utamp's hand frame + tool_offset
    finger_links: tuple[str, ...]
    finger_travel: float               # metres each prismatic finger moves
    tool_offset: np.ndarray            # the tool frame's origin in utamp's hand frame
    rest: np.ndarray                   # the ready configuration, radians
    ready_hand: np.ndarray             # where ``rest`` holds utamp's hand, base frame
    ready_hand_rpy: np.ndarray         # ... and how it is turned (roll, pitch, yaw)
    # a gripper of revolute joints (a linkage): its joints, all set to one angle, and the
    # opening between the pads at each angle, rows (radians, metres), the angle rising;
    # empty for two prismatic fingers, each moving ``finger_travel``
    finger_joints: tuple[str, ...] = ()
    finger_opening: np.ndarray | None = None

    def finger_values(self, opening: float) -> float:
        """The value to give each finger joint for the pads ``opening`` apart."""
        if self.finger_opening is None:
            return min(max(opening / 2.0, 0.0), self.finger_travel)     # no numpy: per pose
        angle, width = self.finger_opening[:, 0], self.finger_opening[:, 1]
        return float(np.interp(opening, width[::-1], angle[::-1]))


def arm_names() -> tuple[str, ...]:
    """The shipped arms' names, then "none"."""
    d = resources.files("utamp.scene").joinpath("robots")
    return (*sorted(p.name[:-5] for p in d.iterdir() if p.name.endswith(".toml")), NO_ARM)


@functools.cache
def arm_model(name: str) -> ArmModel:
    """The arm ``name`` as its file describes it (KeyError naming the known ones)."""
    if name not in arm_names() or name == NO_ARM:
        raise KeyError(f"no arm {name!r}; known: {', '.join(arm_names())}")
    t = tomllib.loads(resources.files("utamp.scene").joinpath("robots", f"{name}.toml")
                      .read_text())
    return ArmModel(name, t["description"], t["urdf"], t["base_link"], t["tool_link"],
                    tuple(t["finger_links"]), float(t["finger_travel"]),
                    np.array(t["tool_offset"], float), np.pi * np.array(t["rest_pi"], float),
                    np.array(t["ready_hand"], float), np.array(t["ready_hand_rpy"], float),
                    tuple(t.get("finger_joints", ())),
                    np.array(t["finger_opening"], float) if "finger_opening" in t else None)
