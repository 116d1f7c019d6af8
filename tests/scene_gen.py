"""Random tabletop scenes as a user would write them: cubes on a table in front of the
default arm (no ``[robot]`` section: the Panda), grasps and placements left to their
defaults (all 24 and 37), towers as goals. The tests and ``bench/`` draw from it.

The distribution (``random_stack_scene``): ``n`` cubes (3 to 7 by default) with edges
drawn uniformly in [4, 6] cm, at centres drawn uniformly in x in [0.35, 0.62] m and y in
[-0.25, 0.25] m of a fixed base at the origin (rejection-sampled 12 cm apart, so that the
hand fits between them), on one 60 x 80 cm table whose top is at z = 0; the goal is a
tower of 2 or 3 cubes, each on a larger one (the ``can-support`` rule: a box rests only on
one at least as large), then the hand empty.
"""

from __future__ import annotations

import random


def spread(rng: random.Random, n: int, xs: tuple[float, float], ys: tuple[float, float],
           gap: float) -> list[tuple[float, float]]:
    """``n`` points drawn uniformly in ``xs`` x ``ys``, rejected nearer than ``gap`` to one
    drawn before (so that the hand fits between the boxes put there)."""
    pos: list[tuple[float, float]] = []
    while len(pos) < n:
        p = (rng.uniform(*xs), rng.uniform(*ys))
        if all((p[0] - q[0]) ** 2 + (p[1] - q[1]) ** 2 >= gap ** 2 for q in pos):
            pos.append(p)
    return pos


def random_stack_scene(seed: int, n_min: int = 3, n_max: int = 7, robot: str | None = None,
                       kin: str | None = None) -> str:
    """One scene (TOML text) of the module's distribution; ``robot``: a ``[robot]``
    section's body (e.g. ``'model = "none"'``), or None to leave it out; ``kin``: the
    task's kinematic test, or None for the default."""
    rng = random.Random(seed)
    n = rng.randint(n_min, n_max)
    pos = spread(rng, n, (0.35, 0.62), (-0.25, 0.25), 0.12)
    size = [round(rng.uniform(0.04, 0.06), 4) for _ in range(n)]
    tower = rng.sample(range(n), rng.randint(2, 3))
    tower.sort(key=lambda i: -size[i])                 # larger at the bottom
    goal = [f"c{tower[k + 1]} on c{tower[k]}" for k in range(len(tower) - 1)]
    lines = [f'[scene]\nname = "rnd-{seed}"\nrobot_base = [0.0, 0.0, 0.0]\n']
    if robot is not None:
        lines.append(f"[robot]\n{robot}\n")
    lines.append("[task]\nmode = \"support\"\ngoal = [" +
                 ", ".join(f'"{g}"' for g in goal) + ', "hand empty"]\n' +
                 (f'kin = "{kin}"\n' if kin else ""))
    lines.append('[[table]]\nname = "table"\nsize = [0.6, 0.8, 0.05]\n'
                 'position = [0.5, 0.0, -0.025]\n')
    for i, ((x, y), s) in enumerate(zip(pos, size, strict=True)):
        lines.append(f'[[object]]\nname = "c{i}"\nsize = [{s}, {s}, {s}]\n'
                     f'position = [{x:.4f}, {y:.4f}, {s / 2!r}]\n')
    return "\n".join(lines)


def far_scene(model: str = "panda", kin: str = "paper", size: float = 0.05,
              x: float = 2.1) -> str:
    """One block (``size``) ``x`` - 0.1 m from the robot's base (2 m by default), to be
    stacked on another; ``kin = "paper"`` plans without the arm test, so that the closed
    loop meets the arm's refusal."""
    kin_line = f'kin = "{kin}"' if kin else ""
    return f"""
[scene]
name = "far"
robot_base = [{x}, 0.0, 0.0]
[robot]
model = "{model}"
[task]
mode = "support"
grasps = [["front", "left", "right"]]
placements = [["under", "on"]]
goal = ["b1 on b2", "hand empty"]
{kin_line}
[[table]]
name = "table"
size = [0.6, 0.6, 0.05]
position = [0.0, 0.0, -0.025]
[[object]]
name = "b1"
size = [{size}, {size}, {size}]
position = [0.1, -0.1, {size / 2}]
[[object]]
name = "b2"
size = [0.05, 0.05, 0.05]
position = [0.1, 0.1, 0.025]
"""


# one block 75 cm from a Panda, front grasps, the paper's Kin: planned, then the arm fails
# the first pick and no replan is left (a failing execution for the pictures and replay)
FAR_PANDA = far_scene(kin="paper", x=0.75)
