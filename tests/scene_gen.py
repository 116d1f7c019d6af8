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

import json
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


def box_sizes(rng: random.Random, n: int) -> list[tuple[float, float, float]]:
    """``n`` box sizes: a cube (probability 0.6, edge uniform in [4, 6] cm) or a box
    (footprint sides each uniform in [4, 6] cm, height in [3, 8] cm), to 0.1 mm."""
    size = []
    for _ in range(n):
        if rng.random() < 0.6:
            e = round(rng.uniform(0.04, 0.06), 4)
            size.append((e, e, e))
        else:
            size.append((round(rng.uniform(0.04, 0.06), 4), round(rng.uniform(0.04, 0.06), 4),
                         round(rng.uniform(0.03, 0.08), 4)))
    return size


def table_scene(name: str, goal: list[str], boxes: dict[str, tuple[list[float], list[float]]],
                scene: str = "", robot: str = "", task: str = "") -> str:
    """A support-mode scene on the 60 x 80 cm table in front of a base at the origin:
    ``boxes`` maps each object's name to its (size, position); ``scene``, ``robot`` and
    ``task``: more lines of those sections (a ``[robot]`` section only when given)."""
    out = [f'[scene]\nname = "{name}"\nrobot_base = [0.0, 0.0, 0.0]\n{scene}',
           f"[robot]\n{robot}" if robot else "",
           f'[task]\nmode = "support"\ngoal = {json.dumps(goal)}\n{task}',
           '[[table]]\nname = "table"\nsize = [0.6, 0.8, 0.05]\nposition = [0.5, 0.0, -0.025]']
    for n, (size, pos) in boxes.items():
        out.append(f'[[object]]\nname = "{n}"\nsize = {list(size)}\nposition = {list(pos)}')
    return "\n".join(out) + "\n"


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


def random_default_scene(seed: int, n_min: int = 3, n_max: int = 10,
                         robot: str | None = 'model = "none"', symmetry: bool = True,
                         grow: bool = False) -> str:
    """One scene (TOML text) of the defaults a user leaves: no grasps, no placements.

    The distribution: ``n`` boxes (3 to 10 by default), each a cube (probability 0.6, edge
    uniform in [4, 6] cm) or a box (footprint sides each uniform in [4, 6] cm, height in
    [3, 8] cm), turned about the vertical by up to 0.5 rad, at centres uniform in
    x in [0.35, 0.65] m and y in [-0.3, 0.3] m of the robot's base (12 cm apart), on a
    60 x 80 cm table; with probability 0.4 one box starts on another whose footprint is at
    least as large. Goals: a tower of up to 2 to 4 boxes (with probability 0.7 a
    chain from a random bottom, each next box one that fits on the last along its x and y,
    as Place puts it; else, or when no such chain of 2 exists, random boxes, larger
    footprint lower: such goals are often impossible, and must be said so), with
    probability 0.5 the box that started on another put on the table (a transfer), with
    probability 0.2 a second tower of two, then the hand empty. The table
    has free tabletop parts with probability 0.3 (else its places are where boxes stood).
    ``robot``: the ``[robot]`` body (default the floating hand; None: no section, the
    Panda); ``symmetry``: the task's ``symmetry`` key; ``grow``: the area and the table
    grow with ``n`` (a square of side 0.2 m x sqrt(n) from x = 0.35 m, for the scaling
    benchmark's tables of up to 100 boxes; else the 30 x 60 cm area above)."""
    rng = random.Random(seed)
    n = rng.randint(n_min, n_max)
    side = 0.2 * n ** 0.5 if grow else None
    xs, ys = ((0.35, 0.35 + side), (-side / 2, side / 2)) if side else ((0.35, 0.65),
                                                                         (-0.3, 0.3))
    pos = spread(rng, n, xs, ys, 0.12)
    size = box_sizes(rng, n)
    yaw = [round(rng.uniform(-0.5, 0.5), 3) for _ in range(n)]
    z = [s[2] / 2 for s in size]
    top = None
    if rng.random() < 0.4:
        pairs = [(a, b) for a in range(n) for b in range(n) if a != b
                 and size[a][0] <= size[b][0] and size[a][1] <= size[b][1]]
        if pairs:
            top, bottom = rng.choice(pairs)
            pos[top], yaw[top], z[top] = pos[bottom], yaw[bottom], size[bottom][2] + z[top]
    k = rng.randint(2, min(4, n))
    tower = rng.sample(range(n), k)
    if rng.random() < 0.7:          # each on one it fits on (put on a box, a box is turned
        order = rng.sample(range(n), n)   # to its axes: x on x, y on y)
        tower = [order[0]]
        for i in order[1:]:
            if len(tower) < k and size[i][0] <= size[tower[-1]][0] and \
                    size[i][1] <= size[tower[-1]][1]:
                tower.append(i)
        if len(tower) < 2:
            tower = sorted(rng.sample(range(n), k), key=lambda i: -(size[i][0] * size[i][1]))
    goal = [f"b{tower[j + 1]} on b{tower[j]}" for j in range(len(tower) - 1)]
    if top is not None and top not in tower and rng.random() < 0.5:
        goal.append(f"b{top} on table")
    rest = [i for i in range(n) if i not in tower]
    if len(rest) >= 2 and rng.random() < 0.2:
        a, b = rng.sample(rest, 2)
        goal.append(f"b{a} on b{b}")
    lines = [f'[scene]\nname = "defaults-{seed}"\nrobot_base = [0.0, 0.0, 0.0]\n'
             f'free_tabletop_parts = {"true" if rng.random() < 0.3 else "false"}\n']
    if robot is not None:
        lines.append(f"[robot]\n{robot}\n")
    lines.append('[task]\nmode = "support"\n' + ("" if symmetry else "symmetry = false\n") +
                 "goal = [" + ", ".join(f'"{g}"' for g in goal) + ', "hand empty"]\n')
    if side:
        lines.append(f'[[table]]\nname = "table"\nsize = [{side + 0.2:.3f}, {side + 0.2:.3f}, '
                     f'0.05]\nposition = [{0.35 + side / 2:.3f}, 0.0, -0.025]\n')
    else:
        lines.append('[[table]]\nname = "table"\nsize = [0.6, 0.8, 0.05]\n'
                     'position = [0.5, 0.0, -0.025]\n')
    for i in range(n):
        lines.append(f'[[object]]\nname = "b{i}"\nsize = [{size[i][0]}, {size[i][1]}, '
                     f'{size[i][2]}]\nposition = [{pos[i][0]:.4f}, {pos[i][1]:.4f}, '
                     f'{z[i]!r}]\nrpy = [0, 0, {yaw[i]}]\n')
    return "\n".join(lines)


