"""Static relations of the U-TAMP domains, computed from the geometry (never typed in)."""

from __future__ import annotations

from functools import cache

from .grasps import legal_grasps
from .parts import SIDES, normal, opposite, part_from_normal
from .placements import legal_placements, placement_rotation


@cache
def isopposite() -> tuple[tuple[str, str], ...]:
    """(a, b) for the 6 ordered pairs of opposite sides."""
    return tuple((p, opposite(p)) for p in SIDES)


@cache
def base2base() -> tuple[tuple[str, str, str, str], ...]:
    """(o2_base, part2, part1, o1_base): after placing part1 of o1 on part2 of o2, the side
    of o1 nearest the robot is o1_base when o2's is o2_base (the side of o1 whose normal,
    turned by 2R1, is o2_base's). 6 bases x 37 placements = 222 facts."""
    out = []
    for part1, part2 in legal_placements():
        R = placement_rotation(part1, part2)
        for b2 in SIDES:
            b1 = part_from_normal(R.T @ normal(b2))
            out.append((b2, part2, part1, b1))
    return tuple(out)


@cache
def free_parts_of_grasp() -> dict[tuple[str, str, str], tuple[str, str, str]]:
    """The three sides a grasp leaves untouched, in SIDES order (for Pick-space's effect)."""
    return {g: tuple(p for p in SIDES if p not in g) for g in legal_grasps()}