def random_shelf_scene(seed: int, n_min: int = 3, n_max: int = 8,
                       robot: str | None = 'model = "none"') -> str:
    """One hybrid scene (TOML text) with containers, grasps and placements at their
    defaults: a shelf of ``k`` cells (2 to 4; spaces of 10 x 10 x 10 cm standing on the
    table at x = 0.62 m, y every 20 cm about 0), each between two ``room``-tagged spaces
    and with one in front (towards the base), and ``n`` boxes (3 to 8; a cube with
    probability 0.6, edge in [4, 6] cm, else sides in [4, 6] cm and height in [3, 8] cm),
    each cell holding one with probability 0.5 and the others on the table at slots of a
    2 x 6 grid (x 0.28 and 0.4 m, y every 12 cm from -0.3 m) moved by up to 1 cm, turned by
    up to 0.3 rad. Goals: each box on
    the table into an empty cell with probability 0.5 (at least one goal item overall);
    each box in a cell onto the table (probability 0.4), onto a box on the table that fits
    (0.3), or left; then the hand empty. ``robot`` as in :func:`random_default_scene`."""
    rng = random.Random(seed)
    k = rng.randint(2, 4)
    n = rng.randint(max(n_min, 1), n_max)
    size = box_sizes(rng, n)
    cells = [(0.62, (2 * j + 1 - k) * 0.1) for j in range(k)]
    rooms = [(0.62, (2 * j - k) * 0.1) for j in range(k + 1)] + \
        [(0.52, (i - k) * 0.1) for i in range(2 * k + 1)]
    held = {}                                  # cell -> box
    order = rng.sample(range(n), n)
    for c in range(k):
        if rng.random() < 0.5 and len(held) < n - 1:
            held[c] = order[len(held)]
    on_table = [i for i in range(n) if i not in held.values()]
    slots = rng.sample([(x, y) for x in (0.28, 0.4) for y in (-0.3, -0.18, -0.06, 0.06,
                                                               0.18, 0.3)], len(on_table))
    pos = {i: (x + rng.uniform(-0.01, 0.01), y + rng.uniform(-0.01, 0.01))
           for i, (x, y) in zip(on_table, slots, strict=True)}
    goal = []
    free = [c for c in range(k) if c not in held]
    for i in on_table:
        if free and rng.random() < 0.5:
            goal.append(f"b{i} in s{free.pop(rng.randrange(len(free)))}")
    for i in held.values():
        r = rng.random()
        fit = [j for j in on_table if size[i][0] <= size[j][0] and size[i][1] <= size[j][1]
               and not any(g.startswith(f"b{j} ") for g in goal)]
        if r < 0.4:
            goal.append(f"b{i} on table")
        elif r < 0.7 and fit:
            goal.append(f"b{i} on b{rng.choice(fit)}")
    if not goal:
        goal.append(f"b{on_table[0]} in s{free[0]}" if free else f"b{held[0]} on table")
    lines = [f'[scene]\nname = "shelf-{seed}"\nrobot_base = [0.0, 0.0, 0.0]\n'
             f'free_tabletop_parts = {"true" if rng.random() < 0.5 else "false"}\n']
    if robot is not None:
        lines.append(f"[robot]\n{robot}\n")
    lines.append('[task]\nmode = "hybrid"\ngoal = [' + ", ".join(f'"{g}"' for g in goal)
                 + ', "hand empty"]\n')
    lines.append('[[table]]\nname = "table"\nsize = [0.6, 0.8, 0.05]\n'
                 'position = [0.5, 0.0, -0.025]\n')
    for c, (x, y) in enumerate(cells):
        lines.append(f'[[space]]\nname = "s{c}"\nsize = [0.1, 0.1, 0.1]\n'
                     f'position = [{x}, {y:.2f}, 0.05]\n')
    for r, (x, y) in enumerate(rooms):
        lines.append(f'[[space]]\nname = "room{r}"\nsize = [0.1, 0.1, 0.1]\n'
                     f'position = [{x}, {y:.2f}, 0.05]\ntags = ["room"]\n')
    for i in range(n):
        if i in held.values():
            c = next(c for c, j in held.items() if j == i)
            x, y, yaw = cells[c][0], cells[c][1], 0.0
        else:
            (x, y), yaw = pos[i], round(rng.uniform(-0.3, 0.3), 3)
        lines.append(f'[[object]]\nname = "b{i}"\nsize = [{size[i][0]}, {size[i][1]}, '
                     f'{size[i][2]}]\nposition = [{x:.4f}, {y:.4f}, {size[i][2] / 2!r}]\n'
                     f'rpy = [0, 0, {yaw}]\n')
    return "\n".join(lines)
